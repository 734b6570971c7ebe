// The canonical points beside their enclosures, computed once per run: the
// box of point i (exact/box.hpp, [inf, sup] of each coordinate's interval_of)
// stored at index i, so that the interval filters in front of the exact
// predicates read a point's enclosure by its index instead of converting its
// rationals again at every call (docs/spec/exact.md, "Filters"). A filter
// given a stored box answers exactly as from the point itself: the box is
// the enclosure it would compute.
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <vector>

namespace sdg {

class EnclosedPoints {
 public:
  // Keeps a reference to `points`, which must outlive it and not change.
  explicit EnclosedPoints(const std::vector<Point3>& points);

  const Point3& operator[](std::size_t i) const { return points_[i]; }
  const Box& box(std::size_t i) const { return boxes_[i]; }
  std::size_t size() const { return points_.size(); }
  const std::vector<Point3>& exact() const { return points_; }
  // Usable wherever the points themselves are read.
  operator const std::vector<Point3>&() const { return points_; }  // NOLINT(google-explicit-constructor)
  const std::vector<Box>& boxes() const { return boxes_; }

 private:
  const std::vector<Point3>& points_;
  std::vector<Box> boxes_;  // boxes_[i] = point_box(points_[i])
};

}  // namespace sdg
