# The distributed checks and experiments (label `mpi`, in the default run when MPI is found):
# the work sharing's suites, for verdicts and experiments (one program), on 1, 2 and 3 ranks,
# and the program's reports, CSV files and fault paths on up to 3 ranks (mpi_test.sh, in four
# parts: mpi_program_identical, _refusals, _faults, _petsc; label `integration`, not `fast`:
# a minute of mpirun jobs, which CI runs beside the install tests).
add_executable(mpi_tests main.cc mpi_verdicts_test.cc mpi_work_sharing_test.cc)
target_link_libraries(mpi_tests PRIVATE natgrad::mpi natgrad::verify natgrad_app_experiments
                      GTest::gtest natgrad_warnings)
target_include_directories(mpi_tests PRIVATE "${PROJECT_SOURCE_DIR}/verify/tests")
add_executable(mpi_fault_probe mpi_fault_probe.cc)
target_link_libraries(mpi_fault_probe PRIVATE natgrad::mpi natgrad::verify natgrad_warnings)
natgrad_rank_tests(mpi_suites mpi_tests)
set(parts identical refusals faults)
if(NATGRAD_HAVE_PETSC)
  list(APPEND parts petsc)
endif()
# One of CTest's slots each, though they start up to 3 ranks (--oversubscribe; their few
# timings are measured against a control run or generous): so they run beside the
# single-threaded install and valgrind tests instead of waiting for both slots to be free.
foreach(part IN LISTS parts)
  add_test(NAME mpi_program_${part}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.sh" ${part} $<TARGET_FILE:natgrad>
                   $<TARGET_FILE:mpi_fault_probe> ${MPIEXEC_EXECUTABLE}
                   $<$<BOOL:${NATGRAD_HAVE_PETSC}>:${Python3_EXECUTABLE}>)
  set_tests_properties(mpi_program_${part} PROPERTIES LABELS "integration;mpi"
                       ENVIRONMENT "${NATGRAD_MPI_ENVIRONMENT}")
endforeach()
