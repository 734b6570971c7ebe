// Dart throwing with a hash grid (poisson_disk.hpp).
#include "poisson_disk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace sdg_examples {
namespace {

double distance(const P& a, const P& b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z)); }

// r0 from a uniform sample: in a planar Poisson sample of density rho the mean
// nearest-neighbour distance is 1 / (2 sqrt(rho)); saturated dart throwing
// keeps about 0.70 / r0^2 points per unit area, so r0^2 = 0.6 / rho gives n at
// 86 % of saturation. rho is measured on m <= 2000 candidates (scaled to n).
double spacing_r0(const std::function<P(Sampler&)>& candidate, std::size_t n, std::uint64_t seed,
                  const std::function<double(const P&)>& spacing) {
  Sampler s(seed ^ 0x9e3779b97f4a7c15ULL);
  const std::size_t m = std::min<std::size_t>(n, 2000);
  std::vector<P> pts;
  for (std::size_t i = 0; i < m; ++i) pts.push_back(candidate(s));
  double sum = 0;
  for (std::size_t i = 0; i < m; ++i) {
    double best = std::numeric_limits<double>::max();
    for (std::size_t j = 0; j < m; ++j)
      if (j != i) best = std::min(best, distance(pts[i], pts[j]));
    sum += best / spacing(pts[i]);
  }
  const double mean_nn = sum / double(m) * std::sqrt(double(m) / double(n));  // at n points
  const double rho = 1 / (4 * mean_nn * mean_nn);
  return std::sqrt(0.6 / rho);
}

}  // namespace

std::vector<P> poisson_disk(const std::function<P(Sampler&)>& candidate, std::size_t n, std::uint64_t seed,
                            const std::function<double(const P&)>& spacing, double max_spacing) {
  const double r0 = spacing_r0(candidate, n, seed, spacing), cell = r0 * max_spacing;
  using Key = std::tuple<long, long, long>;
  const auto key = [cell](const P& p) {
    return Key{long(std::floor(p.x / cell)), long(std::floor(p.y / cell)), long(std::floor(p.z / cell))};
  };
  std::map<Key, std::vector<std::size_t>> grid;
  std::vector<P> out;
  Sampler s(seed);
  for (std::size_t tries = 0; out.size() < n && tries < 200 * n; ++tries) {
    const P p = candidate(s);
    const auto [kx, ky, kz] = key(p);
    bool free = true;
    for (long dx = -1; dx <= 1 && free; ++dx)
      for (long dy = -1; dy <= 1 && free; ++dy)
        for (long dz = -1; dz <= 1 && free; ++dz) {
          const auto it = grid.find(Key{kx + dx, ky + dy, kz + dz});
          if (it == grid.end()) continue;
          for (std::size_t q : it->second)
            if (distance(p, out[q]) < r0 * (spacing(p) + spacing(out[q])) / 2) { free = false; break; }
        }
    if (!free) continue;
    grid[key(p)].push_back(out.size());
    out.push_back(p);
  }
  return out;
}

}  // namespace sdg_examples
