# A separate project that uses an installed natgrad through its CMake package.
cmake_minimum_required(VERSION 3.22)
project(natgrad_consumer LANGUAGES CXX)
find_package(natgrad REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE natgrad::core natgrad::reference)
