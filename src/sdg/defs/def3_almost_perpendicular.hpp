// Definition 3 (Almost Perpendicular), Mencl & Müller: "Two vectors v1 and v2
// are considered to be almost perpendicular if the smaller of the two angles
// enclosed between v1, v2 always exceeds the value
// almost_perpendicular_classifier_anglemin (e.g. 60 degrees)."
//
// Reading (docs/spec/def3.md): the two angles enclosed by the lines of v1 and
// v2 are α = angle(v1, v2) and 180° − α; the smaller exceeds θ strictly
// ("exceeds": >), i.e. θ < α < 180° − θ. A zero vector encloses no angle and
// is never almost perpendicular to anything.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/exact/angle_predicates.hpp"

namespace sdg {

struct Def3 {
  explicit Def3(const Params& params);
  AngleThreshold angle_min;       // θ = almost_perpendicular_classifier_anglemin
  AngleThreshold angle_min_supp;  // 180° − θ
};

// True when the smaller angle between the lines of u and v exceeds θ (exact).
bool almost_perpendicular(const Vector3& u, const Vector3& v, const Def3& def);

}  // namespace sdg
