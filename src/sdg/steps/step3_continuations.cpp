#include "sdg/steps/step3_continuations.hpp"

#include "sdg/exact/angle_filter.hpp"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/strong_components.hpp>

namespace sdg {

Continuations continuations_with_angle_at_least(const Sdg& graph, const std::vector<Point3>& points,
                                                const std::vector<Box>& boxes, const AngleThreshold& angle_min) {
  const AngleFilter angle(points, boxes, angle_min);
  return Continuations(graph, [&](std::size_t u, std::size_t v, std::size_t w) {
    return angle.compare(u, v, w) != CGAL::SMALLER;
  });
}

ContinuationComponents::ContinuationComponents(const Continuations& c) {
  const std::size_t n = c.nb.size();
  first.assign(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v) first[v + 1] = first[v] + c.nb[v].size();
  const std::size_t nodes = first[n];
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  Graph graph(nodes);
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < c.nb[v].size(); ++k)
      for (std::size_t w : c.next[v][k]) boost::add_edge(first[v] + k, node(c, v, w), graph);
  component.assign(nodes, 0);
  size.assign(boost::strong_components(graph, component.data()), 0);
  for (std::size_t x = 0; x < nodes; ++x) ++size[component[x]];
  constexpr std::size_t kNone = std::size_t(-1);
  single_cycle.assign(size.size(), 1);
  head.assign(nodes, kNone);
  for (std::size_t x = 0; x < nodes; ++x) {
    std::size_t inside = 0;
    for (const auto arc : boost::make_iterator_range(boost::out_edges(x, graph))) {
      const std::size_t y = boost::target(arc, graph);
      if (component[y] == component[x]) {
        ++inside;
        head[x] = y;
      }
    }
    if (inside != 1) single_cycle[component[x]] = 0;
  }
}

}  // namespace sdg
