// Certified angle predicates (DESIGN §3): every angle rule of the paper is a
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

#include <memory>

namespace sdg {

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

 private:
  Rational degrees_;
  int cos_sign_ = 0;
  bool rational_cos_squared_ = false;
  Rational cos_squared_;  // valid when rational_cos_squared_
  std::unique_ptr<Bounds> first_bounds_;
};

// angle(u, v) compared with θ. Precondition: u and v are non-zero.
Comparison compare_angle(const Vector3& u, const Vector3& v, const AngleThreshold& theta);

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
