// Why an edge never appeared (`sdg explain`, "never considered"): the causal
// chain upstream of a face whose edge pairs never entered Step 7's queue. For
// each of its edges missing from the graph, the refusals that kept it out:
//  - its own decisions in Steps 1–6 (a refusal with rule and witness, a
//    deletion in Step 4; a Kruskal cycle rejection only when there is nothing
//    else);
//  - the Step 6 quadrilaterals it would have been a side of, refused by a rule
//    at their other side (that side is recorded, this one never tested);
//  - the Step 7 edge pairs that would have added it as their closing edge,
//    with the rule that refused each.
// Replayed from the trace (docs/spec/trace.md); the events carry "line" and
// "sentence", so DecidingNumbers adds their deciding numbers.
#pragma once

#include "cli/explain_story.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sdg::cli {

// {"edge": [a, b], "steps1_6": [events], "step6_quadrilaterals": [events],
//  "step7_closing": [events], "step7_closing_refused": {rule: count},
//  "summary": "..."} for an edge of no stage graph after Step 7.
nlohmann::json missing_edge_chain(const TraceIndex& index, const Edge& e);

// The chains of the edges of t that the final graph lacks (empty when t has
// edge pairs in the trace, or every edge is there).
nlohmann::json never_considered_chain(const TraceIndex& index, const Triangle& t);

}  // namespace sdg::cli
