// Definition 1 (ring), Mencl & Müller: a cycle in the graph with
//  1. all angles between two adjacent edges >= ring_classifier_anglemin (135°);
//  2. the normals of the triangles (ring edge, centre of gravity g of the ring
//     points) differ on average by at most ring_classifier_percentagemax from
//     the normal of the ring's approximated tangent plane;
//  3. the projection of the ring's edges onto that plane has no intersections;
//  4. for three consecutive directed edges e1, e2, e3, e1 × e2 has the same
//     orientation as e1 × e3 ("the edges describe a left (right) turn").
//
// Readings (docs/spec/def1.md):
//  - "exceed a minimum value": angle >= minimum (a regular octagon, 135°, is a ring).
//  - Tangent plane: through g with the Newell normal N = Σ ni, where
//    ni = (vi − g) × (vi+1 − g) are the triangle normals (exact; N is twice the
//    vector area of the ring polygon). N = 0: no plane, not a ring.
//  - Condition 2: the deviation of ni from N is dev_i = 1 − sign(c)·c² with
//    c = cos∠(ni, N) (0 when parallel, 1 when perpendicular, 2 when opposite;
//    sin² of the angle on the front side; rational, monotone in the angle);
//    dev_i = 1 for a degenerate triangle (ni = 0). The ring satisfies it when
//    the mean of dev_i is <= ring_classifier_percentagemax / 100.
//  - Condition 3: the projected closed edges of the cycle meet only where
//    consecutive edges share their point; a projected edge of length 0 fails.
//  - Condition 4: literally (e1 × e2)·(e1 × e3) > 0 for every three
//    consecutive edges, cyclically; a zero cross product has no orientation
//    and fails. This rejects every zig-zag (alternating turns).
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/features.hpp"

#include <vector>

namespace sdg {

struct Def1 {
  explicit Def1(const Params& params);
  AngleThreshold angle_min;     // ring_classifier_anglemin
  Rational percentage_max;      // ring_classifier_percentagemax
};

// Condition 1 at v for the ring edges va, vb.
bool ring_angle_holds(const Point3& a, const Point3& v, const Point3& b, const Def1& def);

// Condition 4 for the directed edges p0p1, p1p2, p2p3.
bool ring_turn_holds(const Point3& p0, const Point3& p1, const Point3& p2, const Point3& p3);

struct RingCheck {
  int failed_condition = 0;     // 0: a ring; otherwise the first condition (1..4) that fails
  Ring ring;                    // vertices as given; normal and centroid (when computed)
};

// Decides Definition 1 for the simple cycle `cycle` (m >= 3 distinct vertices).
RingCheck check_ring(const std::vector<Point3>& points, const std::vector<std::size_t>& cycle, const Def1& def);

}  // namespace sdg
