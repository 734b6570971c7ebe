// Certified angle predicates (docs/spec/exact.md): every angle rule of the paper is a
// three-way comparison of an angle with a threshold, or of two angles.
//
// Angles are those between two vectors, in [0°, 180°]. Thresholds are any
// rational number of degrees in [0, 180]. Results follow CGAL's convention:
// SMALLER means "the angle is smaller than the threshold (or the second
// angle)", EQUAL is returned only when the two are exactly equal.
//
//   angle(u, v) ⋚ θ  ⇔  compare cos: d = u·v against cos θ · |u||v|,
//   decided by signs and by d² ⋚ cos²θ · |u|²|v|².  cos²θ is rational when θ
//   is a multiple of 30° or 45° (Niven); otherwise it is bounded by an MPFR
//   interval whose precision is doubled until the comparison is decided,
//   which always terminates because a rational never equals an irrational.
#pragma once

#include "sdg/exact/rational.hpp"

#include <CGAL/enum.h>

#include <cstddef>
#include <memory>
#include <optional>

namespace CGAL {
template <bool Protected>
class Interval_nt;
}  // namespace CGAL

namespace sdg {

class EnclosedPoints;

using Comparison = CGAL::Comparison_result;

// A threshold angle in degrees, with cos²θ prepared once.
class AngleThreshold {
 public:
  // Precondition: 0 <= degrees <= 180 (throws std::invalid_argument otherwise).
  explicit AngleThreshold(const Rational& degrees);
  ~AngleThreshold();
  AngleThreshold(const AngleThreshold&);
  AngleThreshold& operator=(const AngleThreshold&);

  const Rational& degrees() const { return degrees_; }
  int cos_sign() const { return cos_sign_; }
  bool has_rational_cos_squared() const { return rational_cos_squared_; }
  const Rational& rational_cos_squared() const { return cos_squared_; }

  struct Bounds;  // an MPFR enclosure of cos²θ with rational end points

  // Compare the rational r with cos²θ.
  Comparison compare_with_cos_squared(const Rational& r) const;
  // A certified double enclosure of cos²θ (the interval filters).
  double cos_squared_lo() const { return cos_squared_lo_; }
  double cos_squared_hi() const { return cos_squared_hi_; }

 private:
  Rational degrees_;
  int cos_sign_ = 0;
  bool rational_cos_squared_ = false;
  Rational cos_squared_;  // valid when rational_cos_squared_
  double cos_squared_lo_ = 0, cos_squared_hi_ = 1;
  std::unique_ptr<Bounds> first_bounds_;
};

// Each comparison below first runs an interval filter (sdg/exact/interval.hpp) on
// the same formula and returns its answer when the intervals decide it; the
// exact rational computation runs only when they do not (docs/spec/exact.md).

// angle(u, v) compared with θ. Precondition: u and v are non-zero.
Comparison compare_angle(const Vector3& u, const Vector3& v, const AngleThreshold& theta);

// The angle at p between a − p and b − p compared with θ (compare_angle, with
// the filter run on the points, before any exact subtraction).
// Precondition: a != p, b != p.
Comparison compare_angle_at(const Point3& p, const Point3& a, const Point3& b, const AngleThreshold& theta);

template <class I>
struct BasicIntervalVector3;  // sdg/exact/interval.hpp
using IntervalVector3 = BasicIntervalVector3<CGAL::Interval_nt<true>>;

// The interval filter of compare_angle alone, on any enclosures u ∋ u*, v ∋ v*
// of two non-zero exact vectors: compare_angle(u*, v*, θ) when the intervals
// decide it, else nullopt (then the caller runs the exact predicate). It lets a
// caller that keeps enclosures of its points skip every exact subtraction.
std::optional<Comparison> compare_angle_filtered(const IntervalVector3& u, const IntervalVector3& v,
                                                 const AngleThreshold& theta);

// The sign (−1, 0, 1) of (b − a)·(d − c), exactly (an interval filter first):
// whether the directions of ab and cd make an acute, right or obtuse angle.
int sign_dot(const Point3& a, const Point3& b, const Point3& c, const Point3& d);

// p, a, b collinear (a == p or b == p included): (a − p) × (b − p) = 0 exactly.
bool collinear(const Point3& p, const Point3& a, const Point3& b);
// The same for points[p], points[a], points[b], filtered on their stored enclosures.
bool collinear(const EnclosedPoints& points, std::size_t p, std::size_t a, std::size_t b);

// angle(u1, v1) compared with angle(u2, v2). Precondition: all non-zero.
Comparison compare_angles(const Vector3& u1, const Vector3& v1,
                          const Vector3& u2, const Vector3& v2);

// Interior dihedral angle at edge ab between the faces abc and abd
// (folded shut: 0°, flat with c and d on opposite sides: 180°), compared with θ.
// It is the angle between the normals (b−a)×(c−a) and (b−a)×(d−a).
// Precondition: neither face is degenerate.
Comparison compare_dihedral_angle(const Point3& a, const Point3& b, const Point3& c,
                                  const Point3& d, const AngleThreshold& theta);

}  // namespace sdg
