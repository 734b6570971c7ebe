// What Step 4 hands on besides SDG(4) (docs/spec/step4.md): the objects — the
// connected components of the graph ("the number of objects can be detected
// by simply identifying the disjoint subgraphs") — and the pairs of rings
// whose connecting edge Rule 4 deleted, which Rule 8 keeps apart in Step 6.
#pragma once

#include "sdg/graph/sdg.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace sdg {

struct ObjectCount {
  std::size_t with_edges = 0;       // connected components with at least one edge
  std::size_t isolated_points = 0;  // vertices of degree 0
  std::size_t objects() const { return with_edges + isolated_points; }
};

// Label of each vertex: the smallest vertex index of its connected component.
std::vector<std::size_t> component_labels(const Sdg& graph);

ObjectCount count_objects(const Sdg& graph);

struct Clustering {
  std::vector<std::pair<std::size_t, std::size_t>> separated_rings;  // ring index pairs (smaller, larger), sorted
  ObjectCount objects;                                               // of SDG(4)
};

}  // namespace sdg
