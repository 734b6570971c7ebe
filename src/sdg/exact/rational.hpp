// Exact numbers and 3-vectors: GMP rationals (mpq_class), no floating point.
//
// Every coordinate is an exact rational parsed from its decimal text; every
// decision of the algorithm is a sign of a rational expression
// (docs/spec/exact.md, docs/spec/input.md).
// This header is deliberately light (gmpxx only) so that it can be included
// everywhere; CGAL types appear only inside the few .cpp files that need them.
#pragma once

#include <gmpxx.h>

namespace sdg {

using Rational = mpq_class;

// n/d in canonical form. gmpxx's two-argument constructor does NOT
// canonicalize, and GMP's arithmetic and comparisons assume canonical
// operands: always build fractions with this.
inline Rational ratio(const mpz_class& n, const mpz_class& d) {
  Rational q(n, d);
  q.canonicalize();
  return q;
}

struct Vector3 {
  Rational x, y, z;
};

struct Point3 {
  Rational x, y, z;
};

inline Vector3 operator-(const Point3& a, const Point3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vector3 operator-(const Vector3& v) { return {-v.x, -v.y, -v.z}; }
inline Vector3 operator+(const Vector3& a, const Vector3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vector3 operator-(const Vector3& a, const Vector3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vector3 operator*(const Rational& s, const Vector3& v) {
  return {s * v.x, s * v.y, s * v.z};
}

inline Rational dot(const Vector3& a, const Vector3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline Vector3 cross(const Vector3& a, const Vector3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

inline Rational squared_length(const Vector3& v) { return dot(v, v); }

inline Rational squared_distance(const Point3& a, const Point3& b) {
  return squared_length(a - b);
}

inline bool is_zero(const Vector3& v) {
  return sgn(v.x) == 0 && sgn(v.y) == 0 && sgn(v.z) == 0;
}

inline bool operator==(const Point3& a, const Point3& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
inline bool operator!=(const Point3& a, const Point3& b) { return !(a == b); }

// Lexicographic order on (x, y, z): the canonical order of the points
// (docs/spec/input.md).
inline bool lexicographically_less(const Point3& a, const Point3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace sdg
