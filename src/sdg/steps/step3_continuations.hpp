// The continuation graph of Step 3 (docs/spec/step3.md, "Ring search"): its
// nodes are the directed edges u → v of the SDG, its arcs the continuations
// u → v → w that a feature allows at v (Definition 1's or 2's angle test).
// Rings are closed walks and paths are walks of this graph; its strongly
// connected components (Boost.Graph) tell which directed edges can start a
// closed walk at all.
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/box.hpp"
#include "sdg/graph/sdg.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace sdg {

// For every vertex v and every neighbour u = nb[v][k]: the neighbours w of v
// that may follow the directed edge u → v (an angle test at v).
struct Continuations {
  std::vector<std::vector<std::size_t>> nb;
  std::vector<std::vector<std::vector<std::size_t>>> next;

  template <class Allowed>
  Continuations(const Sdg& graph, Allowed allowed) : nb(graph.vertex_count()), next(graph.vertex_count()) {
    for (std::size_t v = 0; v < nb.size(); ++v) nb[v] = graph.neighbours(v);
    for (std::size_t v = 0; v < nb.size(); ++v) {
      next[v].resize(nb[v].size());
      for (std::size_t k = 0; k < nb[v].size(); ++k)
        for (std::size_t w : nb[v])
          if (w != nb[v][k] && allowed(nb[v][k], v, w)) next[v][k].push_back(w);
    }
  }
  // The continuations after u → v.
  const std::vector<std::size_t>& after(std::size_t u, std::size_t v) const {
    const auto k = std::size_t(std::lower_bound(nb[v].begin(), nb[v].end(), u) - nb[v].begin());
    return next[v][k];
  }
  bool allows(std::size_t u, std::size_t v, std::size_t w) const {
    const auto& a = after(u, v);
    return std::binary_search(a.begin(), a.end(), w);
  }
};

// The continuations u → v → w whose angle at v is at least angle_min
// (Definition 1's condition 1, Definition 2's condition), decided by the
// filtered exact comparison (exact/angle_filter.hpp) on the points' boxes.
Continuations continuations_with_angle_at_least(const Sdg& graph, const std::vector<Point3>& points,
                                                const std::vector<Box>& boxes, const AngleThreshold& angle_min);

// The strongly connected components of the continuation graph. Every closed
// walk (every ring) lies inside one non-trivial component, so a walk never
// needs to leave the component of its first directed edge, and directed edges
// in trivial components (open curves, dead ends) start no walk at all. This
// keeps long open chains from costing a walk per vertex.
struct ContinuationComponents {
  std::vector<std::size_t> first;      // node (u → v) = first[v] + position of u in nb[v]
  std::vector<std::size_t> component;  // per node
  std::vector<std::size_t> size;       // per component
  std::vector<char> single_cycle;      // per component: every node has exactly one successor inside it
  std::vector<std::size_t> head;       // per node: that successor, for nodes of single-cycle components

  explicit ContinuationComponents(const Continuations& c);
  std::size_t node(const Continuations& c, std::size_t u, std::size_t v) const {
    return first[v] + std::size_t(std::lower_bound(c.nb[v].begin(), c.nb[v].end(), u) - c.nb[v].begin());
  }
};

}  // namespace sdg
