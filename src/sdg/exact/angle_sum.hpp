// Exact sums of angles, for Definition 5's "sum of all angles between the
// incident triangles": every decision exact, computed exact only on demand
// (docs/spec/def5.md, docs/spec/exact.md).
//
// An angle between two rational vectors u, v carries a certified double
// enclosure [lo, hi] of its value in radians, and, computed only when a
// comparison needs it, its exact form d = u·v, N = |u|²|v|² and
// key = sign(d)·d²/N (exact/angle_key.hpp), a strictly decreasing function of
// the angle (two angles are equal iff their keys are). A dihedral angle is built from its four
// points: the enclosure comes from interval arithmetic on their coordinates
// (no GMP), the exact form from the points when first asked for.
//
// compare_angle_sums(A, B) decides Σ A ⋚ Σ B exactly and always terminates:
//  1. the interval sums of the enclosures decide when they do not overlap;
//  2. equal angles on both sides cancel: the same object as it is, others by
//     equal exact keys (only angles whose enclosure overlaps one on the other
//     side can be equal, only they are made exact); nothing left: EQUAL;
//  3. enclosures of ΣA − ΣB, in doubles and then in MPFR at 128 .. 1024 bits,
//     decide when they exclude 0;
//  4. otherwise |ΣA − ΣB| < 2^-1000 < π/2, and the exact fallback compares
//     arguments of products of unnormalised complex numbers: with
//     z = d + i·sqrt(N − d²) (arg z = the angle), Z = Π_A z · Π_B conj(z) has
//     arg Z ≡ ΣA − ΣB (mod 2π), so ΣA − ΣB has the sign of Im Z, and is 0 iff
//     Im Z = 0. Im Z is a polynomial in square roots of rationals; its sign is
//     decided by CORE::Expr (exact, separation bounds).
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/angle_key.hpp"
#include "sdg/exact/enclosed_points.hpp"

#include <memory>
#include <vector>

namespace sdg {

class ExactAngle {
 public:
  // The angle between u and v, exact at once. Precondition: u, v non-zero.
  ExactAngle(const Vector3& u, const Vector3& v);
  // The interior dihedral angle at the edge p x between the faces p x a and
  // p x b: the angle between the normals (x − p)×(a − p) and (x − p)×(b − p),
  // exact on demand. The points must outlive the angle. Precondition: neither
  // face is degenerate.
  ExactAngle(const Point3& p, const Point3& x, const Point3& a, const Point3& b);
  // The same for points[p], points[x], points[a], points[b], enclosed from their stored boxes.
  ExactAngle(const EnclosedPoints& points, std::size_t p, std::size_t x, std::size_t a, std::size_t b);

  double lo = 0, hi = 0;  // certified enclosure of the angle in radians

  // The exact form, computed on first use and kept.
  const Rational& dot() const { return exact().dot; }
  const Rational& norms() const { return exact().norms; }
  const Rational& key() const { return exact().key; }
  bool has_exact() const { return exact_ != nullptr; }

 private:
  struct Exact {
    Rational dot, norms, key;
  };
  const Exact& exact() const;
  void enclose_from_exact();
  void enclose_dihedral(const Box& p, const Box& x, const Box& a, const Box& b);  // from the corners' enclosures
  const Point3* corners_[4] = {nullptr, nullptr, nullptr, nullptr};  // p, x, a, b of a dihedral angle
  mutable std::unique_ptr<const Exact> exact_;
};

// The angle between u and v (exact at once). Precondition: u, v non-zero.
inline ExactAngle make_exact_angle(const Vector3& u, const Vector3& v) { return ExactAngle(u, v); }

// Counters of how comparisons were decided (docs and tests).
struct AngleSumStats {
  std::size_t cancelled = 0, doubles = 0, mpfr = 0, exact = 0;
};

// A certified enclosure [lo, hi] of a sum of angles in radians: each add
// rounds the bounds outward (Definition 5's branch and bound keeps the value
// of a partial triangulation and its upper bounds in it).
class AngleSumBounds {
 public:
  AngleSumBounds() = default;  // the empty sum: [0, 0]
  AngleSumBounds(double lo, double hi) : lo_(lo), hi_(hi) {}
  void add(double lo, double hi);
  void add(const ExactAngle& a) { add(a.lo, a.hi); }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  double lo_ = 0, hi_ = 0;
};

// Σ a ⋚ Σ b, exactly (as multisets of angles). The vectors are taken by value
// (sorted inside).
Comparison compare_angle_sums(std::vector<const ExactAngle*> a, std::vector<const ExactAngle*> b,
                              AngleSumStats* stats = nullptr);

// A certified enclosure [lo, hi] of Σ a in radians (double rounding outward).
void enclose_angle_sum(const std::vector<const ExactAngle*>& a, double& lo, double& hi);

}  // namespace sdg
