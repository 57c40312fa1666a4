# The natgrad program as a user runs it: its exit codes and messages, interrupted runs, and the
# report's page in headless Chromium.
add_test(NAME cli_exit_codes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" "$<TARGET_FILE:natgrad>"
                 "${PROJECT_SOURCE_DIR}")
add_test(NAME interrupted_runs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.sh" "$<TARGET_FILE:natgrad>")
add_test(NAME report_in_browser
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(cli_exit_codes interrupted_runs PROPERTIES LABELS fast)
set_tests_properties(report_in_browser PROPERTIES LABELS "fast;browser")
