# The library, one static library per layer (docs/architecture.md). A layer
# links only the layers below it, so code that calls into a layer above fails
# to link (the sdg_links_* targets link each layer whole, without the layers
# above), and tools/check_layers.sh fails on an include that runs upward.
# Sources are collected per directory so that a new rule file needs no CMake edit.
function(sdg_layer name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdg/${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "\\.test\\.cpp$")
  if(ARGN)
    list(FILTER sources ${ARGN})
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  # Every object of the layer, linked against the layers below only.
  add_executable(sdg_links_${name} ${PROJECT_SOURCE_DIR}/tools/link_check_main.cpp)
  target_link_libraries(sdg_links_${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${name}>")
endfunction()
include(GNUInstallDirs)

# exact/: numbers, points and certified predicates (GMP rationals, CGAL filters, MPFR).
sdg_layer(sdg_exact exact)
target_link_libraries(sdg_exact PUBLIC ${GMPXX_LIBRARY} CGAL::CGAL PRIVATE ${MPFR_LIBRARY})
# core/: the shared vocabulary (edges, faces, face sets, verdicts, point sets, parameters).
sdg_layer(sdg_vocabulary core)
target_link_libraries(sdg_vocabulary PUBLIC sdg_exact)
# graph/: the surface description graph (Boost.Graph), Step 3's features, the trace.
sdg_layer(sdg_graph graph)
target_link_libraries(sdg_graph PUBLIC sdg_vocabulary Boost::graph)
# io/: the readers (sdg_io: exact decimal text, points and meshes from files,
# the canonical point set; all that the independent checker verify/ shares
# with the pipeline, so it links nothing but GMP) ...
set(SDG_IO_READERS "/(decimal|text_lines|point_set|read_[a-z_]+)\\.cpp$")
sdg_layer(sdg_io io INCLUDE REGEX ${SDG_IO_READERS})
target_link_libraries(sdg_io PUBLIC ${GMPXX_LIBRARY} gmp)
# ... and the pipeline's own files (sdg_files): stage graphs, meshes, the
# trace, parameter text.
sdg_layer(sdg_files io EXCLUDE REGEX ${SDG_IO_READERS})
target_link_libraries(sdg_files PUBLIC sdg_graph sdg_io PRIVATE nlohmann_json::nlohmann_json)
# spatial/: boxes, trees and the Delaunay edges the indexed rules query.
sdg_layer(sdg_spatial spatial)
target_link_libraries(sdg_spatial PUBLIC sdg_vocabulary)
# defs/: Definitions 1-5.
sdg_layer(sdg_defs defs)
target_link_libraries(sdg_defs PUBLIC sdg_graph sdg_spatial)
# rules/: Rules 1-14, the registry and the rule set.
sdg_layer(sdg_rules rules)
target_link_libraries(sdg_rules PUBLIC sdg_defs)
# steps/: Steps 1-7.
sdg_layer(sdg_steps steps)
target_link_libraries(sdg_steps PUBLIC sdg_rules TBB::tbb)

# sdg_core: the whole library (the pipeline and the public API of sdg/sdg.hpp).
add_library(sdg_core STATIC ${CMAKE_CURRENT_SOURCE_DIR}/sdg/sdg.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sdg/pipeline.cpp)
target_include_directories(sdg_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_options(sdg_core PRIVATE -Wall -Wextra)
target_link_libraries(sdg_core PUBLIC sdg_steps sdg_files sdg_io)
set(SDG_LAYERS sdg_exact sdg_vocabulary sdg_graph sdg_io sdg_files sdg_spatial sdg_defs sdg_rules sdg_steps)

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
target_link_libraries(sdg_unit_tests PRIVATE sdg_core Catch2::Catch2 ${MPFR_LIBRARY} nlohmann_json::nlohmann_json)
catch_discover_tests(sdg_unit_tests TEST_PREFIX "unit: " EXTRA_ARGS -w NoTests
  PROPERTIES LABELS unit TIMEOUT ${SDG_TEST_TIMEOUT})

# The layers' includes run downward only; no source comment names an issue.
add_test(NAME "layers: every include runs down the layers (rules and defs include no steps/ or io/ header)"
         COMMAND bash -c "bash $0 --self-test && bash $0 $1" ${PROJECT_SOURCE_DIR}/tools/check_layers.sh
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties("layers: every include runs down the layers (rules and defs include no steps/ or io/ header)"
                     PROPERTIES LABELS layers)
add_test(NAME "layers: no source or build file names an issue number"
         COMMAND bash -c "bash $0 --self-test && cd $1 && bash $0 src verify proptests tools fixtures cmake CMakeLists.txt"
                 ${PROJECT_SOURCE_DIR}/tools/check_issue_refs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("layers: no source or build file names an issue number" PROPERTIES LABELS layers)

# Install and export sdg::sdg (find_package(sdg CONFIG)); a consumer project test.
include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)

sdg_default_test_timeouts()
