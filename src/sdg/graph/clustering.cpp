#include "sdg/graph/clustering.hpp"

namespace sdg {

std::vector<std::size_t> component_labels(const Sdg& graph) {
  const std::size_t n = graph.vertex_count();
  std::vector<std::size_t> label(n, n);
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] != n) continue;
    label[s] = s;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (std::size_t w : graph.neighbours(v))
        if (label[w] == n) {
          label[w] = s;
          stack.push_back(w);
        }
    }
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
