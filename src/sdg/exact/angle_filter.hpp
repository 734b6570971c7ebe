// The exact angle predicate of exact/angle_predicates.hpp behind an interval
// filter on boxes of the points computed once, for the hot loops of Steps 2
// and 3 (docs/spec/exact.md, "Filters").
//
// compare(a, o, b) returns exactly compare_angle(p[a] − p[o], p[b] − p[o], θ):
// the signs and the comparison d² ⋚ cos²θ·|u|²|v|² are first evaluated in
// interval arithmetic on the conservative point boxes and a certified interval
// of cos²θ; only when an interval contains 0 does it call the exact predicate.
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/box.hpp"

#include <vector>

namespace sdg {

class AngleFilter {
 public:
  // `boxes[i]` = point_box(points[i]). Both must outlive the filter.
  AngleFilter(const std::vector<Point3>& points, const std::vector<Box>& boxes, const AngleThreshold& theta);

  // angle(p[a] − p[o], p[b] − p[o]) compared with θ. Precondition: a != o != b.
  Comparison compare(std::size_t a, std::size_t o, std::size_t b) const;

 private:
  const std::vector<Point3>& points_;
  const std::vector<Box>& boxes_;
  const AngleThreshold& theta_;
  double cos_squared_lo_, cos_squared_hi_;  // a certified enclosure of cos²θ
};

// point_box of every point.
std::vector<Box> point_boxes(const std::vector<Point3>& points);

}  // namespace sdg
