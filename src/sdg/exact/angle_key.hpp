// The angle key: a rational that orders angles between vectors exactly
// (docs/spec/exact.md, "Angle keys"). For u, v non-zero with d = u·v and
// N = |u|²|v|²,
//   key(u, v) = sign(d)·d²/N = sign(cos)·cos²(angle(u, v)),
// strictly decreasing in the angle on [0°, 180°]: a larger key is a smaller
// angle, and two angles are equal iff their keys are. Step 7 sorts its edge
// pairs by it; Definition 5 cancels equal angles by it.
//
// AngleKeyBounds is a certified double enclosure of a key, computed from the
// points without exact arithmetic; compare_angle_key_bounds decides two keys
// when their enclosures are apart, and the caller compares the exact keys
// otherwise.
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <optional>

namespace sdg {

// sign(d)·d²/norms, the key of an angle whose vectors have dot product d and
// norms = |u|²|v|² > 0.
Rational angle_key(const Rational& d, const Rational& norms);
// key(u, v). Precondition: u, v non-zero.
Rational angle_key(const Vector3& u, const Vector3& v);
// key(a − p, b − p). Precondition: a != p, b != p.
Rational angle_key_at(const Point3& p, const Point3& a, const Point3& b);

// lo <= key <= hi, in doubles.
struct AngleKeyBounds {
  double lo, hi;
};

// A certified enclosure of angle_key_at(p, a, b), from interval arithmetic on
// the points (outward rounding). Precondition: a != p, b != p.
AngleKeyBounds angle_key_bounds_at(const Point3& p, const Point3& a, const Point3& b);
// The same from enclosures of p, a, b (point_box, or a stored table).
AngleKeyBounds angle_key_bounds_at(const Box& p, const Box& a, const Box& b);

// The sign of key x − key y when the enclosures decide it (−1 or 1), nullopt
// when they overlap (then compare the exact keys).
inline std::optional<int> compare_angle_key_bounds(const AngleKeyBounds& x, const AngleKeyBounds& y) {
  if (x.hi < y.lo) return -1;
  if (x.lo > y.hi) return 1;
  return std::nullopt;
}

}  // namespace sdg
