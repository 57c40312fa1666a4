# RapidCheck's seed and case count are fixed here so that CI replays the same cases;
# override with RC_PARAMS in the environment of a direct run.
set(NATGRAD_RC_PARAMS "seed=20261214 max_success=200")

foreach(property closed_form_gradient stein_equation fisher compatibility estimator consistency
                 cost_scaling dmp enac_statistics mdp mdp_statistics reader_fuzz generators)
  add_executable(${property}_property ${property}_property.cc support/main.cc)
  target_link_libraries(${property}_property
    PRIVATE natgrad::verify natgrad::verify_rapidcheck natgrad::dmp rapidcheck_gtest rapidcheck GTest::gtest natgrad_warnings)
  target_include_directories(${property}_property PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  # One CTest test per property program (gtest_discover_tests cannot give two labels).
  add_test(NAME ${property}_property COMMAND ${property}_property)
  set_tests_properties(${property}_property PROPERTIES
    LABELS "fast;property" ENVIRONMENT "RC_PARAMS=${NATGRAD_RC_PARAMS}")
endforeach()
# The generators' test reads back the files its cases print.
target_link_libraries(generators_property PRIVATE natgrad::io natgrad::verify_reaching)
target_link_libraries(estimator_property PRIVATE natgrad::verify_reaching)
# The readers' fuzz test: 3 000 mutated documents for each of the three readers.
target_link_libraries(reader_fuzz_property PRIVATE natgrad::report)
set_tests_properties(reader_fuzz_property PROPERTIES
  ENVIRONMENT "RC_PARAMS=seed=20261214 max_success=3000")
# These two test means with a stated false-failure rate (docs/verification.md).
set_tests_properties(fisher_property estimator_property enac_statistics_property
                     mdp_statistics_property PROPERTIES LABELS "fast;property;statistical")
