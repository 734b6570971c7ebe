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

# The command line as a user meets it: outputs checked first, progress, formats, degenerate and scaled input.
add_test(NAME "cli: usage (outputs, progress, formats, degenerate, scale, defects, help)"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage_test.sh $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>)
set_tests_properties("cli: usage (outputs, progress, formats, degenerate, scale, defects, help)"
                     PROPERTIES LABELS cli TIMEOUT 300)

# The pipeline's mesh counts against the checker's definition (docs/spec/mesh_counts.md).
add_executable(sdg_pipeline_counts counts/pipeline_counts.cpp)
target_link_libraries(sdg_pipeline_counts PRIVATE sdg_core nlohmann_json::nlohmann_json)
set_target_properties(sdg_pipeline_counts PROPERTIES OUTPUT_NAME sdg-pipeline-counts
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_test(NAME "counts: the pipeline's counts of the checker's test meshes"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/counts/counts_agree_test.sh meshes
                 $<TARGET_FILE:sdg_pipeline_counts> ${PROJECT_SOURCE_DIR}/verify/testdata)
set_tests_properties("counts: the pipeline's counts of the checker's test meshes" PROPERTIES LABELS cli)
add_test(NAME "counts: reconstruct and verify agree on the five scans"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/counts/counts_agree_test.sh scans $<TARGET_FILE:sdg> ${SDG_DATA_DIR})
set_tests_properties("counts: reconstruct and verify agree on the five scans"
                     PROPERTIES LABELS "long;scans" SKIP_RETURN_CODE 77 TIMEOUT 900)

# The output is the same on 1 and 2 threads and between runs (issue 10).
add_test(NAME "threads: identical output on 1 and 2 threads and between runs"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/threads_test.sh $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>)
set_tests_properties("threads: identical output on 1 and 2 threads and between runs" PROPERTIES LABELS cli TIMEOUT 120)

# The paper's examples (issue 9): the certificate checker of tools/examples/run_example.sh.
add_executable(sdg_check_example examples/check_example.cpp)
target_link_libraries(sdg_check_example PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(sdg_check_example PROPERTIES OUTPUT_NAME sdg-check-example RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(sdg_close_pairs examples/close_pairs.cpp)
target_link_libraries(sdg_close_pairs PRIVATE CLI11::CLI11)
set_target_properties(sdg_close_pairs PROPERTIES OUTPUT_NAME sdg-close-pairs RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# One CTest per example of tools/examples/examples.tsv whose size is small (label
# examples, in CI) or long (label long): it certifies the reconstruction with the
# default parameters against the example's true topology. The documented
# failures (size fails) are expected failures (label examples): each must fail
# with the verdict recorded in examples/expected_failures.tsv. Uniform random
# samples are not tests (docs/gallery.md says why).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/examples/examples.tsv example_rows REGEX "^[^#]")
foreach(row IN LISTS example_rows)
  string(REPLACE "\t" ";" fields "${row}")
  list(GET fields 0 example_name)
  list(GET fields 4 example_size)
  if(example_size STREQUAL "small")
    set(example_label examples)
  elseif(example_size STREQUAL "long")
    set(example_label long)
  elseif(example_size STREQUAL "fails")
    add_test(NAME "example (expected failure): ${example_name}"
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/expected_failure.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_BINARY_DIR}/examples ${example_name})
    set_tests_properties("example (expected failure): ${example_name}" PROPERTIES LABELS examples)
    continue()
  else()
    continue()
  endif()
  add_test(NAME "example: ${example_name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/run_example.sh ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/examples ${example_name})
  set_tests_properties("example: ${example_name}" PROPERTIES LABELS ${example_label})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/examples.tsv)

# Rule ablation on the paper's figures (docs/spec/rules.md): Fig. 11 without
# Rule 13, Fig. 12 without Rule 14 (end to end), two crossing triangles
# without Rule 10 (Step 7 and the checker).
add_test(NAME "ablation: Fig. 11 without Rule 13, Fig. 12 without Rule 14"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ablation/ablation_test.sh $<TARGET_FILE:sdg>
                 ${PROJECT_SOURCE_DIR}/fixtures/ablation)
set_tests_properties("ablation: Fig. 11 without Rule 13, Fig. 12 without Rule 14" PROPERTIES LABELS ablation)
add_executable(sdg_ablation_tests ablation/rule10_intersection.test.cpp catch_main.cpp)
target_link_libraries(sdg_ablation_tests PRIVATE sdg_core sdg_verify Catch2::Catch2)
catch_discover_tests(sdg_ablation_tests TEST_PREFIX "ablation: " EXTRA_ARGS -w NoTests
  PROPERTIES LABELS ablation TIMEOUT ${SDG_TEST_TIMEOUT})

# The extension example (a user-defined maximum edge length rule) built
# against the installed package; it must keep Fig. 11's hole open without Rule 13.
add_test(NAME "install: extension example (maximum edge length rule) changes the result where it should"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extension/test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/extension ${PROJECT_SOURCE_DIR}/fixtures/ablation/fig11_plane_with_hole.xyz)
set_tests_properties("install: extension example (maximum edge length rule) changes the result where it should"
                     PROPERTIES LABELS install)

# The stage viewer (sdg view): its npm libraries are installed at build time
# (pinned in tools/viewer/package-lock.json) and inlined into one template file.
find_program(SDG_NODE node)
find_program(SDG_NPM npm)
set(SDG_VIEWER_DIR ${PROJECT_BINARY_DIR}/viewer)
if(SDG_NODE AND SDG_NPM)
  file(GLOB SDG_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*)
  add_custom_command(OUTPUT ${SDG_VIEWER_DIR}/viewer_template.html
                     COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/assemble.sh ${SDG_VIEWER_DIR}
                     DEPENDS ${SDG_VIEWER_SOURCES}
                     COMMENT "Viewer: npm ci (pinned) and inlining into viewer_template.html")
  add_custom_target(sdg_viewer ALL DEPENDS ${SDG_VIEWER_DIR}/viewer_template.html)
else()
  message(WARNING "node/npm not found: sdg view will be unavailable (tools/setup installs nodejs and npm)")
endif()

# sdg explain, diff, render on small generated and hand-made point sets.
add_test(NAME "cli: explain, diff, render" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explain_test.sh
         $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample> $<TARGET_FILE:sdg_afsr>)
set_tests_properties("cli: explain, diff, render" PROPERTIES LABELS explain)

# The deciding numbers explain recomputes from the replayed run (Rules 3, 5, 7, 14, Definition 1).
add_test(NAME "cli: explain recomputes the deciding numbers of Rules 3, 5, 7, 14 and Definition 1"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explain/deciding_numbers_test.sh
                 $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: explain recomputes the deciding numbers of Rules 3, 5, 7, 14 and Definition 1" PROPERTIES LABELS explain)

# "Never considered" with its causal chain upstream (explain and diff).
add_test(NAME "cli: explain tells why a face was never considered, upstream"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/explain/chain_test.sh $<TARGET_FILE:sdg> ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: explain tells why a face was never considered, upstream" PROPERTIES LABELS explain)

# The teaching options of sdg render: hidden lines, layout, captions, decisions, zoom, slides.
add_test(NAME "cli: render for teaching" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_test.sh
         $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample> ${PROJECT_SOURCE_DIR}/fixtures/scenarios)
set_tests_properties("cli: render for teaching" PROPERTIES LABELS explain)

# docs/tutorial.md against its own example: every quoted number and explain/diff excerpt.
add_test(NAME "docs: the tutorial's numbers and quotes match its example"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tutorial/tutorial_test.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                 $<TARGET_FILE:sdg_afsr>)
set_tests_properties("docs: the tutorial's numbers and quotes match its example" PROPERTIES LABELS docs TIMEOUT 300)

# docs/gallery.md's picture captions against the runs of the examples they name.
add_test(NAME "docs: the gallery's captions match their examples"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/examples/gallery_test.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties("docs: the gallery's captions match their examples" PROPERTIES LABELS docs TIMEOUT 300)

# docs/figures/: the paper's figures redone; their explain excerpts and the
# rule -> example -> trace line index of docs/spec/rules.md against sdg's output.
add_test(NAME "docs: the figure set's explain excerpts match sdg"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/figures/make_figures.py $<TARGET_FILE:sdg> ${PROJECT_SOURCE_DIR} --check)
set_tests_properties("docs: the figure set's explain excerpts match sdg" PROPERTIES LABELS docs TIMEOUT 300)

# docs/course.md: every command of the worksheet run, its output as shown.
add_test(NAME "docs: the course worksheet's commands give the observations shown"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/course/course_test.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties("docs: the course worksheet's commands give the observations shown" PROPERTIES LABELS docs TIMEOUT 300)

# sdg view in headless Chromium: stages change what is drawn, no console errors.
add_test(NAME "browser: sdg view" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.sh
         $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>)
set_tests_properties("browser: sdg view" PROPERTIES LABELS browser SKIP_RETURN_CODE 77)

# The conformance kit (docs/spec/conformance.md): sdg conform against planted
# differences and the float implementation of Steps 1-2 in tools/conformance/.
add_test(NAME "conform: planted differences and the float implementation of Steps 1-2"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/conformance/conform_test.sh $<TARGET_FILE:sdg>
                 $<TARGET_FILE:sdg_sample> ${CMAKE_CURRENT_SOURCE_DIR}/conformance
                 ${PROJECT_SOURCE_DIR}/fixtures/certified/torus)
set_tests_properties("conform: planted differences and the float implementation of Steps 1-2" PROPERTIES LABELS cli)

# The corpus workflow (docs/corpus.md) on five small inputs: complete, a re-run
# does nothing, a new input runs only its own jobs.
add_test(NAME "corpus: the Snakemake workflow on five inputs, resumable"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/corpus/corpus_test.sh $<TARGET_FILE:sdg> $<TARGET_FILE:sdg_sample>
                 ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set_tests_properties("corpus: the Snakemake workflow on five inputs, resumable" PROPERTIES LABELS corpus)

# The suite itself: every test has a label and a time limit.
add_test(NAME "suite: every test has a label and a time limit"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/suite_test.py ${CMAKE_CTEST_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties("suite: every test has a label and a time limit" PROPERTIES LABELS suite)

sdg_default_test_timeouts()
