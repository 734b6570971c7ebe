#include "sdg/spatial/point_kd_tree.hpp"

#include <algorithm>

namespace sdg {
namespace {

constexpr std::size_t kLeafSize = 8;

Box merged(const Box& a, const Box& b) {
  Box m;
  for (int k = 0; k < 3; ++k) {
    m.lo[k] = std::min(a.lo[k], b.lo[k]);
    m.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return m;
}

}  // namespace

PointKdTree::PointKdTree(const std::vector<Point3>& points) {
  boxes_.reserve(points.size());
  for (const Point3& p : points) boxes_.push_back(point_box(p));
  order_.resize(points.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  nodes_.reserve(2 * points.size() / kLeafSize + 2);
  if (!points.empty()) build(0, points.size());
}

std::size_t PointKdTree::build(std::size_t begin, std::size_t end) {
  const std::size_t id = nodes_.size();
  nodes_.push_back({boxes_[order_[begin]], begin, end, 0, 0});
  Box bounds = boxes_[order_[begin]];
  for (std::size_t i = begin + 1; i < end; ++i) bounds = merged(bounds, boxes_[order_[i]]);
  nodes_[id].bounds = bounds;
  if (end - begin <= kLeafSize) return id;
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (bounds.hi[k] - bounds.lo[k] > bounds.hi[axis] - bounds.lo[axis]) axis = k;
  const std::size_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::size_t a, std::size_t b) {
                     const double ca = boxes_[a].lo[axis] + boxes_[a].hi[axis];
                     const double cb = boxes_[b].lo[axis] + boxes_[b].hi[axis];
                     return ca != cb ? ca < cb : a < b;
                   });
  const std::size_t left = build(begin, mid);
  const std::size_t right = build(mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

void PointKdTree::points_in_box(const Box& query, std::vector<std::size_t>& out) const {
  if (nodes_.empty()) return;
  const std::size_t first = out.size();
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!boxes_intersect(node.bounds, query)) continue;
    if (node.left == 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        if (boxes_intersect(boxes_[order_[i]], query)) out.push_back(order_[i]);
    } else {
      stack.push_back(node.left);
      stack.push_back(node.right);
    }
  }
  std::sort(out.begin() + std::ptrdiff_t(first), out.end());
}

}  // namespace sdg
