// RapidCheck generators of exact point sets (issue 7): random samples of
// spheres, tori, plane patches and cylinders, integer grids with many ties,
// clustered blobs, and near-degenerate sets (collinear, exactly cospherical).
// A set is drawn as (shape, size 4..400, seed), so RapidCheck shrinks it by
// size and the seed reproduces it exactly.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/testing/random_points.hpp"

#include <rapidcheck.h>

#include <cmath>
#include <string>
#include <vector>

namespace sdg::proptest {

enum class Shape { sphere, torus, plane, cylinder, grid, blobs, collinear, cospherical };

inline const char* shape_name(Shape s) {
  switch (s) {
    case Shape::sphere: return "sphere";
    case Shape::torus: return "torus";
    case Shape::plane: return "plane";
    case Shape::cylinder: return "cylinder";
    case Shape::grid: return "grid";
    case Shape::blobs: return "blobs";
    case Shape::collinear: return "collinear";
    case Shape::cospherical: return "cospherical";
  }
  return "?";
}

struct PointSetCase {
  Shape shape;
  std::size_t size;
  std::uint64_t seed;
  std::vector<Point3> points;
};

inline void showValue(const PointSetCase& c, std::ostream& os) {
  os << shape_name(c.shape) << " n=" << c.size << " seed=" << c.seed << " (" << c.points.size() << " points)";
}

inline std::vector<Point3> make_points(Shape shape, std::size_t n, std::uint64_t seed) {
  testing::RandomPoints random(seed);
  using testing::RandomPoints;
  std::vector<Point3> out;
  switch (shape) {
    case Shape::sphere: return random.sphere(n);
    case Shape::plane: return random.plane(n);
    case Shape::blobs: return random.blobs(n);
    case Shape::collinear: return random.collinear(n);
    case Shape::torus:
      for (std::size_t i = 0; i < n; ++i) {
        const double u = random.uniform(0, 6.283185307179586), v = random.uniform(0, 6.283185307179586);
        const double w = 1 + 0.35 * std::cos(v);
        out.push_back(RandomPoints::point(w * std::cos(u), w * std::sin(u), 0.35 * std::sin(v)));
      }
      return out;
    case Shape::cylinder:
      for (std::size_t i = 0; i < n; ++i) {
        const double t = random.uniform(0, 6.283185307179586);
        out.push_back(RandomPoints::point(std::cos(t), std::sin(t), random.uniform(-1, 1)));
      }
      return out;
    case Shape::grid: {
      const int side = std::max(2, int(std::cbrt(double(n))));
      return RandomPoints::grid(side, side, std::max(1, int(n) / (side * side)));
    }
    case Shape::cospherical:
      // Inverse stereographic projection of rational (s, t): exactly on the unit sphere.
      for (std::size_t i = 0; i < n; ++i) {
        const Rational s = ratio(random.integer(-40, 40), random.integer(1, 9));
        const Rational t = ratio(random.integer(-40, 40), random.integer(1, 9));
        const Rational d = s * s + t * t + 1;
        out.push_back({2 * s / d, 2 * t / d, (s * s + t * t - 1) / d});
      }
      return out;
  }
  return out;
}

inline rc::Gen<PointSetCase> point_set_case(std::size_t max_size = 400) {
  return rc::gen::apply(
      [](Shape shape, std::size_t size, std::uint64_t seed) {
        return PointSetCase{shape, size, seed, make_points(shape, size, seed)};
      },
      rc::gen::element(Shape::sphere, Shape::torus, Shape::plane, Shape::cylinder, Shape::grid, Shape::blobs,
                       Shape::collinear, Shape::cospherical),
      rc::gen::inRange<std::size_t>(4, max_size + 1), rc::gen::arbitrary<std::uint64_t>());
}

// A small positive or negative rational with a decimal-friendly denominator.
inline rc::Gen<Rational> small_rational() {
  return rc::gen::apply([](int num, int den_exp) { return ratio(num, 1 << den_exp); },
                        rc::gen::inRange(-1000, 1001), rc::gen::inRange(0, 6));
}

}  // namespace sdg::proptest
