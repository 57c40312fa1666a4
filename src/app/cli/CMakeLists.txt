# The natgrad program; built with MPI when natgrad::mpi is (job.h, src/CMakeLists.txt).
add_executable(natgrad main.cc arguments.cc atomic_file.cc interrupt_watcher.cc fields_output.cc
  lq_problem_arguments.cc reference_lq_command.cc reference_mdp_command.cc mdp_solver.cc
  check_command.cc
  learn_command.cc learn_arm_command.cc report_command.cc)
if(NATGRAD_HAVE_PETSC)
  target_sources(natgrad PRIVATE mdp_solver_petsc.cc)
  target_link_libraries(natgrad PRIVATE natgrad::petsc)
else()
  target_sources(natgrad PRIVATE mdp_solver_umfpack.cc)
endif()
if(TARGET natgrad_mpi)
  target_sources(natgrad PRIVATE job_mpi.cc)
  target_link_libraries(natgrad PRIVATE natgrad::mpi)
else()
  target_sources(natgrad PRIVATE job_single_process.cc)
endif()
target_link_libraries(natgrad PRIVATE natgrad_app_report natgrad_warnings)
target_compile_definitions(natgrad PRIVATE NATGRAD_VERSION="${PROJECT_VERSION}")
set_target_properties(natgrad PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
