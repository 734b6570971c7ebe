#include "sdg/exact/segment_enclosure.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {
namespace {

std::optional<bool> angle_in_band(const IntervalVector3& u, const IntervalVector3& v, const AngleThreshold& low,
                                  const AngleThreshold& high) {
  if (!certainly_nonzero(u) || !certainly_nonzero(v)) return std::nullopt;
  const std::optional<Comparison> above_low = compare_angle_filtered(u, v, low);
  if (above_low == CGAL::SMALLER) return false;
  const std::optional<Comparison> below_high = compare_angle_filtered(u, v, high);
  if (below_high == CGAL::LARGER) return false;
  if (above_low && below_high) return true;
  return std::nullopt;
}

}  // namespace

SegmentEnclosure::SegmentEnclosure(const Point3& a, const Point3& b) {
  const IntervalVector3 ia = interval_of(a), ib = interval_of(b);
  direction_ = box_of(ib - ia);
  sum_ = box_of(IntervalVector3{ia.x + ib.x, ia.y + ib.y, ia.z + ib.z});
}

std::optional<bool> direction_angle_in_band(const SegmentEnclosure& e, const SegmentEnclosure& f,
                                            const AngleThreshold& low, const AngleThreshold& high) {
  return angle_in_band(interval_of(e.direction()), interval_of(f.direction()), low, high);
}

std::optional<bool> midpoint_offset_angle_in_band(const SegmentEnclosure& e, const SegmentEnclosure& f,
                                                  const AngleThreshold& low, const AngleThreshold& high) {
  return angle_in_band(interval_of(f.sum()) - interval_of(e.sum()), interval_of(e.direction()), low, high);
}

}  // namespace sdg
