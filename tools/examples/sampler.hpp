// The random stream of sdg-sample: std::mt19937_64 (fully specified by the C++
// standard) turned into [0,1) by integer arithmetic, so a (shape, n, seed)
// triple gives the same points on every machine up to libm's sin/cos.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace sdg_examples {

constexpr double kPi = 3.14159265358979323846;

struct P { double x, y, z; };

struct Sampler {
  std::mt19937_64 engine;
  explicit Sampler(std::uint64_t seed) : engine(seed) {}
  double uniform() { return double(engine() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

}  // namespace sdg_examples
