add_executable(natgrad main.cc arguments.cc atomic_file.cc interrupt_watcher.cc fields_output.cc
  reference_lq_command.cc reference_mdp_command.cc learn_command.cc learn_arm_command.cc
  report_command.cc)
target_link_libraries(natgrad PRIVATE natgrad::report natgrad_warnings)
set_target_properties(natgrad PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
