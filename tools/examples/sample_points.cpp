// sdg-sample: deterministic point samples of simple surfaces, for the demo,
// the tests and the benchmarks. The random stream is std::mt19937_64 (fully
// specified by the C++ standard) turned into [0,1) by integer arithmetic, so a
// (shape, n, seed) triple gives the same file on every machine up to the last
// printed digit of libm's sin/cos (9 decimals are printed; 6 for the evenly
// spaced shapes, which need no seed).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Sampler {
  std::mt19937_64 engine;
  double uniform() { return double(engine() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
};

struct P { double x, y, z; };

P sphere(Sampler& s) {
  const double z = s.uniform(-1, 1), t = s.uniform(0, 2 * kPi), r = std::sqrt(1 - z * z);
  return {r * std::cos(t), r * std::sin(t), z};
}
P hemisphere(Sampler& s) {
  P p = sphere(s);
  p.z = std::fabs(p.z);
  return p;
}
P torus(Sampler& s) {  // R = 1, r = 0.35, area-uniform by rejection
  for (;;) {
    const double u = s.uniform(0, 2 * kPi), v = s.uniform(0, 2 * kPi);
    if (s.uniform() * 1.35 > 1 + 0.35 * std::cos(v)) continue;
    const double w = 1 + 0.35 * std::cos(v);
    return {w * std::cos(u), w * std::sin(u), 0.35 * std::sin(v)};
  }
}
P plane(Sampler& s) { return {s.uniform(-1, 1), s.uniform(-1, 1), 0}; }
P cylinder(Sampler& s) {  // open cylinder, radius 1, height 2
  const double t = s.uniform(0, 2 * kPi);
  return {std::cos(t), std::sin(t), s.uniform(-1, 1)};
}
P two_spheres(Sampler& s) {
  P p = sphere(s);
  if (s.uniform() < 0.5) p.x += 3;
  return p;
}
P mobius(Sampler& s) {  // centre radius 1, half width 0.3
  const double u = s.uniform(0, 2 * kPi), v = s.uniform(-0.3, 0.3);
  const double w = 1 + v * std::cos(u / 2);
  return {w * std::cos(u), w * std::sin(u), v * std::sin(u / 2)};
}

// Evenly spaced samples (Step 7 checks, docs/spec/step7.md): Fibonacci spheres,
// staggered rings on a torus (25 per tube circle) and a Moebius strip (10 across).
std::vector<P> fibonacci(std::size_t n, P centre, bool upper_half) {
  const double golden = kPi * (3 - std::sqrt(5.0));
  const std::size_t m = upper_half ? 2 * n : n;
  std::vector<P> out;
  for (std::size_t i = 0; i < m; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(m);
    if (upper_half && z < 0) continue;
    const double r = std::sqrt(1 - z * z), t = golden * double(i);
    out.push_back({centre.x + r * std::cos(t), centre.y + r * std::sin(t), centre.z + z});
  }
  return out;
}
std::vector<P> even_torus(std::size_t n) {
  const std::size_t nv = 25, nu = std::max<std::size_t>(3, n / nv);
  std::vector<P> out;
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nv; ++j) {
      const double u = 2 * kPi * (double(i) + 0.5 * double(j % 2)) / double(nu), v = 2 * kPi * double(j) / double(nv);
      out.push_back({(1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u), 0.35 * std::sin(v)});
    }
  return out;
}
std::vector<P> even_mobius(std::size_t n) {
  const std::size_t nw = 10, nu = std::max<std::size_t>(3, n / nw);
  std::vector<P> out;
  for (std::size_t i = 0; i < nu; ++i)
    for (std::size_t j = 0; j < nw; ++j) {
      const double u = 2 * kPi * (double(i) + 0.5 * double(j % 2)) / double(nu);
      const double s = -0.3 + 0.6 * double(j) / double(nw - 1);
      out.push_back({(1 + s * std::cos(u / 2)) * std::cos(u), (1 + s * std::cos(u / 2)) * std::sin(u), s * std::sin(u / 2)});
    }
  return out;
}
std::vector<P> even_shape(const std::string& shape, std::size_t n) {
  if (shape == "even-sphere") return fibonacci(n, {0, 0, 0}, false);
  if (shape == "even-hemisphere") return fibonacci(n, {0, 0, 0}, true);
  if (shape == "even-torus") return even_torus(n);
  if (shape == "even-mobius") return even_mobius(n);
  std::vector<P> out = fibonacci(n / 2, {-1.5, 0, 0}, false);  // even-two-spheres
  for (const P& p : fibonacci(n / 2, {1.5, 0, 0}, false)) out.push_back(p);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::function<P(Sampler&)>> shapes = {
      {"sphere", sphere}, {"hemisphere", hemisphere}, {"torus", torus},   {"plane", plane},
      {"cylinder", cylinder}, {"two-spheres", two_spheres}, {"mobius", mobius}};
  const std::set<std::string> even = {"even-sphere", "even-hemisphere", "even-torus", "even-two-spheres",
                                     "even-mobius"};
  CLI::App app{"sdg-sample: deterministic samples. Random: sphere, hemisphere, torus, plane, cylinder, two-spheres, "
               "mobius. Evenly spaced: even-sphere, even-hemisphere, even-torus, even-two-spheres, even-mobius. "
               "Planar: grid"};
  std::string shape, output;
  std::size_t n = 1000;
  std::uint64_t seed = 1;
  app.add_option("shape", shape, "Shape to sample (or 'grid': a planar sqrt(n) x sqrt(n) unit grid)")->required();
  app.add_option("n", n, "Number of points")->required();
  app.add_option("--seed", seed, "Random seed");
  app.add_option("-o,--output", output, "Output .xyz file")->required();
  CLI11_PARSE(app, argc, argv);
  if (shape != "grid" && !shapes.count(shape) && !even.count(shape)) {
    std::fprintf(stderr, "sdg-sample: unknown shape '%s'\n", shape.c_str());
    return 2;
  }
  std::FILE* out = std::fopen(output.c_str(), "w");
  if (!out) {
    std::perror(output.c_str());
    return 2;
  }
  if (even.count(shape)) {
    for (const P& p : even_shape(shape, n)) std::fprintf(out, "%.6f %.6f %.6f\n", p.x, p.y, p.z);
  } else if (shape == "grid") {
    const auto side = std::size_t(std::sqrt(double(n)));
    for (std::size_t i = 0; i < side; ++i)
      for (std::size_t j = 0; j < side; ++j) std::fprintf(out, "%zu %zu 0\n", i, j);
  } else {
    Sampler sampler{std::mt19937_64(seed)};
    for (std::size_t i = 0; i < n; ++i) {
      const P p = shapes.at(shape)(sampler);
      std::fprintf(out, "%.9f %.9f %.9f\n", p.x, p.y, p.z);
    }
  }
  return std::fclose(out) == 0 ? 0 : 2;
}
