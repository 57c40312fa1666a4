add_library(natgrad_verify
  natgrad/verify/richardson_gradient.cc
  natgrad/verify/random_lq_problem.cc
  natgrad/verify/mean_tests.cc
  natgrad/verify/sample_size.cc
  natgrad/verify/check_unbiased.cc
  natgrad/verify/random_mdp.cc)
add_library(natgrad::verify ALIAS natgrad_verify)
target_compile_features(natgrad_verify PUBLIC cxx_std_20)
target_include_directories(natgrad_verify PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(natgrad_verify PUBLIC natgrad::core Boost::headers PRIVATE natgrad_warnings)

# One GoogleTest executable per unit; all are in the default `fast` label.
set(NATGRAD_UNIT_TESTS
  matrix_checks linear_quadratic_system cart_pole gaussian_linear_policy stein_equation
  riccati_equation discounted_lq_reference finite_horizon_lq_reference random_stream episode
  json_writer system_file richardson_gradient lstdq_critic sparse_lu
  episodic_nac step_rule angle_window learners regularised_solve
  transition_stream all_action finite_difference sparse_solve mean_tests sample_size
  movement_primitive reaching_task reaching_learner dmp_fit humanoid_arm
  inverse_kinematics arm_reaching report nac_diagnostics fisher_solve mdp_file)
foreach(unit IN LISTS NATGRAD_UNIT_TESTS)
  add_executable(${unit}_test tests/${unit}_test.cc)
  target_link_libraries(${unit}_test
    PRIVATE natgrad::verify natgrad::report GTest::gtest_main OpenMP::OpenMP_CXX natgrad_warnings)
  target_include_directories(${unit}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  gtest_discover_tests(${unit}_test PROPERTIES LABELS fast
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()

# The file readers' tests read JSON themselves.
target_link_libraries(system_file_test PRIVATE simdjson::simdjson)
target_link_libraries(report_test PRIVATE simdjson::simdjson)

# Statistical suites: one CTest test per program, labelled `fast` and `statistical`;
# calibration repeats tests over many seeds and is kept out of the default run.
foreach(unit monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference
             reaching_estimators mdp_estimators calibration)
  add_executable(${unit}_test tests/${unit}_test.cc)
  target_link_libraries(${unit}_test PRIVATE natgrad::verify natgrad::report GTest::gtest_main
                                             natgrad_warnings)
  target_include_directories(${unit}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  add_test(NAME ${unit} COMMAND ${unit}_test WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()
set_tests_properties(monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference
                     reaching_estimators mdp_estimators PROPERTIES LABELS "fast;statistical")
set_tests_properties(calibration PROPERTIES LABELS "calibration")

# The documented example of checking a user's own estimator (docs/verification.md).
add_executable(custom_estimator_example "${PROJECT_SOURCE_DIR}/docs/examples/custom_estimator/main.cc")
target_link_libraries(custom_estimator_example PRIVATE natgrad::verify natgrad_warnings)
add_test(NAME custom_estimator_example COMMAND custom_estimator_example)
set_tests_properties(custom_estimator_example PROPERTIES LABELS "fast;statistical")

add_test(NAME cli_exit_codes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.sh" "$<TARGET_FILE:natgrad>"
                 "${PROJECT_SOURCE_DIR}")
add_test(NAME installed_package_consumer
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tests/install_consumer_test.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/docs/examples/consumer")
add_test(NAME interrupted_runs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tests/interrupt_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(cli_exit_codes installed_package_consumer interrupted_runs
                     PROPERTIES LABELS fast)
add_test(NAME report_in_browser
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tests/report_browser_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(report_in_browser PROPERTIES LABELS "fast;browser")
