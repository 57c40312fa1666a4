find_package(benchmark REQUIRED)
foreach(program reference_benchmark sampling_benchmark mdp_benchmark io_benchmark
                verdict_benchmark)
  add_executable(${program} ${program}.cc)
  target_link_libraries(${program} PRIVATE natgrad::verify benchmark::benchmark_main natgrad_warnings)
endforeach()
target_link_libraries(mdp_benchmark PRIVATE SuiteSparse::UMFPACK)  # the sparse-vs-dense solve
# the network policy of the tests (verify/tests/support/neural_mdp_policy.h)
target_include_directories(mdp_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/verify/tests")
target_link_libraries(io_benchmark PRIVATE natgrad::io)
if(TARGET natgrad_app_experiments)  # the arm at the experiment's rest posture
  add_executable(arm_benchmark arm_benchmark.cc)
  target_link_libraries(arm_benchmark PRIVATE natgrad_app_experiments benchmark::benchmark_main
                                              natgrad_warnings)
endif()
# The distributed paths, under mpirun (docs/distributed.md).
if(TARGET natgrad_petsc)
  add_executable(mpi_benchmark mpi_benchmark.cc)
  target_link_libraries(mpi_benchmark PRIVATE natgrad::petsc natgrad::reference benchmark::benchmark
                                              natgrad_warnings)
endif()
# Episodes to a verdict in both stopping designs (docs/benchmarks.md): a table, not a timing loop.
add_executable(verdict_stopping verdict_stopping.cc)
target_link_libraries(verdict_stopping PRIVATE natgrad::verify natgrad_warnings)
target_include_directories(verdict_stopping PRIVATE "${PROJECT_SOURCE_DIR}/verify/tests")
