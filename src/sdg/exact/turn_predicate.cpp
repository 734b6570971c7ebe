#include "sdg/exact/turn_predicate.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {

bool turns_agree(const Point3& p0, const Point3& p1, const Point3& p2, const Point3& p3) {
  const Vector3 e1 = p1 - p0, e2 = p2 - p1, e3 = p3 - p2;
  return sgn(dot(cross(e1, e2), cross(e1, e3))) > 0;
}

bool turns_agree(const std::vector<Point3>& points, const std::vector<Box>& boxes, std::size_t i0, std::size_t i1,
                 std::size_t i2, std::size_t i3) {
  const IntervalVector3 q0 = interval_of(boxes[i0]), q1 = interval_of(boxes[i1]), q2 = interval_of(boxes[i2]),
                        q3 = interval_of(boxes[i3]);
  const IntervalVector3 e1 = q1 - q0, e2 = q2 - q1, e3 = q3 - q2;
  const Interval s = dot(cross(e1, e2), cross(e1, e3));
  if (s.inf() > 0) return true;
  if (s.sup() <= 0) return false;
  return turns_agree(points[i0], points[i1], points[i2], points[i3]);
}

}  // namespace sdg
