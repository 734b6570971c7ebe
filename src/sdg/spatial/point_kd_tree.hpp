// A static kd-tree over the canonical points for box queries (Rules 2, Step 2)
// and nearest-first visits (Step 6's nearest associated edge).
//
// Each point is represented by its conservative box (spatial/box.hpp), so a
// query returns EVERY point whose exact position lies in the query box (and
// possibly a few more that lie just outside it); callers then decide exactly.
// Build O(n log n), query O(log n + reported).
//
// Nearest first: points come out of a priority queue of nodes and points keyed
// by a certified lower bound of the squared distance between their box and the
// query box (spatial/box.hpp boxes enclose the exact points, and the bound is
// rounded downward), so every point whose exact position lies within squared
// distance r of the query's exact point is visited before the search ends at
// cut-off r.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/spatial/box.hpp"

#include <cstddef>
#include <functional>
#include <vector>

namespace sdg {

class PointKdTree {
 public:
  explicit PointKdTree(const std::vector<Point3>& points);
  // The same tree from the points' boxes (boxes[i] = point_box(points[i])).
  explicit PointKdTree(std::vector<Box> boxes);

  // Appends to out every point index whose box meets `query`, in increasing order.
  void points_in_box(const Box& query, std::vector<std::size_t>& out) const;

  // Calls visit(i) for the points in increasing order of the lower bound of
  // their squared distance to `query` (equal bounds: smaller i first); visit
  // returns the cut-off, and the search ends once every point not yet visited
  // has a bound greater than the cut-off last returned (+inf: go on).
  void visit_nearest_first(const Box& query, const std::function<double(std::size_t)>& visit) const;

 private:
  struct Node {
    Box bounds;
    std::size_t begin, end;   // range in order_
    std::size_t left, right;  // children, 0 = leaf
  };
  std::size_t build(std::size_t begin, std::size_t end);

  std::vector<Box> boxes_;          // after the build, boxes_[i] is the box of point order_[i]
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

// Certified bounds of the squared distance between any point of a and any
// point of b (plain doubles with a relative margin, no rounding-mode switch).
double squared_distance_lower_bound(const Box& a, const Box& b);
double squared_distance_upper_bound(const Box& a, const Box& b);

}  // namespace sdg
