# An extension of the rule system (docs/spec/rules.md, "Adding a rule"): a
# user-defined maximum edge length rule, built against the installed package.
cmake_minimum_required(VERSION 3.25)
project(sdg_max_edge_length LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(sdg CONFIG REQUIRED)
add_executable(sdg_max_edge_length max_edge_length.cpp)
target_link_libraries(sdg_max_edge_length PRIVATE sdg::sdg)
