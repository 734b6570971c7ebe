// Exact comparison of the angle between two vectors with a threshold given in
// degrees (the checker's own predicate, independent of src/sdg/exact).
//
// Used by Rule 12 (dihedral angle below facepair_anglemin), the thin-triangle
// bound (Rule 2's angle thin_triangle_anglemin) and Rule 11 (overlay_anglemin).
// For u, v non-zero with d = u·v, N = |u|²|v|², cos(angle) = d/√N, and
//   angle < θ  ⇔  cos(angle) > cos θ,
// decided by the signs of d and cos θ and, when they agree, by d²/N ⋚ cos²θ.
// cos²θ = (1 + cos 2θ)/2 is rational exactly when 2θ ≡ 0, 60, 90, 120, 180,
// 240, 270, 300 (mod 360) (Niven); otherwise it is irrational and is bounded by
// an MPFR interval (mpfr_cosu with directed rounding, converted to rationals
// exactly) whose precision doubles until the rational d²/N falls outside it,
// which always happens since a rational never equals an irrational number.
// Overloads on interval enclosures filter: they answer only when certain.
#pragma once

#include "interval_vector.hpp"
#include "exact_vector.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace sdg::verify {

class AngleThreshold {
 public:
  // degrees in [0, 180]; throws std::invalid_argument otherwise.
  explicit AngleThreshold(const Rational& degrees);

  // sign(angle(u, v) − θ): −1 below, 0 equal, +1 above. u, v non-zero.
  int compare(const ExactVector& u, const ExactVector& v) const;

  // The same from interval enclosures of u and v, when they decide it.
  std::optional<int> compare(const IntervalVector3& u, const IntervalVector3& v) const;

  const Rational& degrees() const { return degrees_; }
  bool has_rational_squared_cosine() const { return exact_squared_cosine_.has_value(); }

  // sign(x − cos²θ) for a rational x, exact.
  int compare_with_squared_cosine(const Rational& x) const;

 private:
  Rational degrees_;
  int cosine_sign_;                                  // sign of cos θ
  std::optional<Rational> exact_squared_cosine_;     // when cos²θ is rational
  mutable std::vector<std::pair<Rational, Rational>> enclosures_;  // [lo, hi] of cos²θ, tightening
  Interval squared_cosine_interval_;                 // double enclosure of cos²θ, for the filter
};

// sign(angle(u1, v1) − angle(u2, v2)), exact; all vectors non-zero.
int compare_angles(const ExactVector& u1, const ExactVector& v1, const ExactVector& u2, const ExactVector& v2);

// The same from interval enclosures, when they decide it.
std::optional<int> compare_angles(const IntervalVector3& u1, const IntervalVector3& v1, const IntervalVector3& u2,
                                  const IntervalVector3& v2);

// The angle in degrees as a double, for reports only (never for a decision).
double approximate_degrees(const ExactVector& u, const ExactVector& v);

}  // namespace sdg::verify
