// Exact similarity transforms for the invariance properties: rational
// translations, positive rational scalings and exact rational rotations (the
// rotation of the quaternion (w, a, b, c), whose matrix has rational entries
// over w² + a² + b² + c²: orthogonal exactly).
#pragma once

#include "sdg/exact/rational.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace sdg::proptest {

struct Rotation {
  std::array<std::array<Rational, 3>, 3> m;
};

inline Rotation rotation_from_quaternion(const Rational& w, const Rational& a, const Rational& b, const Rational& c) {
  const Rational n = w * w + a * a + b * b + c * c;
  Rotation r;
  r.m[0] = {(w * w + a * a - b * b - c * c) / n, 2 * (a * b - w * c) / n, 2 * (a * c + w * b) / n};
  r.m[1] = {2 * (a * b + w * c) / n, (w * w - a * a + b * b - c * c) / n, 2 * (b * c - w * a) / n};
  r.m[2] = {2 * (a * c - w * b) / n, 2 * (b * c + w * a) / n, (w * w - a * a - b * b + c * c) / n};
  return r;
}

inline Point3 rotate(const Rotation& r, const Point3& p) {
  return {r.m[0][0] * p.x + r.m[0][1] * p.y + r.m[0][2] * p.z, r.m[1][0] * p.x + r.m[1][1] * p.y + r.m[1][2] * p.z,
          r.m[2][0] * p.x + r.m[2][1] * p.y + r.m[2][2] * p.z};
}

inline std::vector<Point3> translated(std::vector<Point3> points, const Vector3& t) {
  for (Point3& p : points) p = {p.x + t.x, p.y + t.y, p.z + t.z};
  return points;
}

inline std::vector<Point3> scaled(std::vector<Point3> points, const Rational& s) {
  for (Point3& p : points) p = {p.x * s, p.y * s, p.z * s};
  return points;
}

inline std::vector<Point3> rotated(std::vector<Point3> points, const Rotation& r) {
  for (Point3& p : points) p = rotate(r, p);
  return points;
}

// True when no two point pairs have the same exact squared distance: then no
// length order of the pipeline needs its index tie-break, so an exact rotation
// must give the same result up to the relabelling.
inline bool all_pair_lengths_distinct(const std::vector<Point3>& points) {
  std::vector<Rational> lengths;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) lengths.push_back(squared_distance(points[i], points[j]));
  std::sort(lengths.begin(), lengths.end());
  return std::adjacent_find(lengths.begin(), lengths.end()) == lengths.end();
}

}  // namespace sdg::proptest
