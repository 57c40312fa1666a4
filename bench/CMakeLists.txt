find_package(benchmark REQUIRED)
add_executable(reference_benchmark reference_benchmark.cc)
target_link_libraries(reference_benchmark
  PRIVATE natgrad::verify benchmark::benchmark_main natgrad_warnings)
