# The distributed checks and experiments (label `mpi`, in the default run when MPI is found):
# the work sharing's suites, for verdicts and experiments (one program), on 1, 2 and 3 ranks,
# and the program's reports, CSV files and fault paths (mpi_test.sh, on up to 3 ranks).
add_executable(mpi_tests main.cc mpi_verdicts_test.cc mpi_work_sharing_test.cc)
target_link_libraries(mpi_tests PRIVATE natgrad::mpi natgrad::verify natgrad_app_experiments
                      GTest::gtest natgrad_warnings)
target_include_directories(mpi_tests PRIVATE "${PROJECT_SOURCE_DIR}/verify/tests")
add_executable(mpi_fault_probe mpi_fault_probe.cc)
target_link_libraries(mpi_fault_probe PRIVATE natgrad::mpi natgrad::verify natgrad_warnings)
natgrad_rank_tests(mpi_suites mpi_tests)
add_test(NAME mpi_program
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh" $<TARGET_FILE:natgrad>
                 $<TARGET_FILE:mpi_fault_probe> ${MPIEXEC_EXECUTABLE}
                 $<$<BOOL:${NATGRAD_HAVE_PETSC}>:${Python3_EXECUTABLE}>)
set_tests_properties(mpi_program PROPERTIES LABELS "fast;mpi" PROCESSORS 3
                     ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
