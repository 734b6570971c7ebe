#include "sdg/spatial/edge_length_order.hpp"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <numeric>

namespace sdg {
namespace {

using Interval = CGAL::Interval_nt<true>;

struct IntervalPoint {
  Interval x, y, z;
};

Interval squared(Interval v) { return CGAL::square(v); }

}  // namespace

bool shorter_edge(const std::vector<Point3>& points, const EdgeKey& a, const EdgeKey& b) {
  const int c = cmp(squared_distance(points[a.first], points[a.second]),
                    squared_distance(points[b.first], points[b.second]));
  return c != 0 ? c < 0 : a < b;
}

void sort_by_length(const std::vector<Point3>& points, std::vector<EdgeKey>& edges) {
  std::vector<IntervalPoint> approx(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    approx[i] = {CGAL::to_interval(points[i].x), CGAL::to_interval(points[i].y), CGAL::to_interval(points[i].z)};
  std::vector<Interval> length(edges.size());
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const IntervalPoint& p = approx[edges[k].first];
    const IntervalPoint& q = approx[edges[k].second];
    length[k] = squared(p.x - q.x) + squared(p.y - q.y) + squared(p.z - q.z);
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

}  // namespace sdg
