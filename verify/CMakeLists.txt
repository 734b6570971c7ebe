# sdg_verify: the independent mesh checker. It links the reader library (sdg_io)
# and nothing else of the pipeline, and has its own exact arithmetic; the test
# "verify: includes only the reader library" fails on any other src/sdg header.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

file(GLOB SDG_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SDG_VERIFY_SOURCES EXCLUDE REGEX "\\.test\\.cpp$")
add_library(sdg_verify STATIC ${SDG_VERIFY_SOURCES})
target_include_directories(sdg_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(sdg_verify PRIVATE -Wall -Wextra)
target_link_libraries(sdg_verify
  PUBLIC sdg_io nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL ${MPFR_LIBRARY} OpenSSL::Crypto)

# Tests: hand-made bad and good meshes, exact predicates, a RapidCheck property.
file(GLOB SDG_VERIFY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.cpp)
add_executable(sdg_verify_tests ${SDG_VERIFY_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tools/catch_main.cpp)
target_compile_options(sdg_verify_tests PRIVATE -Wall -Wextra)
target_link_libraries(sdg_verify_tests PRIVATE sdg_verify CGAL::CGAL Catch2::Catch2 rapidcheck)
target_compile_definitions(sdg_verify_tests PRIVATE SDG_VERIFY_TESTDATA="${CMAKE_CURRENT_SOURCE_DIR}/testdata")
# A fixed RapidCheck seed, as in proptests/, so a run is reproducible.
catch_discover_tests(sdg_verify_tests TEST_PREFIX "verify: " EXTRA_ARGS -w NoTests
  PROPERTIES LABELS verify ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100")

# Independence: verify/ includes no src/sdg header but the reader library's.
add_test(NAME "verify: includes only the reader library" COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/include_test.sh
         ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties("verify: includes only the reader library" PROPERTIES LABELS verify)

# tools/afsr: CGAL Advancing Front reconstruction of a point set, to certify another tool's output.
add_executable(sdg_afsr ${PROJECT_SOURCE_DIR}/tools/afsr/afsr_main.cpp)
target_compile_options(sdg_afsr PRIVATE -Wall -Wextra)
target_link_libraries(sdg_afsr PRIVATE sdg_io CGAL::CGAL)
set_target_properties(sdg_afsr PROPERTIES OUTPUT_NAME sdg-afsr RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# `sdg verify` end to end on the hand-made files of testdata/ (exit status and reported counts).
add_test(NAME "verify: sdg verify on testdata" COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:sdg>
         ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
set_tests_properties("verify: sdg verify on testdata" PROPERTIES LABELS verify)
