#include "sdg/graph/clustering.hpp"

#include <boost/graph/connected_components.hpp>

namespace sdg {

std::vector<std::size_t> component_labels(const Sdg& graph) {
  const std::size_t n = graph.vertex_count();
  std::vector<std::size_t> component(n);
  boost::connected_components(graph.graph(), component.data());
  // Boost numbers the components as its search meets them, from vertex 0 up:
  // the first vertex of each component seen here is its smallest.
  std::vector<std::size_t> smallest(n, n), label(n);
  for (std::size_t v = 0; v < n; ++v) {
    std::size_t& first = smallest[component[v]];
    if (first == n) first = v;
    label[v] = first;
  }
  return label;
}

ObjectCount count_objects(const Sdg& graph) {
  const std::vector<std::size_t> label = component_labels(graph);
  ObjectCount count;
  for (std::size_t v = 0; v < label.size(); ++v) {
    if (label[v] != v) continue;  // count each component at its smallest vertex
    if (graph.degree(v) == 0)
      ++count.isolated_points;
    else
      ++count.with_edges;
  }
  return count;
}

}  // namespace sdg
