#include "sdg/defs/def2_path.hpp"

namespace sdg {

Def2::Def2(const Params& params) : angle_min(params.path_classifier_anglemin) {}

bool path_angle_holds(const Point3& a, const Point3& v, const Point3& b, const Def2& def) {
  return compare_angle_at(v, a, b, def.angle_min) != CGAL::SMALLER;  // filtered on the points
}

}  // namespace sdg
