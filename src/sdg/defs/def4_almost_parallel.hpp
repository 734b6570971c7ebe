// Definition 4 (Almost Parallel), Mencl & Müller: "Two edges e1 and e2 are
// considered to be almost parallel if the smaller of the two angles enclosed
// is below almost_parallel_classifier_anglemax" (30°).
//
// Reading (docs/spec/def4.md): edges are undirected, so the two angles are
// α = angle(b1 − a1, b2 − a2) and 180° − α; "below" is strict: α < θ or
// α > 180° − θ. A degenerate edge (zero vector) is parallel to nothing.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/segment_enclosure.hpp"

#include <optional>

namespace sdg {

struct Def4 {
  explicit Def4(const Params& params);
  AngleThreshold angle_max;       // θ = almost_parallel_classifier_anglemax
  AngleThreshold angle_max_supp;  // 180° − θ
};

// True when the smaller angle between the lines of u and v is below θ (exact).
bool almost_parallel(const Vector3& u, const Vector3& v, const Def4& def);

// The same decision for the edges e = ab and f = cd (u = b − a, v = d − c)
// taken on their enclosures when the filter decides it (both directions
// certainly non-zero, each needed comparison decided); nullopt otherwise
// (then almost_parallel decides).
std::optional<bool> almost_parallel_filtered(const SegmentEnclosure& e, const SegmentEnclosure& f, const Def4& def);

}  // namespace sdg
