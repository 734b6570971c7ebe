#include "sdg/exact/enclosed_points.hpp"

namespace sdg {

EnclosedPoints::EnclosedPoints(const std::vector<Point3>& points) : points_(points) {
  boxes_.reserve(points.size());
  for (const Point3& p : points) boxes_.push_back(point_box(p));
}

}  // namespace sdg
