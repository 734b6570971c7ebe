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

std::optional<bool> in_search_space_filtered(const IntervalVector3& v, const IntervalVector3& along,
                                             const Rule07& rule) {
  if (!certainly_nonzero(v) || !certainly_nonzero(along)) return std::nullopt;
  const std::optional<Comparison> low = compare_angle_filtered(v, along, rule.angle_min);
  if (low == CGAL::SMALLER) return false;
  const std::optional<Comparison> high = compare_angle_filtered(v, along, rule.angle_min_supp);
  if (high == CGAL::LARGER) return false;
  if (low && high) return true;
  return std::nullopt;
}

}  // namespace sdg
