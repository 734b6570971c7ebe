// A full run of the algorithm on a point file for the commands that explain
// or draw it (explain, render, view): the points, every stage and, when
// asked, the trace. --param/--params/--brute/--disable/--enable as for
// `sdg reconstruct`.
#pragma once

#include "cli/param_options.hpp"
#include "cli/reading_options.hpp"
#include "cli/rule_options.hpp"

#include "sdg/graph/trace.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <string>
#include <thread>

namespace sdg::cli {

struct AlgorithmOptions {
  bool brute = false;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  ParamOptions params;
  RuleOptions rules;
  ReadingOptions readings;
  void add_to(CLI::App& sub) {
    sub.add_flag("--brute", brute, "Run the literal brute-force form of every rule (when IN is a point file)");
    sub.add_option("--threads", threads, "Threads for the parallel candidate evaluations (the result is identical)")
        ->check(CLI::Range(1u, 1024u));
    params.add_to(sub);
    rules.add_to(sub);
    readings.add_to(sub);
  }
};

struct PipelineRun {
  PointSet points;
  Trace trace;
  PipelineResult result;
};

PipelineRun run_on_input(const std::string& input, const AlgorithmOptions& options, bool with_trace);

// True for a path that names a trace (.jsonl).
bool is_trace_file(const std::string& path);

}  // namespace sdg::cli
