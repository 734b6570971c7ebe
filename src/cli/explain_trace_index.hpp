// The trace replayed (`sdg explain`, `diff`, `view`, `render --decision`): the
// edge set of every stage SDG(1) .. SDG(6) and of the graph after Step 7, the
// faces Step 7 inserted, and the decisions by edge, face, point and witness
// (docs/spec/explain.md). An accepted decision of Steps 1, 2, 5, 6 on an edge
// adds it, a rejected Step 4 decision deletes it, an inserted face adds its
// closing edge.
#pragma once

#include "cli/trace_events.hpp"

#include <array>
#include <map>
#include <set>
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

// What a decision does to the replayed graph.
bool adds_edge(const TraceEvent& e);     // Steps 1, 2, 5, 6: an accepted edge
bool deletes_edge(const TraceEvent& e);  // Step 4: a rejected edge
bool inserts_face(const TraceEvent& e);  // Step 7: an inserted face
bool takes_out(const TraceEvent& e);     // Step 7's closing pass: a face or an edge taken out

}  // namespace sdg::cli
