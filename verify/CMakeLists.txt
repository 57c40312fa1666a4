natgrad_library(verify ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/verify/richardson_gradient.cc natgrad/verify/random_lq_problem.cc
          natgrad/verify/mean_tests.cc natgrad/verify/sample_size.cc
          natgrad/verify/check_unbiased.cc natgrad/verify/random_mdp.cc natgrad/verify/seed.cc
          natgrad/verify/verdict.cc natgrad/verify/problem.cc
          natgrad/verify/dependent_entries.cc natgrad/verify/matrix_entries.cc
          natgrad/verify/verify_unbiased.cc
  PUBLIC natgrad::estimators natgrad::reference Boost::headers)

# The reaching task as a harness Problem: apart, so that the harness itself needs no dmp.
if(TARGET natgrad_dmp)
  natgrad_library(verify_reaching ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
    SOURCES natgrad/verify/reaching_problem.cc
    PUBLIC natgrad::verify natgrad::dmp)
endif()

# The GoogleTest suites of the whole library.
if(NATGRAD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
