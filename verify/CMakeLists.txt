natgrad_library(verify ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/verify/richardson_gradient.cc natgrad/verify/random_lq_problem.cc
          natgrad/verify/mean_tests.cc natgrad/verify/sample_size.cc
          natgrad/verify/check_unbiased.cc natgrad/verify/random_mdp.cc natgrad/verify/seed.cc
          natgrad/verify/verdict.cc natgrad/verify/problem.cc
          natgrad/verify/dependent_entries.cc natgrad/verify/matrix_entries.cc
          natgrad/verify/verify_unbiased.cc natgrad/verify/problem_case.cc
          natgrad/verify/repeated_verdicts.cc natgrad/verify/confidence_sequence.cc
          natgrad/verify/size_test.cc natgrad/verify/fixed_size_test.cc
          natgrad/verify/sequential_test.cc natgrad/verify/sampler_check.cc
          natgrad/verify/episode_controls.cc
  EXCEPT natgrad/verify/reaching_problem.h  # natgrad::verify_reaching's
         natgrad/verify/size_test.h  # verdict.cc's own
         natgrad/verify/episode_controls.h  # verify_unbiased.cc's own
  PUBLIC natgrad::estimators natgrad::reference Boost::headers
  PRIVATE natgrad::io)

# The RapidCheck generators of the problems and the verdicts inside properties: apart, so that
# only a consumer who property-tests needs RapidCheck.
if(rapidcheck_FOUND)
  natgrad_library(verify_rapidcheck ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
    SOURCES natgrad/verify/rapidcheck/generators.cc natgrad/verify/rapidcheck/verdict_property.cc
            natgrad/verify/rapidcheck/self_checks.cc
    HEADERS natgrad/verify/rapidcheck/*.h
    EXCEPT natgrad/verify/rapidcheck/reaching_generators.h  # natgrad::verify_reaching's
    PUBLIC natgrad::verify rapidcheck)
  # natgrad-selftest: the checks of natgrad against the library it links, installed. Its main
  # is an object of its own, which the test `selftest` links again with a planted defect.
  add_library(natgrad_selftest_main OBJECT selftest/main.cc)
  target_link_libraries(natgrad_selftest_main PUBLIC natgrad::verify_rapidcheck natgrad::io
                        PRIVATE natgrad_warnings)
  add_executable(natgrad_selftest)
  set_target_properties(natgrad_selftest PROPERTIES OUTPUT_NAME natgrad-selftest)
  target_link_libraries(natgrad_selftest PRIVATE natgrad_selftest_main)
endif()

# The reaching task as a harness Problem: apart, so that the harness itself needs no dmp.
if(TARGET natgrad_dmp)
  natgrad_library(verify_reaching ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
    SOURCES natgrad/verify/reaching_problem.cc
    HEADERS natgrad/verify/reaching_problem.h natgrad/verify/rapidcheck/reaching_generators.h
    PUBLIC natgrad::verify natgrad::dmp)
endif()

# The GoogleTest suites of the whole library.
if(NATGRAD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
