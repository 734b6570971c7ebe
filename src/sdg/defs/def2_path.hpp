// Definition 2 (path), Mencl & Müller: "a cycle free list (minimum two edges)
// of pairwise adjacent edges where all incident angles between two edges
// exceed a minimum value path_classifier_anglemin" (170°).
//
// Readings (docs/spec/def2.md): "exceed a minimum value" is angle >= minimum,
// as for rings; "cycle free" means the vertices x0 .. xk are distinct. An edge
// is a path edge when it lies on some path, i.e. when at one of its end points
// another edge continues it straight (angle >= minimum). Step 3 reports the
// MAXIMAL paths (not every sub-list, which would be quadratic in the length);
// a straight cycle (all angles >= minimum, also where it closes) is reported
// once as a closed path instead of as its m maximal open sub-paths.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/exact/angle_predicates.hpp"

namespace sdg {

struct Def2 {
  explicit Def2(const Params& params);
  AngleThreshold angle_min;  // path_classifier_anglemin
};

// The edges va and vb continue each other straight enough for a path.
bool path_angle_holds(const Point3& a, const Point3& v, const Point3& b, const Def2& def);

}  // namespace sdg
