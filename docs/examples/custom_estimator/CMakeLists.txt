# Checking an estimator of one's own with an installed natgrad (docs/verification.md,
# "Verify your own estimator").
cmake_minimum_required(VERSION 3.22)
project(natgrad_custom_estimator LANGUAGES CXX)
find_package(natgrad REQUIRED COMPONENTS reference verify)
add_executable(custom_estimator main.cc)
target_link_libraries(custom_estimator PRIVATE natgrad::verify)
