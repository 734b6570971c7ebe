#include "sdg/spatial/point_kd_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>
#include <utility>

namespace sdg {
namespace {

constexpr std::size_t kLeafSize = 8;
constexpr std::size_t kMaxStack = 130;

// inner lies inside outer (then every box inside inner meets outer).
bool box_inside(const Box& inner, const Box& outer) {
  for (int k = 0; k < 3; ++k)
    if (inner.lo[k] < outer.lo[k] || inner.hi[k] > outer.hi[k]) return false;
  return true;
}

Box merged(const Box& a, const Box& b) {
  Box m;
  for (int k = 0; k < 3; ++k) {
    m.lo[k] = std::min(a.lo[k], b.lo[k]);
    m.hi[k] = std::max(a.hi[k], b.hi[k]);
  }
  return m;
}

std::vector<Box> boxes_of(const std::vector<Point3>& points) {
  std::vector<Box> boxes;
  boxes.reserve(points.size());
  for (const Point3& p : points) boxes.push_back(point_box(p));
  return boxes;
}

}  // namespace

PointKdTree::PointKdTree(const std::vector<Point3>& points) : PointKdTree(boxes_of(points)) {}

PointKdTree::PointKdTree(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  const std::size_t n = boxes_.size();
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = i;
  nodes_.reserve(2 * n / kLeafSize + 2);
  if (n > 0) build(0, n);
  // From here on boxes_[i] is the box of point order_[i]: a leaf's boxes lie side by side.
  std::vector<Box> ordered;
  ordered.reserve(order_.size());
  for (std::size_t i : order_) ordered.push_back(boxes_[i]);
  boxes_ = std::move(ordered);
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
  // Collected in a buffer kept per thread, then appended at once: one
  // allocation of `out` instead of one per doubling (the callers' vectors are
  // short-lived).
  thread_local std::vector<std::size_t> found;
  found.clear();
  // Depth-first on a fixed stack: the tree is balanced (median splits), so
  // its depth is below 64 and the stack never holds more than depth + 1 nodes.
  std::size_t stack[kMaxStack];
  std::size_t top = 0;
  stack[top++] = 0;
  while (top != 0) {
    const Node& node = nodes_[stack[--top]];
    if (!boxes_intersect(node.bounds, query)) continue;
    if (box_inside(node.bounds, query)) {  // every point box below the node meets the query
      found.insert(found.end(), order_.begin() + std::ptrdiff_t(node.begin), order_.begin() + std::ptrdiff_t(node.end));
    } else if (node.left == 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        if (boxes_intersect(boxes_[i], query)) found.push_back(order_[i]);
    } else {
      stack[top++] = node.left;
      stack[top++] = node.right;
    }
  }
  std::sort(found.begin(), found.end());
  out.insert(out.end(), found.begin(), found.end());
}

void PointKdTree::visit_nearest_first(const Box& query, const std::function<double(std::size_t)>& visit) const {
  if (nodes_.empty()) return;
  // (bound, is_node, id): a point is visited before a node of the same bound
  // only matters for the order, never for what is visited before the cut-off.
  using Item = std::tuple<double, bool, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  queue.emplace(squared_distance_lower_bound(nodes_[0].bounds, query), true, 0);
  double cutoff = std::numeric_limits<double>::infinity();
  while (!queue.empty()) {
    const auto [bound, is_node, id] = queue.top();
    if (bound > cutoff) return;
    queue.pop();
    if (!is_node) {
      cutoff = visit(id);
      continue;
    }
    const Node& node = nodes_[id];
    if (node.left == 0) {
      for (std::size_t i = node.begin; i < node.end; ++i)
        queue.emplace(squared_distance_lower_bound(boxes_[i], query), false, order_[i]);
    } else {
      queue.emplace(squared_distance_lower_bound(nodes_[node.left].bounds, query), true, node.left);
      queue.emplace(squared_distance_lower_bound(nodes_[node.right].bounds, query), true, node.right);
    }
  }
}

double squared_distance_lower_bound(const Box& a, const Box& b) {
  // In round-to-nearest: each of the at most 5 operations on the gaps (all
  // >= 0) errs by a factor of at most 1 + 2^-53, so s <= exact·(1 + 2^-53)^5,
  // and s·(1 − 2^-50) is below the exact value. Results near the subnormal
  // range or not finite (where relative bounds fail) give the bound 0.
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({0.0, b.lo[k] - a.hi[k], a.lo[k] - b.hi[k]});
    s += gap * gap;
  }
  if (!(s >= 0x1p-900) || !std::isfinite(s)) return 0;
  return s * (1 - 0x1p-50);
}

double squared_distance_upper_bound(const Box& a, const Box& b) {
  // As above with s >= exact·(1 − 2^-53)^5; the absolute term covers the
  // subnormal range, where each operation errs by at most 2^-1075.
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double extent = std::max(a.hi[k] - b.lo[k], b.hi[k] - a.lo[k]);  // >= 0 for boxes with lo <= hi
    s += extent * extent;
  }
  if (!std::isfinite(s)) return std::numeric_limits<double>::infinity();
  return s * (1 + 0x1p-50) + 0x1p-1000;
}

}  // namespace sdg
