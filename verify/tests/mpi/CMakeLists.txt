# The distributed checks and experiments (label `mpi`, in the default run when MPI is found):
# the work sharing's suites, for verdicts and experiments (one program), on 1, 2 and 3 ranks,
# and the program's reports, CSV files and fault paths (mpi_test.sh). PROCESSORS: a test on K ranks
# holds K of CTest's slots.
add_executable(mpi_tests main.cc mpi_verdicts_test.cc mpi_work_sharing_test.cc)
target_link_libraries(mpi_tests PRIVATE natgrad::mpi natgrad::verify natgrad_app_experiments
                      GTest::gtest natgrad_warnings)
target_include_directories(mpi_tests PRIVATE "${PROJECT_SOURCE_DIR}/verify/tests")
add_executable(mpi_fault_probe mpi_fault_probe.cc)
target_link_libraries(mpi_fault_probe PRIVATE natgrad::mpi natgrad::verify natgrad_warnings)
set(environment OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
foreach(ranks 1 2 3)
  add_test(NAME mpi_suites_${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:mpi_tests>
           WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(mpi_suites_${ranks} PROPERTIES LABELS "fast;mpi" PROCESSORS ${ranks}
                       ENVIRONMENT "${environment}")
endforeach()
add_test(NAME mpi_program
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh" $<TARGET_FILE:natgrad>
                 $<TARGET_FILE:mpi_fault_probe> ${MPIEXEC_EXECUTABLE}
                 $<$<BOOL:${NATGRAD_HAVE_PETSC}>:${Python3_EXECUTABLE}>)
set_tests_properties(mpi_program PROPERTIES LABELS "fast;mpi" PROCESSORS 3
                     ENVIRONMENT "${environment}")
