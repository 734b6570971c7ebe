// RapidCheck generators of exact point sets (proptests/README.md): uniform random samples
// of spheres, tori, plane patches and cylinders, integer grids with many ties,
// clustered blobs, near-degenerate sets (collinear, exactly cospherical), and
// Poisson-disk samples (a minimum spacing, the gallery's `pd-*` kinds:
// tools/examples/poisson_disk.hpp) of a sphere, hemisphere, open cylinder,
// torus and Moebius strip. A set is drawn as (shape, size 4..400, seed), so
// RapidCheck shrinks it by size and the seed reproduces it exactly.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/testing/random_points.hpp"

#include "tools/examples/poisson_disk.hpp"

#include <rapidcheck.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace sdg::proptest {

enum class Shape {
  sphere, torus, plane, cylinder, grid, blobs, collinear, cospherical,
  pd_sphere, pd_hemisphere, pd_cylinder, pd_torus, pd_mobius
};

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
    case Shape::pd_sphere: return "pd-sphere";
    case Shape::pd_hemisphere: return "pd-hemisphere";
    case Shape::pd_cylinder: return "pd-cylinder";
    case Shape::pd_torus: return "pd-torus";
    case Shape::pd_mobius: return "pd-mobius";
  }
  return "?";
}

// Every shape, in the order point_set_case draws from.
inline const std::vector<Shape>& all_shapes() {
  static const std::vector<Shape> shapes = {
      Shape::sphere,    Shape::torus,        Shape::plane,         Shape::cylinder,    Shape::grid,
      Shape::blobs,     Shape::collinear,    Shape::cospherical,   Shape::pd_sphere,   Shape::pd_hemisphere,
      Shape::pd_cylinder, Shape::pd_torus,   Shape::pd_mobius};
  return shapes;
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

// The candidate stream of a Poisson-disk shape: uniform on the surface (the
// gallery's random samplers, tools/examples/sample_points.cpp).
inline std::function<sdg_examples::P(sdg_examples::Sampler&)> pd_candidate(Shape shape) {
  using sdg_examples::P;
  using sdg_examples::Sampler;
  constexpr double kTwoPi = 2 * sdg_examples::kPi;
  auto sphere = [](Sampler& s) {
    const double z = s.uniform(-1, 1), t = s.uniform(0, kTwoPi), r = std::sqrt(1 - z * z);
    return P{r * std::cos(t), r * std::sin(t), z};
  };
  switch (shape) {
    case Shape::pd_hemisphere:
      return [sphere](Sampler& s) {
        P p = sphere(s);
        p.z = std::fabs(p.z);
        return p;
      };
    case Shape::pd_cylinder:
      return [](Sampler& s) {
        const double t = s.uniform(0, kTwoPi);
        return P{std::cos(t), std::sin(t), s.uniform(-1, 1)};
      };
    case Shape::pd_torus:  // R = 1, r = 0.35, area-uniform by rejection
      return [](Sampler& s) {
        for (;;) {
          const double u = s.uniform(0, kTwoPi), v = s.uniform(0, kTwoPi);
          if (s.uniform() * 1.35 > 1 + 0.35 * std::cos(v)) continue;
          const double w = 1 + 0.35 * std::cos(v);
          return P{w * std::cos(u), w * std::sin(u), 0.35 * std::sin(v)};
        }
      };
    case Shape::pd_mobius:  // centre radius 1, half width 0.3
      return [](Sampler& s) {
        const double u = s.uniform(0, kTwoPi), v = s.uniform(-0.3, 0.3);
        const double w = 1 + v * std::cos(u / 2);
        return P{w * std::cos(u), w * std::sin(u), v * std::sin(u / 2)};
      };
    default: return sphere;
  }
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
    case Shape::pd_sphere:
    case Shape::pd_hemisphere:
    case Shape::pd_cylinder:
    case Shape::pd_torus:
    case Shape::pd_mobius:  // about n points (dart throwing stops when the surface is full)
      for (const sdg_examples::P& p :
           sdg_examples::poisson_disk(pd_candidate(shape), n, seed, [](const sdg_examples::P&) { return 1.0; }, 1.0))
        out.push_back(RandomPoints::point(p.x, p.y, p.z));
      return out;
  }
  return out;
}

inline rc::Gen<PointSetCase> point_set_case(std::size_t max_size = 400) {
  return rc::gen::apply(
      [](Shape shape, std::size_t size, std::uint64_t seed) {
        return PointSetCase{shape, size, seed, make_points(shape, size, seed)};
      },
      rc::gen::elementOf(all_shapes()), rc::gen::inRange<std::size_t>(4, max_size + 1),
      rc::gen::arbitrary<std::uint64_t>());
}

// A small positive or negative rational with a decimal-friendly denominator.
inline rc::Gen<Rational> small_rational() {
  return rc::gen::apply([](int num, int den_exp) { return ratio(num, 1 << den_exp); },
                        rc::gen::inRange(-1000, 1001), rc::gen::inRange(0, 6));
}

}  // namespace sdg::proptest
