#include "sdg/spatial/face_box_tree.hpp"

#include <algorithm>

namespace sdg {
namespace {

template <class BoxOf>
Box corners_box(const Face& f, BoxOf box_of) {
  Box box = box_of(f[0]);
  for (int i = 1; i < 3; ++i) {
    const Box b = box_of(f[i]);
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], b.lo[k]);
      box.hi[k] = std::max(box.hi[k], b.hi[k]);
    }
  }
  return box;
}

}  // namespace

Box triangle_box(const std::vector<Point3>& points, const Face& f) {
  return corners_box(f, [&](std::size_t i) { return point_box(points[i]); });
}

Box triangle_box(const EnclosedPoints& points, const Face& f) {
  return corners_box(f, [&](std::size_t i) -> const Box& { return points.box(i); });
}

void FaceBoxTree::query(const Box& box, std::vector<std::size_t>& out) const {
  std::vector<EdgeKey> hits;
  tree_.query(box, hits);
  for (const EdgeKey& h : hits) out.push_back(h.first);
}

}  // namespace sdg
