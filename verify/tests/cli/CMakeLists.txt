# The natgrad program as a user runs it: its exit codes and messages, interrupted runs, where
# its outputs go and what a failed write does, and the report's page in headless Chromium.
add_test(NAME cli_exit_codes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" "$<TARGET_FILE:natgrad>"
                 "${PROJECT_SOURCE_DIR}")
add_test(NAME interrupted_runs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh" "$<TARGET_FILE:natgrad>")
add_test(NAME report_in_browser
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(cli_exit_codes interrupted_runs PROPERTIES LABELS fast)
if(TARGET natgrad_selftest)
  add_test(NAME output_paths
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/output_paths_test.sh" "$<TARGET_FILE:natgrad>"
                   "$<TARGET_FILE:natgrad_selftest>" "${PROJECT_SOURCE_DIR}")
  set_tests_properties(output_paths PROPERTIES LABELS fast)
endif()
set_tests_properties(report_in_browser PROPERTIES LABELS "fast;browser")
