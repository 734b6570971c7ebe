# Tools built with the project: the point sampler (demo, tests, benchmarks)
# and the Step 1 benchmark driver.
add_executable(sdg_sample examples/sample_points.cpp examples/paper_shapes.cpp examples/poisson_disk.cpp)
target_link_libraries(sdg_sample PRIVATE CLI11::CLI11)
set_target_properties(sdg_sample PROPERTIES OUTPUT_NAME sdg-sample RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(sdg_bench_step1 bench/step1_bench.cpp)
target_link_libraries(sdg_bench_step1 PRIVATE sdg_core)
set_target_properties(sdg_bench_step1 PROPERTIES OUTPUT_NAME sdg-bench-step1 RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# End-to-end tests of the command line: bad input, atomic output, order invariance.
add_test(NAME "cli: bad input and invariance" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
         $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>)
set_tests_properties("cli: bad input and invariance" PROPERTIES LABELS cli)

# The output is the same on 1 and 2 threads and between runs (issue 10).
add_test(NAME "threads: identical output on 1 and 2 threads and between runs"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>)
set_tests_properties("threads: identical output on 1 and 2 threads and between runs" PROPERTIES LABELS cli TIMEOUT 120)

# The paper's examples (issue 9): the certificate checker of tools/examples/run_example.sh.
add_executable(sdg_check_example examples/check_example.cpp)
target_link_libraries(sdg_check_example PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(sdg_check_example PROPERTIES OUTPUT_NAME sdg-check-example RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
