#include "sdg/rules/rule12_face_pair_angle.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

namespace sdg {
namespace {

std::size_t third(const Face& f, std::size_t x, std::size_t y) {
  for (std::size_t v : f)
    if (v != x && v != y) return v;
  return f[0];
}

}  // namespace

Verdict rule12_face_pair_angle(const std::vector<Point3>& points, const FaceSet& faces, const Face& candidate,
                               const AngleThreshold& facepair_anglemin) {
  const EdgeKey edges[3] = {{candidate[0], candidate[1]}, {candidate[0], candidate[2]}, {candidate[1], candidate[2]}};
  for (const auto& [x, y] : edges) {
    const std::size_t z = third(candidate, x, y);
    for (std::size_t id : faces.at_edge(x, y)) {
      const Face& f = faces.faces()[id];
      const std::size_t w = third(f, x, y);
      if (compare_dihedral_angle(points[x], points[y], points[z], points[w], facepair_anglemin) == CGAL::SMALLER)
        return Verdict::rejected_by_face(f);
    }
  }
  return Verdict::accept();
}

TriangleTest rule12_triangle_form(const StepInputs& inputs) {
  const std::vector<Point3>& points = inputs.context.points.points;
  return [&points, facepair = AngleThreshold(inputs.context.params.facepair_anglemin)](const TriangleCandidate& t) {
    return rule12_face_pair_angle(points, t.faces, t.face, facepair);
  };
}

}  // namespace sdg
