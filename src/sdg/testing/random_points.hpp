// Deterministic exact point sets for tests: std::mt19937_64 (specified by the
// standard) turned into integers, then into rationals with 6 decimals.
// Header-only and test-only: nothing in sdg_core includes it.
#pragma once

#include "sdg/exact/rational.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace sdg::testing {

class RandomPoints {
 public:
  explicit RandomPoints(std::uint64_t seed) : engine_(seed) {}

  double uniform() { return double(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  long integer(long lo, long hi) { return lo + long(engine_() % std::uint64_t(hi - lo + 1)); }

  static Rational six_decimals(double v) { return ratio(long(std::llround(v * 1e6)), 1000000); }
  static Point3 point(double x, double y, double z) { return {six_decimals(x), six_decimals(y), six_decimals(z)}; }

  std::vector<Point3> sphere(std::size_t n) {
    std::vector<Point3> out;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = uniform(-1, 1), t = uniform(0, 6.283185307179586), r = std::sqrt(1 - z * z);
      out.push_back(point(r * std::cos(t), r * std::sin(t), z));
    }
    return out;
  }
  std::vector<Point3> plane(std::size_t n) {
    std::vector<Point3> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(point(uniform(-1, 1), uniform(-1, 1), 0));
    return out;
  }
  // Gaussian-like blobs: sums of uniforms around a few centres.
  std::vector<Point3> blobs(std::size_t n, int count = 3) {
    std::vector<Point3> out;
    for (std::size_t i = 0; i < n; ++i) {
      const double c = double(i % std::size_t(count)) * 4;
      auto g = [&] { return (uniform() + uniform() + uniform() - 1.5) * 0.5; };
      out.push_back(point(c + g(), g(), g()));
    }
    return out;
  }
  // An integer grid: many exactly equal edge lengths (ties).
  static std::vector<Point3> grid(int nx, int ny, int nz) {
    std::vector<Point3> out;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k) out.push_back({i, j, k});
    return out;
  }
  std::vector<Point3> collinear(std::size_t n) {
    std::vector<Point3> out;
    for (std::size_t i = 0; i < n; ++i) {
      const Rational t = ratio(integer(-1000, 1000), 7);
      out.push_back({t, 2 * t + 1, -t});
    }
    return out;
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sdg::testing
