// sdg-sample: deterministic point samples of simple surfaces and of the
// paper's example kinds (paper_shapes.hpp), for the demo, the tests, the
// benchmarks and the gallery. A (shape, n, seed) triple gives the same file on
// every machine up to the last printed digit of libm's sin/cos (sampler.hpp;
// 9 decimals are printed; 6 for the evenly spaced shapes, which need no seed).
#include "paper_shapes.hpp"
#include "poisson_disk.hpp"
#include "sampler.hpp"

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

using sdg_examples::kPi;
using sdg_examples::P;
using sdg_examples::Sampler;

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
               "Planar: grid. The paper's kinds (random, and evenly spaced with the prefix even-; the count of an "
               "evenly spaced set is approximate): cube, plane-hole, linked-tori, cup, spiral-tube, head, mask. "
               "Every random shape with the prefix pd-: a random sample with a minimum spacing (Poisson disk; "
               "about n points)"};
  std::string shape, output;
  std::size_t n = 1000;
  std::uint64_t seed = 1;
  app.add_option("shape", shape, "Shape to sample (or 'grid': a planar sqrt(n) x sqrt(n) unit grid)")->required();
  app.add_option("n", n, "Number of points")->required();
  app.add_option("--seed", seed, "Random seed");
  app.add_option("-o,--output", output, "Output .xyz file")->required();
  CLI11_PARSE(app, argc, argv);
  const bool paper = sdg_examples::is_paper_shape(shape);
  const std::string pd_base = shape.rfind("pd-", 0) == 0 ? shape.substr(3) : "";
  const bool pd = shapes.count(pd_base) || (sdg_examples::is_paper_shape(pd_base) && pd_base.rfind("even-", 0) != 0);
  if (shape != "grid" && !shapes.count(shape) && !even.count(shape) && !paper && !pd) {
    std::fprintf(stderr, "sdg-sample: unknown shape '%s'\n", shape.c_str());
    return 2;
  }
  std::FILE* out = std::fopen(output.c_str(), "w");
  if (!out) {
    std::perror(output.c_str());
    return 2;
  }
  if (pd) {
    const auto candidate = shapes.count(pd_base) ? shapes.at(pd_base) : sdg_examples::paper_random_shape(pd_base);
    const bool own = !shapes.count(pd_base);
    const auto spacing = [&](const P& p) { return own ? sdg_examples::paper_shape_spacing(pd_base, p) : 1.0; };
    const double max_spacing = own ? sdg_examples::paper_shape_max_spacing(pd_base) : 1.0;
    for (const P& p : sdg_examples::poisson_disk(candidate, n, seed, spacing, max_spacing))
      std::fprintf(out, "%.9f %.9f %.9f\n", p.x, p.y, p.z);
  } else if (paper) {
    const char* format = shape.rfind("even-", 0) == 0 ? "%.6f %.6f %.6f\n" : "%.9f %.9f %.9f\n";
    for (const P& p : sdg_examples::paper_shape(shape, n, seed)) std::fprintf(out, format, p.x, p.y, p.z);
  } else if (even.count(shape)) {
    for (const P& p : even_shape(shape, n)) std::fprintf(out, "%.6f %.6f %.6f\n", p.x, p.y, p.z);
  } else if (shape == "grid") {
    const auto side = std::size_t(std::sqrt(double(n)));
    for (std::size_t i = 0; i < side; ++i)
      for (std::size_t j = 0; j < side; ++j) std::fprintf(out, "%zu %zu 0\n", i, j);
  } else {
    Sampler sampler(seed);
    for (std::size_t i = 0; i < n; ++i) {
      const P p = shapes.at(shape)(sampler);
      std::fprintf(out, "%.9f %.9f %.9f\n", p.x, p.y, p.z);
    }
  }
  return std::fclose(out) == 0 ? 0 : 2;
}
