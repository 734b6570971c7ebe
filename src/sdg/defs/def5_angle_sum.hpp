// Exact sums of angles, for Definition 5's "sum of all angles between the
// incident triangles" (DESIGN §3).
//
// An angle between two rational vectors u, v is kept exactly as d = u·v and
// N = |u|²|v|²; key = sign(d)·d²/N is a strictly decreasing function of the
// angle, so two angles are equal iff their keys are (exact). It also carries a
// certified double enclosure of its value in radians (MPFR, directed rounding).
//
// compare_angle_sums(A, B) decides Σ A ⋚ Σ B exactly and always terminates:
//  1. equal angles on both sides cancel (equal keys);
//  2. nothing left: EQUAL; else interval enclosures of ΣA − ΣB, in doubles and
//     then in MPFR at 128 .. 1024 bits, decide when they exclude 0;
//  3. otherwise |ΣA − ΣB| < 2^-1000 < π/2, and the exact fallback compares
//     arguments of products of unnormalised complex numbers: with
//     z = d + i·sqrt(N − d²) (arg z = the angle), Z = Π_A z · Π_B conj(z) has
//     arg Z ≡ ΣA − ΣB (mod 2π), so ΣA − ΣB has the sign of Im Z, and is 0 iff
//     Im Z = 0. Im Z is a polynomial in square roots of rationals; its sign is
//     decided by CORE::Expr (exact, separation bounds).
#pragma once

#include "sdg/exact/angle_predicates.hpp"

#include <vector>

namespace sdg {

struct ExactAngle {
  Rational dot;    // d = u·v
  Rational norms;  // N = |u|²|v|² > 0
  Rational key;    // sign(d)·d²/N, decreasing in the angle
  double lo = 0, hi = 0;  // certified enclosure of the angle in radians
};

// Precondition: u, v non-zero.
ExactAngle make_exact_angle(const Vector3& u, const Vector3& v);
// The same from d = u·v and N = |u|²|v|² > 0.
ExactAngle make_exact_angle(const Rational& dot, const Rational& norms);

// Counters of how comparisons were decided (docs and tests).
struct AngleSumStats {
  std::size_t cancelled = 0, doubles = 0, mpfr = 0, exact = 0;
};

// Σ a ⋚ Σ b, exactly. The vectors are taken by value (sorted inside).
Comparison compare_angle_sums(std::vector<const ExactAngle*> a, std::vector<const ExactAngle*> b,
                              AngleSumStats* stats = nullptr);

// A certified enclosure [lo, hi] of Σ a in radians (double rounding outward).
void enclose_angle_sum(const std::vector<const ExactAngle*>& a, double& lo, double& hi);

}  // namespace sdg
