#include "sdg/defs/def4_almost_parallel.hpp"

namespace sdg {

Def4::Def4(const Params& params)
    : angle_max(params.almost_parallel_classifier_anglemax),
      angle_max_supp(180 - params.almost_parallel_classifier_anglemax) {}

bool almost_parallel(const Vector3& u, const Vector3& v, const Def4& def) {
  if (is_zero(u) || is_zero(v)) return false;
  return compare_angle(u, v, def.angle_max) == CGAL::SMALLER || compare_angle(u, v, def.angle_max_supp) == CGAL::LARGER;
}

std::optional<bool> almost_parallel_filtered(const IntervalVector3& iu, const IntervalVector3& iv, const Def4& def) {
  if (!certainly_nonzero(iu) || !certainly_nonzero(iv)) return std::nullopt;
  const std::optional<Comparison> below = compare_angle_filtered(iu, iv, def.angle_max);
  if (below == CGAL::SMALLER) return true;
  const std::optional<Comparison> above = compare_angle_filtered(iu, iv, def.angle_max_supp);
  if (above == CGAL::LARGER) return true;
  if (below && above) return false;
  return std::nullopt;
}

}  // namespace sdg
