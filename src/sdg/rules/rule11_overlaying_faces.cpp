#include "sdg/rules/rule11_overlaying_faces.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/exact/length_predicates.hpp"
#include "sdg/exact/point_filters.hpp"
#include "sdg/rules/rule_set.hpp"
#include "sdg/spatial/box.hpp"

#include <algorithm>

namespace sdg {

Rule11::Rule11(const Params& params)
    : overlay(params.overlay_anglemin),
      bounded(params.overlay_anglemin < 90),
      reach(bounded ? tan_upper_bound(params.overlay_anglemin) : Rational(0)) {}

namespace {

// The exact test (the header's overlays_face) after the filter.
// Precondition: p is none of a, b, c.
// Precondition: the filter has said "maybe" for p.
bool overlays_face_after_filter(const Point3& a, const Point3& b, const Point3& c, const Point3& p, const Rule11& rule) {
  const Vector3 n = cross(b - a, c - a);
  const Point3* corner[3] = {&a, &b, &c};
  // The projection of p lies in the closed triangle iff p is on the inner side
  // (or on the plane through the edge orthogonal to abc) of each edge.
  for (int k = 0; k < 3; ++k) {
    const Point3& x = *corner[k];
    const Point3& y = *corner[(k + 1) % 3];
    if (sgn(dot(cross(y - x, p - x), n)) < 0) return false;
  }
  for (int k = 0; k < 3; ++k) {
    const Point3& x = *corner[k];
    const Point3& y = *corner[(k + 1) % 3];
    const Point3& z = *corner[(k + 2) % 3];
    if (is_zero(cross(y - x, p - x))) return true;  // p on the edge xy
    if (compare_dihedral_angle(x, y, z, p, rule.overlay) != CGAL::LARGER) return true;
  }
  return false;
}

Verdict first_violator(const EnclosedPoints& points, const Face& f, const Rule11& rule,
                       const std::vector<std::size_t>& order) {
  const Point3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
  const TriangleProjectionFilter filter(points.box(f[0]), points.box(f[1]), points.box(f[2]));
  for (std::size_t i : order)  // the points are distinct: a corner is one of the indices of f
    if (i != f[0] && i != f[1] && i != f[2] && !filter.certainly_outside(points.box(i)) &&
        overlays_face_after_filter(a, b, c, points[i], rule))
      return Verdict::rejected_by_point(i);
  return Verdict::accept();
}

}  // namespace

bool overlays_face(const Point3& a, const Point3& b, const Point3& c, const Point3& p, const Rule11& rule) {
  if (p == a || p == b || p == c) return false;
  return !TriangleProjectionFilter(a, b, c).certainly_outside(p) && overlays_face_after_filter(a, b, c, p, rule);
}

Verdict rule11_overlaying_faces_brute(const EnclosedPoints& points, const Face& candidate, const Rule11& rule) {
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return first_violator(points, candidate, rule, all);
}

Verdict rule11_overlaying_faces_indexed(const EnclosedPoints& points, const Face& candidate,
                                        const Rule11& rule, const PointKdTree& index) {
  if (!rule.bounded) return rule11_overlaying_faces_brute(points, candidate, rule);
  // The longest edge xy of the candidate (the first of equally long ones).
  std::size_t x = candidate[0], y = candidate[1];
  for (const auto& [u, v] : {EdgeKey{candidate[0], candidate[2]}, EdgeKey{candidate[1], candidate[2]}})
    if (longer(points, u, v, x, y)) x = u, y = v;
  // box(abc) grown by reach·L = box(xy grown by reach·L) ∪ box(z grown by reach·L).
  const std::size_t z = candidate[0] + candidate[1] + candidate[2] - x - y;
  Box box = segment_reach_box(points.box(x), points.box(y), rule.reach);
  const Box corner = ball_box(points.box(z), points.box(x), points.box(y), rule.reach);
  for (int k = 0; k < 3; ++k) {
    box.lo[k] = std::min(box.lo[k], corner.lo[k]);
    box.hi[k] = std::max(box.hi[k], corner.hi[k]);
  }
  std::vector<std::size_t> near;
  index.points_in_box(box, near);
  return first_violator(points, candidate, rule, near);
}

TriangleTest rule11_triangle_form(const StepInputs& inputs) {
  const EnclosedPoints& points = inputs.context.enclosed();
  const PointKdTree* index = inputs.points_index;
  return [&points, index, rule = Rule11(inputs.context.params)](const TriangleCandidate& t) {
    return index ? rule11_overlaying_faces_indexed(points, t.face, rule, *index)
                 : rule11_overlaying_faces_brute(points, t.face, rule);
  };
}

}  // namespace sdg
