# Checks and references on the ranks of an MPI job with an installed natgrad
# (docs/distributed.md): mpirun -n K ./distributed.
cmake_minimum_required(VERSION 3.22)
project(natgrad_distributed LANGUAGES CXX)
find_package(natgrad REQUIRED COMPONENTS verify mpi petsc)
add_executable(distributed main.cc)
target_link_libraries(distributed PRIVATE natgrad::verify natgrad::mpi natgrad::petsc)
