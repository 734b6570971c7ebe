#include "sdg/rules/rule10_triangle_intersection.hpp"

namespace sdg {

Verdict rule10_triangle_intersection_brute(const FaceSet& faces, const Face& candidate,
                                           const TriangleIntersection& test) {
  for (const Face& f : faces.faces())
    if (test.intersect(candidate, f)) return Verdict::rejected_by_face(f);
  return Verdict::accept();
}

Verdict rule10_triangle_intersection_indexed(const std::vector<Point3>& points, const FaceSet& faces,
                                             const Face& candidate, const TriangleIntersection& test,
                                             const FaceBoxTree& index) {
  std::vector<std::size_t> near;
  index.query(triangle_box(points, candidate), near);
  for (std::size_t id : near) {
    if (id >= faces.size()) continue;  // a face removed again (the index keeps its box)
    const Face& f = faces.faces()[id];
    if (test.intersect(candidate, f)) return Verdict::rejected_by_face(f);
  }
  return Verdict::accept();
}

}  // namespace sdg
