# The MDP references' PETSc solver against UMFPACK, on 1, 2 and 3 ranks (label `mpi`).
add_executable(petsc_reference_test petsc_reference_test.cc)
target_link_libraries(petsc_reference_test PRIVATE natgrad::petsc natgrad::reference GTest::gtest
                      natgrad_warnings)
target_include_directories(petsc_reference_test PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
natgrad_rank_tests(petsc_reference petsc_reference_test)
