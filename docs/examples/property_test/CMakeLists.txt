# Property-testing an estimator of one's own with an installed natgrad's generators
# (docs/verification.md, "Property-test your own estimator").
cmake_minimum_required(VERSION 3.22)
project(natgrad_property_test LANGUAGES CXX)
find_package(natgrad REQUIRED COMPONENTS verify_rapidcheck)
find_package(GTest REQUIRED)
add_executable(property_test main.cc)
target_link_libraries(property_test PRIVATE natgrad::verify_rapidcheck rapidcheck_gtest GTest::gtest_main)
