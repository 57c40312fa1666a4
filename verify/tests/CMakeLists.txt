# natgrad_test_program(<unit> <libraries>…): <unit>_test.cc linked with the highest layers it
# includes (each brings the layers below it) and nothing more.
function(natgrad_test_program unit)
  add_executable(${unit}_test ${unit}_test.cc)
  target_link_libraries(${unit}_test PRIVATE ${ARGN} GTest::gtest_main natgrad_warnings)
  target_include_directories(${unit}_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
endfunction()

# Unit suites, by the layer they need: one CTest test per GoogleTest case, label `fast`.
set(NATGRAD_UNIT_TESTS_math matrix_checks regularised_solve fisher_solve sample_intervals)
set(NATGRAD_UNIT_TESTS_model cart_pole linear_quadratic_system)
set(NATGRAD_UNIT_TESTS_rollout episode random_stream sparse_lu sparse_solve transition_stream)
set(NATGRAD_UNIT_TESTS_io json_writer mdp_file system_file)
set(NATGRAD_UNIT_TESTS_learners angle_window lstdq_critic nac_diagnostics step_rule summary_bytes
  critic_covariance)
set(NATGRAD_UNIT_TESTS_learners_verify policy_improvement)
set(NATGRAD_UNIT_TESTS_dmp dmp_fit movement_primitive)
set(NATGRAD_UNIT_TESTS_arm humanoid_arm inverse_kinematics)
set(NATGRAD_UNIT_TESTS_verify
  discounted_lq_reference finite_horizon_lq_reference riccati_equation gaussian_linear_policy
  stein_equation richardson_gradient mean_tests sample_size verdict fisher_verdict consistency
  episodic_nac finite_difference average_cost_mdp_reference gpomdp_stream repeated_verdicts)
set(NATGRAD_UNIT_TESTS_experiments angle_sweep arm_reaching learners reaching_learner
  critic_information)
set(NATGRAD_UNIT_TESTS_report report)
foreach(layer math model rollout io learners dmp arm verify experiments report)
  foreach(unit IN LISTS NATGRAD_UNIT_TESTS_${layer})
    natgrad_test_program(${unit} natgrad::${layer})
  endforeach()
endforeach()
natgrad_test_program(all_action natgrad::estimators natgrad::reference)
natgrad_test_program(reaching_task natgrad::dmp natgrad::verify)
natgrad_test_program(problem natgrad::verify_reaching)
natgrad_test_program(options natgrad::experiments natgrad::verify)
foreach(unit IN LISTS NATGRAD_UNIT_TESTS_learners_verify)
  natgrad_test_program(${unit} natgrad::learners natgrad::verify)
endforeach()
foreach(unit IN LISTS NATGRAD_UNIT_TESTS_math NATGRAD_UNIT_TESTS_model NATGRAD_UNIT_TESTS_rollout
        NATGRAD_UNIT_TESTS_io NATGRAD_UNIT_TESTS_learners NATGRAD_UNIT_TESTS_dmp
        NATGRAD_UNIT_TESTS_arm NATGRAD_UNIT_TESTS_verify NATGRAD_UNIT_TESTS_experiments
        NATGRAD_UNIT_TESTS_report NATGRAD_UNIT_TESTS_learners_verify ITEMS all_action reaching_task problem options)
  gtest_discover_tests(${unit}_test PROPERTIES LABELS fast
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
endforeach()
# The tests that set OpenMP's thread count to show it does not change a result.
foreach(unit angle_sweep learners reaching_learner report)
  target_link_libraries(${unit}_test PRIVATE OpenMP::OpenMP_CXX)
endforeach()
# The file readers' tests read JSON themselves.
target_link_libraries(system_file_test PRIVATE simdjson::simdjson)
target_link_libraries(report_test PRIVATE simdjson::simdjson)

# Statistical suites: one CTest test per program, labelled `fast` and `statistical`;
# calibration repeats tests over many seeds and is kept out of the default run.
foreach(unit monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference mdp_estimators
             calibration)
  natgrad_test_program(${unit} natgrad::verify)
endforeach()
natgrad_test_program(reaching_estimators natgrad::dmp natgrad::verify)
foreach(unit monte_carlo_cost likelihood_ratio check_unbiased finite_mdp_reference
             reaching_estimators mdp_estimators calibration)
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
# The property-test example: 200 cases pass, planted bugs shrink to the smallest problem.
add_test(NAME property_example
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/property_example_test.sh"
                 "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}/docs/examples/property_test")
# natgrad-selftest installed passes; built from sources with a planted defect, it fails.
add_test(NAME selftest
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/selftest_test.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}")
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
# A build of its own, or minutes of properties (on 2 cores): label `install`, run by CI after the
# test command.
set_tests_properties(minimal_install property_example selftest PROPERTIES LABELS install)
add_test(NAME report_in_browser
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh" "$<TARGET_FILE:natgrad>")
set_tests_properties(report_in_browser PROPERTIES LABELS "fast;browser")

# The distributed checks and experiments (label `mpi`, in the default run when MPI is found):
# the batch runner's and the work sharing's suites on 1, 2 and 3 ranks, and the program's
# reports, CSV files and fault paths (mpi/mpi_test.sh).
if(TARGET natgrad_verify_mpi)
  add_executable(mpi_batch_runner_test mpi/mpi_batch_runner_test.cc)
  target_link_libraries(mpi_batch_runner_test PRIVATE natgrad::verify_mpi natgrad::estimators
                        GTest::gtest natgrad_warnings)
  target_include_directories(mpi_batch_runner_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_executable(mpi_work_sharing_test mpi/mpi_work_sharing_test.cc)
  target_link_libraries(mpi_work_sharing_test PRIVATE natgrad::mpi natgrad::experiments
                        natgrad::verify GTest::gtest natgrad_warnings)
  target_include_directories(mpi_work_sharing_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_executable(mpi_fault_probe mpi/mpi_fault_probe.cc)
  target_link_libraries(mpi_fault_probe PRIVATE natgrad::verify_mpi natgrad_warnings)
  set(NATGRAD_MPI_ENVIRONMENT OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
  foreach(ranks 1 2 3)
    foreach(suite batch_runner work_sharing)
      add_test(NAME mpi_${suite}_${ranks}
               COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                       $<TARGET_FILE:mpi_${suite}_test>
               WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
      set_tests_properties(mpi_${suite}_${ranks} PROPERTIES LABELS "fast;mpi"
                           ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
    endforeach()
  endforeach()
  add_test(NAME mpi_program
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_test.sh" $<TARGET_FILE:natgrad>
                   $<TARGET_FILE:mpi_fault_probe> ${MPIEXEC_EXECUTABLE}
                   $<$<BOOL:${NATGRAD_HAVE_PETSC}>:${Python3_EXECUTABLE}>)
  set_tests_properties(mpi_program PROPERTIES LABELS "fast;mpi" ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
endif()

# The MDP references' PETSc solver against UMFPACK, on 1, 2 and 3 ranks (label `mpi`).
if(TARGET natgrad_petsc)
  add_executable(petsc_reference_test petsc/petsc_reference_test.cc)
  target_link_libraries(petsc_reference_test PRIVATE natgrad::petsc natgrad::reference
                        GTest::gtest natgrad_warnings)
  foreach(ranks 1 2 3)
    add_test(NAME petsc_reference_${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                     $<TARGET_FILE:petsc_reference_test>)
    set_tests_properties(petsc_reference_${ranks} PROPERTIES LABELS "fast;mpi"
                         ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
  endforeach()
endif()
