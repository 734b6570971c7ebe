#include "sdg/spatial/face_box_tree.hpp"

#include <algorithm>

namespace sdg {

Box triangle_box(const std::vector<Point3>& points, const Face& f) {
  Box box = point_box(points[f[0]]);
  for (int i = 1; i < 3; ++i) {
    const Box b = point_box(points[f[i]]);
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = std::min(box.lo[k], b.lo[k]);
      box.hi[k] = std::max(box.hi[k], b.hi[k]);
    }
  }
  return box;
}

void FaceBoxTree::query(const Box& box, std::vector<std::size_t>& out) const {
  std::vector<EdgeKey> hits;
  tree_.query(box, hits);
  for (const EdgeKey& h : hits) out.push_back(h.first);
}

}  // namespace sdg
