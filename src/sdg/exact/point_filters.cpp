#include "sdg/exact/point_filters.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {
bool closest_points_may_be_interior(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return closest_points_may_be_interior(point_box(a), point_box(b), point_box(c), point_box(d));
}

bool closest_points_may_be_interior(const Box& a, const Box& b, const Box& c, const Box& d) {
  return closest_points_interior(a, b, c, d) != ClosestPoints::kNotInterior;
}

ClosestPoints closest_points_interior(const Box& a, const Box& b, const Box& c, const Box& d) {
  const FastIntervalVector3 ia = unprotected(a), ib = unprotected(b), ic = unprotected(c), id = unprotected(d);
  const FastInterval::Protector upward;
  const FastIntervalVector3 u = ib - ia, v = id - ic, w = ia - ic;
  const FastInterval uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), uw = dot(u, w), vw = dot(v, w);
  // denom encloses uu·vv − uv² = |u × v|², s_num/denom and t_num/denom are s and t.
  const FastInterval denom = uu * vv - CGAL::square(uv);
  if (denom.inf() <= 0) return ClosestPoints::kUndecided;  // possibly parallel: let the exact test decide
  const FastInterval s_num = uv * vw - vv * uw, t_num = uu * vw - uv * uw;
  const FastInterval s_rest = s_num - denom, t_rest = t_num - denom;
  if (s_num.sup() <= 0 || s_rest.inf() >= 0 || t_num.sup() <= 0 || t_rest.inf() >= 0) return ClosestPoints::kNotInterior;
  if (s_num.inf() > 0 && s_rest.sup() < 0 && t_num.inf() > 0 && t_rest.sup() < 0) return ClosestPoints::kInterior;
  return ClosestPoints::kUndecided;
}

BesideSegmentFilter beside_segment_filter(const Point3& a, const Point3& b, const Point3& p) {
  const FastIntervalVector3 ia = unprotected_interval_of(a), ib = unprotected_interval_of(b),
                            ip = unprotected_interval_of(p);
  const FastInterval::Protector upward;
  const FastInterval at_a = dot(ib - ia, ip - ia), at_b = dot(ia - ib, ip - ib);
  return {at_a.sup() > 0 && at_b.sup() > 0, at_a.inf() > 0, at_b.inf() > 0};
}

TriangleProjectionFilter::TriangleProjectionFilter(const Point3& a, const Point3& b, const Point3& c)
    : TriangleProjectionFilter(point_box(a), point_box(b), point_box(c)) {}

TriangleProjectionFilter::TriangleProjectionFilter(const Box& a, const Box& b, const Box& c) {
  const FastIntervalVector3 corner[3] = {unprotected(a), unprotected(b), unprotected(c)};
  const FastInterval::Protector upward;
  const FastIntervalVector3 n = cross(corner[1] - corner[0], corner[2] - corner[0]);
  for (int k = 0; k < 3; ++k) {
    corner_[k] = box_of(corner[k]);
    inward_[k] = box_of(cross(n, corner[(k + 1) % 3] - corner[k]));
  }
}

bool TriangleProjectionFilter::certainly_outside(const Point3& p) const { return certainly_outside(point_box(p)); }

bool TriangleProjectionFilter::certainly_outside(const Box& p) const {
  const FastIntervalVector3 q = unprotected(p);
  const FastInterval::Protector upward;
  for (int k = 0; k < 3; ++k)
    if (dot(q - unprotected(corner_[k]), unprotected(inward_[k])).sup() < 0) return true;
  return false;
}

}  // namespace sdg
