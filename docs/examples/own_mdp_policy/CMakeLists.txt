# A policy class of one's own on a finite MDP, verified with an installed natgrad
# (docs/case-studies/mushroomrl.md, the C++ counterpart).
cmake_minimum_required(VERSION 3.22)
project(natgrad_own_mdp_policy LANGUAGES CXX)
find_package(natgrad REQUIRED COMPONENTS reference verify)
add_executable(own_mdp_policy main.cc)
target_link_libraries(own_mdp_policy PRIVATE natgrad::verify)
