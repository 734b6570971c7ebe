#include "sdg/rules/rule07_search_space.hpp"

namespace sdg {

Rule07::Rule07(const Params& params)
    : angle_min(params.search_space_anglemin), angle_min_supp(180 - params.search_space_anglemin) {}

bool in_search_space(const std::vector<Point3>& points, const EdgeKey& e, const EdgeKey& e1, const Rule07& rule) {
  const Point3 &a = points[e.first], &b = points[e.second], &c = points[e1.first], &d = points[e1.second];
  const Vector3 v{c.x + d.x - a.x - b.x, c.y + d.y - a.y - b.y, c.z + d.z - a.z - b.z};
  if (is_zero(v)) return false;
  const Vector3 along = b - a;
  return compare_angle(v, along, rule.angle_min) != CGAL::SMALLER &&
         compare_angle(v, along, rule.angle_min_supp) != CGAL::LARGER;
}

std::optional<bool> in_search_space_filtered(const SegmentEnclosure& e, const SegmentEnclosure& e1,
                                             const Rule07& rule) {
  return midpoint_offset_angle_in_band(e, e1, rule.angle_min, rule.angle_min_supp);
}

}  // namespace sdg
