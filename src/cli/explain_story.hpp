// The story of an element through the stages (issue 8, `sdg explain`): for an
// edge, which step added or deleted it and which rule (with which witness and
// numbers) rejected it as a candidate; for a face, its edge pairs (angle, rank
// in Step 7's queue) and their verdicts; for a point, its EMST degree, whether
// it was a leaf, its rings and paths, its degree in every stage and its final
// faces. Built by replaying the trace (docs/spec/trace.md); JSON first, text
// from the JSON.
#pragma once

#include "cli/trace_events.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sdg::cli {

using Edge = std::pair<std::size_t, std::size_t>;    // input indices, first < second
using Triangle = std::array<std::size_t, 3>;         // input indices, sorted

Edge make_edge(std::size_t a, std::size_t b);
Triangle make_triangle(std::size_t a, std::size_t b, std::size_t c);

class TraceIndex {
 public:
  explicit TraceIndex(std::vector<TraceEvent> events);

  const std::vector<TraceEvent>& events() const { return events_; }
  // The edges of SDG(k) (k = 1..6) and of the graph after Step 7 (k = 7), replayed.
  const std::set<Edge>& stage_edges(int k) const { return stages_.at(k - 1); }
  // The faces Step 7 inserted, with the event that inserted each.
  const std::map<Triangle, std::size_t>& inserted_faces() const { return inserted_; }
  // The degree of p in stage k (as stage_edges) and the inserted faces at p.
  std::size_t degree(int k, std::size_t p) const;
  std::vector<Triangle> inserted_faces_at(std::size_t p) const;
  std::vector<std::size_t> events_of_edge(const Edge& e) const;       // candidate == e
  std::vector<std::size_t> events_of_triangle(const Triangle& t) const;  // Step 7 pairs of t
  std::vector<std::size_t> events_with_witness_edge(const Edge& e) const;
  std::vector<std::size_t> events_of_point(std::size_t p) const;      // candidate contains p (Steps 1-6)
  std::vector<std::size_t> step7_events_at_edge(const Edge& e) const; // Step 7 pairs whose triangle has e
  const std::vector<std::size_t>& rings() const { return rings_; }    // accepted def1_ring events
  const std::vector<std::size_t>& paths() const { return paths_; }    // accepted def2_path events
  const std::vector<std::size_t>& refused_rings() const { return refused_rings_; }  // rejected def1_ring events
  std::size_t point_count_hint() const { return max_index_ + 1; }

 private:
  std::vector<TraceEvent> events_;
  std::vector<std::set<Edge>> stages_;
  std::map<Triangle, std::size_t> inserted_;
  std::vector<std::map<std::size_t, std::size_t>> degrees_;     // per stage: point -> degree
  std::map<std::size_t, std::vector<Triangle>> faces_at_;
  std::map<Edge, std::vector<std::size_t>> by_edge_, by_witness_edge_;
  std::map<Triangle, std::vector<std::size_t>> by_triangle_;
  std::map<Edge, std::vector<std::size_t>> by_triangle_edge_;
  std::map<std::size_t, std::vector<std::size_t>> by_point_;
  std::vector<std::size_t> rings_, paths_, refused_rings_;
  std::size_t max_index_ = 0;
};

// One event as a sentence ("Step 4, Rule 3 (Graph Clustering): deleted; witness point 17; ...").
std::string event_sentence(const TraceEvent& e);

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
