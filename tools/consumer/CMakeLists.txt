# A program that embeds sdg through the installed package (find_package(sdg CONFIG), cmake/install.cmake).
cmake_minimum_required(VERSION 3.25)
project(sdg_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(sdg CONFIG REQUIRED)
add_executable(sdg_consumer main.cpp)
target_link_libraries(sdg_consumer PRIVATE sdg::sdg)
