// The checker's own exact arithmetic: points and vectors of GMP rationals and
// the few operations the checks need. The checker shares no arithmetic with the
// pipeline (docs/spec/certificate.md, "Independence"); the readers' points are
// copied into these types once (to_exact_points).
#pragma once

#include "sdg/io/raw_mesh.hpp"

#include <gmpxx.h>

#include <vector>

namespace sdg::verify {

using Rational = mpq_class;

// n/d in canonical form (gmpxx's two-argument constructor does not
// canonicalize, and GMP's equality and arithmetic assume canonical operands).
inline Rational ratio(long n, long d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

struct ExactVector {
  Rational x, y, z;
};

struct ExactPoint {
  Rational x, y, z;
};

inline ExactVector operator-(const ExactPoint& a, const ExactPoint& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline ExactVector operator*(const Rational& s, const ExactVector& v) { return {s * v.x, s * v.y, s * v.z}; }
inline Rational dot(const ExactVector& a, const ExactVector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline ExactVector cross(const ExactVector& a, const ExactVector& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Rational squared_length(const ExactVector& v) { return dot(v, v); }
inline bool is_zero(const ExactVector& v) { return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0; }
inline bool operator==(const ExactPoint& a, const ExactPoint& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
inline bool operator!=(const ExactPoint& a, const ExactPoint& b) { return !(a == b); }
// Lexicographic order on (x, y, z).
inline bool lexicographically_less(const ExactPoint& a, const ExactPoint& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

// The readers' points as the checker's points (exact copies).
inline std::vector<ExactPoint> to_exact_points(const std::vector<Point3>& points) {
  std::vector<ExactPoint> out;
  out.reserve(points.size());
  for (const Point3& p : points) out.push_back({p.x, p.y, p.z});
  return out;
}

}  // namespace sdg::verify
