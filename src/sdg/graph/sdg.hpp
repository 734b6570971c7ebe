// The surface description graph SDG(k): a Boost.Graph adjacency_list over the
// canonical point indices. Each edge remembers the step that added it, its
// feature classes (Step 3: ring, path) and a stable id in order of insertion.
// The out-edges of a vertex are a sorted vector without duplicates
// (sorted_vecS, graph/sorted_vec_selector.hpp: the documented container_gen
// customisation), so iteration is in vertex order, exactly as with setS (the
// result never depends on insertion history), parallel edges are impossible,
// and no vertex allocates a tree node per incident edge.
#pragma once

#include "sdg/core/edge_key.hpp"

#include "sdg/graph/sorted_vec_selector.hpp"  // before any Boost.Graph header

#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <memory>
#include <vector>

namespace sdg {

enum Feature : unsigned { kNoFeature = 0, kRing = 1u << 0, kPath = 1u << 1 };

struct EdgeInfo {
  int step = 0;              // the step (1..7) that added the edge
  unsigned features = 0;     // bit set of Feature
  std::size_t id = 0;        // stable insertion id
};

using SdgGraph = boost::adjacency_list<sorted_vecS, boost::vecS, boost::undirectedS, boost::no_property, EdgeInfo>;
using Vertex = SdgGraph::vertex_descriptor;
// The graph is held through a pointer because adjacency_list has no move
// constructor (a "move" would copy every edge): moving an Sdg is O(1), and a
// moved-from Sdg may only be assigned to or destroyed.
class Sdg {
 public:
  explicit Sdg(std::size_t vertex_count = 0) : graph_(std::make_unique<SdgGraph>(vertex_count)) {}
  Sdg(const Sdg& other) : graph_(std::make_unique<SdgGraph>(*other.graph_)), next_id_(other.next_id_) {}
  Sdg(Sdg&&) noexcept = default;
  Sdg& operator=(const Sdg& other) { return *this = Sdg(other); }
  Sdg& operator=(Sdg&&) noexcept = default;

  // Adds ab (a != b); false when it is already there.
  bool add_edge(std::size_t a, std::size_t b, int step);
  bool has_edge(std::size_t a, std::size_t b) const;
  void remove_edge(std::size_t a, std::size_t b);

  std::size_t vertex_count() const { return boost::num_vertices(*graph_); }
  std::size_t edge_count() const { return boost::num_edges(*graph_); }
  std::size_t degree(std::size_t v) const { return boost::out_degree(v, *graph_); }
  // Neighbours of v in increasing index order.
  std::vector<std::size_t> neighbours(std::size_t v) const;
  // Every edge as (smaller, larger), sorted.
  std::vector<EdgeKey> edges() const;
  const EdgeInfo& info(std::size_t a, std::size_t b) const;
  EdgeInfo& info(std::size_t a, std::size_t b);

  const SdgGraph& graph() const { return *graph_; }

 private:
  std::unique_ptr<SdgGraph> graph_;
  std::size_t next_id_ = 0;
};

}  // namespace sdg
