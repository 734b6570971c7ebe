#include "sdg/exact/edge_length_order.hpp"

#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/interval.hpp"

#include <algorithm>
#include <numeric>

namespace sdg {
namespace {

using EdgeKey = std::pair<std::size_t, std::size_t>;

Interval squared(Interval v) { return CGAL::square(v); }

}  // namespace

bool shorter_edge(const std::vector<Point3>& points, const EdgeKey& a, const EdgeKey& b) {
  const int c = cmp(squared_distance(points[a.first], points[a.second]),
                    squared_distance(points[b.first], points[b.second]));
  return c != 0 ? c < 0 : a < b;
}

namespace {

// enclosure(i) encloses points[i].
template <class Enclosure>
void sort_by_length(const std::vector<Point3>& points, std::vector<EdgeKey>& edges, Enclosure enclosure) {
  std::vector<Interval> length(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const IntervalVector3 d = enclosure(edges[k].first) - enclosure(edges[k].second);
    length[k] = squared(d.x) + squared(d.y) + squared(d.z);
  }
  std::vector<std::size_t> order(edges.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (length[i].sup() < length[j].inf()) return true;
    if (length[j].sup() < length[i].inf()) return false;
    return shorter_edge(points, edges[i], edges[j]);
  });
  std::vector<EdgeKey> sorted(edges.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = edges[order[k]];
  edges = std::move(sorted);
}

}  // namespace

void sort_by_length(const std::vector<Point3>& points, std::vector<EdgeKey>& edges) {
  sort_by_length(points, edges, [&](std::size_t i) { return interval_of(points[i]); });
}

void sort_by_length(const EnclosedPoints& points, std::vector<EdgeKey>& edges) {
  sort_by_length(points.exact(), edges, [&](std::size_t i) { return interval_of(points.box(i)); });
}

}  // namespace sdg
