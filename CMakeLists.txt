# sdg — reference implementation of Mencl & Müller's graph-based surface reconstruction.
cmake_minimum_required(VERSION 3.25)
project(sdg VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(SDG_CCACHE ccache)
if(SDG_CCACHE)
  # Paths relative to the source tree, so clones and worktrees share one cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${SDG_CCACHE})
endif()

# The real scans (../shared/data beside the checkout); tests that need them
# skip with a message when the folder is absent.
set(SDG_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of real scans")

# All dependencies are Debian packages (see tools/setup).
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)  # sdg view packs its explanations
find_package(Catch2 2 REQUIRED)
find_package(rapidcheck REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)

# CGAL declares BUILD_TESTING OFF by default; our tests are always built.
enable_testing()
include(Catch)

add_subdirectory(src)
add_subdirectory(verify)
add_subdirectory(proptests)
add_subdirectory(fixtures)
add_subdirectory(tools)
