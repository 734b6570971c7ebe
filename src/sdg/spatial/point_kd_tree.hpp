// A static kd-tree over the canonical points for box queries (Rules 2, Step 2).
//
// Each point is represented by its conservative box (spatial/box.hpp), so a
// query returns EVERY point whose exact position lies in the query box (and
// possibly a few more that lie just outside it); callers then decide exactly.
// Build O(n log n), query O(log n + reported).
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/spatial/box.hpp"

#include <cstddef>
#include <vector>

namespace sdg {

class PointKdTree {
 public:
  explicit PointKdTree(const std::vector<Point3>& points);

  // Appends to out every point index whose box meets `query`, in increasing order.
  void points_in_box(const Box& query, std::vector<std::size_t>& out) const;

 private:
  struct Node {
    Box bounds;
    std::size_t begin, end;   // range in order_
    std::size_t left, right;  // children, 0 = leaf
  };
  std::size_t build(std::size_t begin, std::size_t end);

  std::vector<Box> boxes_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
};

}  // namespace sdg
