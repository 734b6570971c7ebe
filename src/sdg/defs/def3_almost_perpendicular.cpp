#include "sdg/defs/def3_almost_perpendicular.hpp"

namespace sdg {

Def3::Def3(const Params& params)
    : angle_min(params.almost_perpendicular_classifier_anglemin),
      angle_min_supp(180 - params.almost_perpendicular_classifier_anglemin) {}

bool almost_perpendicular(const Vector3& u, const Vector3& v, const Def3& def) {
  if (is_zero(u) || is_zero(v)) return false;
  return compare_angle(u, v, def.angle_min) == CGAL::LARGER && compare_angle(u, v, def.angle_min_supp) == CGAL::SMALLER;
}

}  // namespace sdg
