// "An edge connecting two rings / a ring with a path" (Rules 3, 4 and 8).
//
// Reading (docs/spec/rule03.md, "connects"): the edge ab connects the
// features F1 and F2 when a is a vertex of F1, b a vertex of F2 (or the other
// way round), F1 and F2 are different features, and ab is an edge of neither:
// a connecting edge bridges two features, it does not run along one of them.
// A ring chord (a, b on the same ring) connects nothing.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"

#include <utility>
#include <vector>

namespace sdg {

// Which rings and paths pass through each vertex, and the edges of each.
class FeatureIndex {
 public:
  FeatureIndex(const Features& features, std::size_t vertex_count);

  const Features& features() const { return *features_; }
  // Every pair of different rings (indices into features().rings) that ab
  // connects, as (smaller, larger), sorted, without repeats.
  std::vector<std::pair<std::size_t, std::size_t>> connected_rings(std::size_t a, std::size_t b) const;
  // True when ab connects a ring with a path.
  bool connects_ring_and_path(std::size_t a, std::size_t b) const;
  bool is_ring_edge(std::size_t ring, std::size_t a, std::size_t b) const;
  bool is_path_edge(std::size_t path, std::size_t a, std::size_t b) const;

 private:
  const Features* features_;
  std::vector<std::vector<std::size_t>> rings_at_, paths_at_;   // vertex → feature indices, sorted
  std::vector<std::vector<EdgeKey>> ring_edges_, path_edges_;   // feature → its edges, sorted
};

// Rejected with witness_kind "rings": the vertices of the first ring of the
// pair followed by those of the second (Rules 4 and 8).
Verdict rejected_by_rings(const FeatureIndex& features, const std::pair<std::size_t, std::size_t>& rings);

}  // namespace sdg
