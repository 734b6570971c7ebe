// The story of an element through the stages (`sdg explain`, docs/spec/explain.md): for an
// edge, which step added or deleted it and which rule (with which witness and
// numbers) rejected it as a candidate; for a face, its edge pairs (angle, rank
// in Step 7's queue) and their verdicts; for a point, its EMST degree, whether
// it was a leaf, its rings and paths, its degree in every stage and its final
// faces. Built on the replayed trace (cli/explain_trace_index.hpp); JSON
// first, text from the JSON (story_text, cli/explain_text.cpp).
#pragma once

#include "cli/explain_sentence.hpp"
#include "cli/explain_trace_index.hpp"
#include "cli/trace_events.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace sdg::cli {

nlohmann::json edge_story(const TraceIndex& index, const Edge& e);
nlohmann::json face_story(const TraceIndex& index, const Triangle& t);
// points: input-order coordinates when known (for the Definition 5 sum of the final faces).
nlohmann::json point_story(const TraceIndex& index, std::size_t p,
                           const std::vector<std::array<double, 3>>* points);

// Why `sdg` has no face t: the refusing events of its edge pairs, or the
// edges of t that SDG(6) lacks (the pair was never considered).
nlohmann::json refusal(const TraceIndex& index, const Triangle& t);

std::string story_text(const nlohmann::json& story);

// The Definition 5 value of the faces at p (Σ interior dihedral angle over
// edges px with exactly two faces at p), in degrees, approximately.
double def5_sum_degrees(const std::vector<std::array<double, 3>>& points, std::size_t p,
                        const std::vector<Triangle>& faces_at_p);

}  // namespace sdg::cli
