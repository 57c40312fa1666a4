# The MDP references' PETSc solver against UMFPACK, on 1, 2 and 3 ranks (label `mpi`).
add_executable(petsc_reference_test petsc_reference_test.cc)
target_link_libraries(petsc_reference_test PRIVATE natgrad::petsc natgrad::reference GTest::gtest
                      natgrad_warnings)
foreach(ranks 1 2 3)
  add_test(NAME petsc_reference_${ranks}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${ranks}
                   $<TARGET_FILE:petsc_reference_test>)
  set_tests_properties(petsc_reference_${ranks} PROPERTIES LABELS "fast;mpi" PROCESSORS ${ranks}
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
