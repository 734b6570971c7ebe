# Property-based tests (RapidCheck inside Catch2). The default run (label
# `proptest`) uses a fixed seed so CI is reproducible; label `long` runs 10x the
# cases with a fresh seed; label `sanitize` runs the reader properties under
# AddressSanitizer and UBSan. See proptests/README.md.
set(SDG_PROPTEST_SOURCES
  emst_properties.cpp
  pipeline_properties.cpp
  mesh_properties.cpp
  degenerate_input_properties.cpp
  reader_properties.cpp
  intersection_agreement.cpp)

add_executable(sdg_proptests ${SDG_PROPTEST_SOURCES} ${PROJECT_SOURCE_DIR}/tools/catch_main.cpp)
target_link_libraries(sdg_proptests PRIVATE sdg_core sdg_verify rapidcheck Catch2::Catch2)
catch_discover_tests(sdg_proptests TEST_PREFIX "proptest: " EXTRA_ARGS -w NoTests
  PROPERTIES LABELS proptest ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=100")

add_test(NAME "proptest (long): all properties, 1000 cases, fresh seed" COMMAND sdg_proptests)
set_tests_properties("proptest (long): all properties, 1000 cases, fresh seed"
  PROPERTIES LABELS long ENVIRONMENT "RC_PARAMS=max_success=1000")

# The readers and their properties again, under ASan and UBSan.
file(GLOB SDG_READER_SOURCES ${PROJECT_SOURCE_DIR}/src/sdg/io/*.cpp)
list(FILTER SDG_READER_SOURCES EXCLUDE REGEX "\\.test\\.cpp$|writers\\.cpp$|point_set\\.cpp$|atomic_file\\.cpp$")
add_executable(sdg_reader_props_sanitized reader_properties.cpp ${SDG_READER_SOURCES}
  ${PROJECT_SOURCE_DIR}/tools/catch_main.cpp)
target_include_directories(sdg_reader_props_sanitized PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(sdg_reader_props_sanitized PRIVATE -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=undefined)
target_link_options(sdg_reader_props_sanitized PRIVATE -fsanitize=address,undefined)
target_link_libraries(sdg_reader_props_sanitized PRIVATE ${GMPXX_LIBRARY} gmp rapidcheck Catch2::Catch2)
add_test(NAME "sanitize: reader properties under ASan and UBSan" COMMAND sdg_reader_props_sanitized)
set_tests_properties("sanitize: reader properties under ASan and UBSan"
  PROPERTIES LABELS sanitize ENVIRONMENT "RC_PARAMS=seed=20261213 max_success=300")
