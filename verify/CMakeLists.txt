add_library(natgrad_verify
  natgrad/verify/richardson_gradient.cc
  natgrad/verify/random_lq_problem.cc
  natgrad/verify/mean_tests.cc
  natgrad/verify/sample_size.cc
  natgrad/verify/check_unbiased.cc
  natgrad/verify/random_mdp.cc
  natgrad/verify/seed.cc
  natgrad/verify/verdict.cc
  natgrad/verify/problem.cc
  natgrad/verify/dependent_entries.cc
  natgrad/verify/matrix_entries.cc
  natgrad/verify/verify_unbiased.cc)
add_library(natgrad::verify ALIAS natgrad_verify)
set_target_properties(natgrad_verify PROPERTIES EXPORT_NAME verify)
target_compile_features(natgrad_verify PUBLIC cxx_std_20)
target_include_directories(natgrad_verify PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(natgrad_verify PUBLIC natgrad::estimators natgrad::reference Boost::headers
                      PRIVATE natgrad_warnings)

# The reaching task as a harness Problem: apart, so that the harness itself needs no dmp.
add_library(natgrad_verify_reaching natgrad/verify/reaching_problem.cc)
add_library(natgrad::verify_reaching ALIAS natgrad_verify_reaching)
set_target_properties(natgrad_verify_reaching PROPERTIES EXPORT_NAME verify_reaching)
target_link_libraries(natgrad_verify_reaching PUBLIC natgrad_verify natgrad_dmp
                      PRIVATE natgrad_warnings)

# The GoogleTest suites of the whole library.
if(NATGRAD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
