# sdg_core: every Step, Rule and Definition of the paper; one source file each.
# Sources are collected per directory so that a new rule file needs no CMake edit.
file(GLOB SDG_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sdg/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sdg/*/*.cpp)
list(FILTER SDG_CORE_SOURCES EXCLUDE REGEX "\\.test\\.cpp$")

# sdg_io: the readers (exact decimal text to rationals) and the point set. The
# pipeline builds on it, and it is all that the independent checker (verify/)
# shares with the pipeline.
set(SDG_IO_SOURCES decimal.cpp text_lines.cpp point_set.cpp
  read_mesh_file.cpp read_obj.cpp read_off.cpp read_ply.cpp read_xyz.cpp)
list(TRANSFORM SDG_IO_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/sdg/io/)
add_library(sdg_io STATIC ${SDG_IO_SOURCES})
target_include_directories(sdg_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sdg_io PRIVATE -Wall -Wextra)
target_link_libraries(sdg_io PUBLIC ${GMPXX_LIBRARY} gmp)
list(REMOVE_ITEM SDG_CORE_SOURCES ${SDG_IO_SOURCES})

add_library(sdg_core STATIC ${SDG_CORE_SOURCES})
target_include_directories(sdg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(sdg_core PRIVATE -Wall -Wextra)
target_link_libraries(sdg_core
  PUBLIC sdg_io ${GMPXX_LIBRARY} CGAL::CGAL Boost::graph TBB::tbb
  PRIVATE ${MPFR_LIBRARY} nlohmann_json::nlohmann_json)

# The command line tool, built as build/sdg.
file(GLOB SDG_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sdg ${SDG_CLI_SOURCES})
target_compile_options(sdg PRIVATE -Wall -Wextra)
target_include_directories(sdg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sdg PRIVATE sdg_core sdg_verify CLI11::CLI11 nlohmann_json::nlohmann_json ZLIB::ZLIB)
set_target_properties(sdg PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(sdg PRIVATE SDG_VERSION="${PROJECT_VERSION}"
  SDG_VIEWER_TEMPLATE="${PROJECT_BINARY_DIR}/viewer/viewer_template.html")  # built by tools/CMakeLists.txt

# Unit tests sit beside their sources (name.test.cpp); one binary for all of them.
file(GLOB SDG_UNIT_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/sdg/*.test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sdg/*/*.test.cpp)
add_executable(sdg_unit_tests ${SDG_UNIT_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tools/catch_main.cpp)
target_link_libraries(sdg_unit_tests PRIVATE sdg_core Catch2::Catch2 ${MPFR_LIBRARY})
catch_discover_tests(sdg_unit_tests TEST_PREFIX "unit: " EXTRA_ARGS -w NoTests PROPERTIES LABELS unit)

# Install and export sdg::sdg (find_package(sdg CONFIG)); a consumer project test (issue 5, item 6).
include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)
