#include "sdg/defs/def1_ring.hpp"

#include "sdg/exact/angle_key.hpp"
#include "sdg/exact/turn_predicate.hpp"

namespace sdg {
namespace {

// Scalar of the orientation of the projection of pqr onto the plane ⊥ n.
int projected_orientation(const Point3& p, const Point3& q, const Point3& r, const Vector3& n) {
  return sgn(dot(cross(q - p, r - p), n));
}

// (n·n) times the dot product of the projections of w1 and w2 onto the plane ⊥ n.
Rational projected_dot(const Vector3& w1, const Vector3& w2, const Vector3& n) {
  return dot(w1, w2) * dot(n, n) - dot(w1, n) * dot(w2, n);
}

// r lies on the projected closed segment pq, given that the projections are collinear.
bool on_projected_segment(const Point3& p, const Point3& q, const Point3& r, const Vector3& n) {
  return sgn(projected_dot(r - p, q - p, n)) >= 0 && sgn(projected_dot(r - q, p - q, n)) >= 0;
}

bool projected_segments_meet(const Point3& p1, const Point3& p2, const Point3& p3, const Point3& p4,
                             const Vector3& n) {
  const int d1 = projected_orientation(p3, p4, p1, n), d2 = projected_orientation(p3, p4, p2, n);
  const int d3 = projected_orientation(p1, p2, p3, n), d4 = projected_orientation(p1, p2, p4, n);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_projected_segment(p3, p4, p1, n)) || (d2 == 0 && on_projected_segment(p3, p4, p2, n)) ||
         (d3 == 0 && on_projected_segment(p1, p2, p3, n)) || (d4 == 0 && on_projected_segment(p1, p2, p4, n));
}

}  // namespace

Def1::Def1(const Params& params)
    : angle_min(params.ring_classifier_anglemin), percentage_max(params.ring_classifier_percentagemax) {}

bool ring_angle_holds(const Point3& a, const Point3& v, const Point3& b, const Def1& def) {
  return compare_angle(a - v, b - v, def.angle_min) != CGAL::SMALLER;
}

bool ring_turn_holds(const Point3& p0, const Point3& p1, const Point3& p2, const Point3& p3) {
  return turns_agree(p0, p1, p2, p3);
}

RingCheck check_ring(const std::vector<Point3>& points, const std::vector<std::size_t>& cycle, const Def1& def) {
  RingCheck result;
  result.ring.vertices = cycle;
  const std::size_t m = cycle.size();
  auto at = [&](std::size_t i) -> const Point3& { return points[cycle[i % m]]; };
  // 1. angles
  for (std::size_t i = 0; i < m; ++i)
    if (!ring_angle_holds(at(i + m - 1), at(i), at(i + 1), def)) return result.failed_condition = 1, result;
  // centroid and Newell normal
  Point3 g{0, 0, 0};
  for (std::size_t i = 0; i < m; ++i) g = {g.x + at(i).x, g.y + at(i).y, g.z + at(i).z};
  g = {g.x / Rational(long(m)), g.y / Rational(long(m)), g.z / Rational(long(m))};
  std::vector<Vector3> triangle_normals(m);
  Vector3 n{0, 0, 0};
  for (std::size_t i = 0; i < m; ++i) {
    triangle_normals[i] = cross(at(i) - g, at(i + 1) - g);
    n = n + triangle_normals[i];
  }
  result.ring.centroid = g;
  result.ring.normal = n;
  // 2. mean deviation of the triangle normals from N
  if (is_zero(n)) return result.failed_condition = 2, result;
  const Rational nn = dot(n, n);
  Rational deviation_sum = 0;
  for (const Vector3& t : triangle_normals) {
    if (is_zero(t)) {
      deviation_sum += 1;
      continue;
    }
    deviation_sum += 1 - angle_key(dot(t, n), dot(t, t) * nn);  // 1 − sign(cos)·cos² of the deviation
  }
  if (deviation_sum * 100 > def.percentage_max * Rational(long(m))) return result.failed_condition = 2, result;
  // 3. no intersections of the projected edges
  for (std::size_t i = 0; i < m; ++i) {
    const Vector3 e = at(i + 1) - at(i);
    if (is_zero(cross(e, n))) return result.failed_condition = 3, result;  // projects to a point
    // consecutive edges at at(i+1): only the common point, i.e. not folded back onto each other
    const Point3 &p = at(i), &v = at(i + 1), &q = at(i + 2);
    if (m > 2 && projected_orientation(p, v, q, n) == 0 && sgn(projected_dot(p - v, q - v, n)) > 0)
      return result.failed_condition = 3, result;
    for (std::size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1) continue;  // adjacent through the closing vertex
      if (projected_segments_meet(at(i), at(i + 1), at(j), at(j + 1), n)) return result.failed_condition = 3, result;
    }
  }
  // 4. consistent turns
  for (std::size_t i = 0; i < m; ++i)
    if (!ring_turn_holds(at(i), at(i + 1), at(i + 2), at(i + 3))) return result.failed_condition = 4, result;
  return result;
}

}  // namespace sdg
