// The trace (docs/spec/trace.md) as events with input indices, read from a
// JSON Lines file or taken from a pipeline run in memory, for `sdg explain`,
// `sdg diff` and the viewer.
#pragma once

#include "sdg/graph/trace.hpp"
#include "sdg/io/point_set.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace sdg::cli {

struct TraceEvent {
  std::size_t line = 0;  // 1-based position in the trace
  int step = 0;
  std::string rule;
  std::vector<std::size_t> candidate;  // input indices
  bool accepted = false;
  std::string witness_kind;
  std::vector<std::size_t> witness;
  std::string note;
  nlohmann::json values = nlohmann::json::object();
  // A Rule 14 refusal under def5_completion = admitted_triangles: the pairs
  // (x, y) of the triangles p x y its completions left out (input indices).
  std::vector<std::vector<std::size_t>> def5_excluded;
  // The rule_set line of a format-2 trace: "profile" and "readings" (docs/spec/readings.md);
  // empty for a legacy (format 1) trace.
  std::string profile;
  nlohmann::json readings = nlohmann::json::object();
};

// "paper", "paper with NAME=VALUE, ..." or "legacy" (a format-1 trace): the
// reading set of a trace, from its rule_set line.
std::string reading_set_text(const std::vector<TraceEvent>& events);

// Throws InputError on a malformed line.
std::vector<TraceEvent> read_trace_file(const std::string& path);
std::vector<TraceEvent> trace_events(const Trace& trace, const PointSet& points);

nlohmann::json to_json(const TraceEvent& e);

// "Rule 3 (Graph Clustering)" for "rule03_graph_clustering" or "rule03"; other names as they are.
std::string rule_name(const std::string& rule);

}  // namespace sdg::cli
