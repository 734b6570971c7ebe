// Certified one-sided filters on exact points, in front of the exact tests of
// Rules 1, 2 and 11: each answers "certainly not" from interval arithmetic on
// enclosures of the coordinates (no exact subtraction), and "maybe" otherwise,
// so that the caller runs its exact test only then (docs/spec/exact.md,
// "Filters"). The forms on boxes take the points' enclosures (point_box, or
// a stored table: exact/enclosed_points.hpp) and answer as the forms on the
// points do.
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

namespace sdg {

// False only when the closest points a + s(b − a), c + t(d − c) of the lines ab
// and cd certainly do not both lie strictly inside their segments (0 < s < 1,
// 0 < t < 1), the lines being certainly not parallel; true otherwise (Rule 1).
bool closest_points_may_be_interior(const Point3& a, const Point3& b, const Point3& c, const Point3& d);
bool closest_points_may_be_interior(const Box& a, const Box& b, const Box& c, const Box& d);

// The same question with its certain yes: kInterior when the lines are
// certainly not parallel and both closest points certainly lie strictly
// inside their segments, kNotInterior when closest_points_may_be_interior is
// false, kUndecided otherwise.
enum class ClosestPoints { kNotInterior, kInterior, kUndecided };
ClosestPoints closest_points_interior(const Box& a, const Box& b, const Box& c, const Box& d);

// Whether p may be beside the segment ab (Rule 2): possible is false only when
// an angle at a or b of the triangle abp is certainly >= 90°; certain_at_a
// (certain_at_b) when the angle at a (at b) is certainly below 90°.
struct BesideSegmentFilter {
  bool possible, certain_at_a, certain_at_b;
};
BesideSegmentFilter beside_segment_filter(const Point3& a, const Point3& b, const Point3& p);

// Prepared once per triangle abc (Rule 11): certainly_outside(p) is true only
// when the projection of p onto the plane of abc certainly falls outside the
// triangle (p strictly on the outer side of an edge): (e × (p − c))·n < 0 for
// an edge e from corner c and the normal n, evaluated as (p − c)·(n × e), with
// n × e enclosed once per triangle.
class TriangleProjectionFilter {
 public:
  TriangleProjectionFilter(const Point3& a, const Point3& b, const Point3& c);
  TriangleProjectionFilter(const Box& a, const Box& b, const Box& c);
  bool certainly_outside(const Point3& p) const;
  bool certainly_outside(const Box& p) const;

 private:
  Box corner_[3], inward_[3];  // enclosures of the corners and of n × (each edge vector)
};

}  // namespace sdg
