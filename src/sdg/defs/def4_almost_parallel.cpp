#include "sdg/defs/def4_almost_parallel.hpp"

namespace sdg {

Def4::Def4(const Params& params)
    : angle_max(params.almost_parallel_classifier_anglemax),
      angle_max_supp(180 - params.almost_parallel_classifier_anglemax) {}

bool almost_parallel(const Vector3& u, const Vector3& v, const Def4& def) {
  if (is_zero(u) || is_zero(v)) return false;
  return compare_angle(u, v, def.angle_max) == CGAL::SMALLER || compare_angle(u, v, def.angle_max_supp) == CGAL::LARGER;
}

// Almost parallel iff the angle is not in [θ, 180° − θ].
std::optional<bool> almost_parallel_filtered(const SegmentEnclosure& e, const SegmentEnclosure& f, const Def4& def) {
  const std::optional<bool> apart = direction_angle_in_band(e, f, def.angle_max, def.angle_max_supp);
  if (!apart) return std::nullopt;
  return !*apart;
}

}  // namespace sdg
