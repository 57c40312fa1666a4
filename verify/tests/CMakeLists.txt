# One GoogleTest executable per unit; all are in the default `fast` label.
set(NATGRAD_UNIT_TESTS
  matrix_checks linear_quadratic_system cart_pole gaussian_linear_policy stein_equation
  riccati_equation discounted_lq_reference finite_horizon_lq_reference random_stream episode
  json_writer system_file richardson_gradient lstdq_critic sparse_lu
  episodic_nac step_rule angle_window learners regularised_solve
  transition_stream all_action finite_difference sparse_solve mean_tests sample_size
  movement_primitive reaching_task reaching_learner dmp_fit humanoid_arm
  inverse_kinematics arm_reaching report nac_diagnostics fisher_solve mdp_file verdict problem fisher_verdict
  consistency angle_sweep)
foreach(unit IN LISTS NATGRAD_UNIT_TESTS)
  add_executable(${unit}_test ${unit}_test.cc)
  target_link_libraries(${unit}_test
    PRIVATE natgrad::verify natgrad::report GTest::gtest_main OpenMP::OpenMP_CXX natgrad_warnings)
  target_include_directories(${unit}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${unit}_test PROPERTIES LABELS fast
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()

# The reaching task's Problem is a component of its own.
target_link_libraries(problem_test PRIVATE natgrad::verify_reaching)
# The file readers' tests read JSON themselves.
target_link_libraries(system_file_test PRIVATE simdjson::simdjson)
target_link_libraries(report_test PRIVATE simdjson::simdjson)

# Statistical suites: one CTest test per program, labelled `fast` and `statistical`;
# calibration repeats tests over many seeds and is kept out of the default run.
foreach(unit monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference
             reaching_estimators mdp_estimators calibration)
  add_executable(${unit}_test ${unit}_test.cc)
  target_link_libraries(${unit}_test PRIVATE natgrad::verify natgrad::report GTest::gtest_main
                                             natgrad_warnings)
  target_include_directories(${unit}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME ${unit} COMMAND ${unit}_test WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()
set_tests_properties(monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference
                     reaching_estimators mdp_estimators PROPERTIES LABELS "fast;statistical")
set_tests_properties(calibration PROPERTIES LABELS "calibration")

add_test(NAME cli_exit_codes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" "$<TARGET_FILE:natgrad>"
                 "${PROJECT_SOURCE_DIR}")
# Every example under docs/examples, built and run against an installed natgrad.
add_test(NAME installed_examples
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install_examples_test.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/docs/examples")
# The layering of docs/architecture.md, on the tree and against planted violations.
add_test(NAME layering
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh" "${PROJECT_SOURCE_DIR}")
# Every C++ file formatted by .clang-format.
add_test(NAME format COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/check_format.sh" "${PROJECT_SOURCE_DIR}")
# The library without its optional components (no Ceres, no MuJoCo), installed and used.
add_test(NAME minimal_install
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/minimal_install_test.sh" "${PROJECT_SOURCE_DIR}")
add_test(NAME interrupted_runs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(cli_exit_codes installed_examples interrupted_runs layering format
                     PROPERTIES LABELS fast)
# A build of its own (minutes on 2 cores): label `install`, run by CI after the test command.
set_tests_properties(minimal_install PROPERTIES LABELS install)
add_test(NAME report_in_browser
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(report_in_browser PROPERTIES LABELS "fast;browser")
