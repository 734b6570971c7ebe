// Thin triangles (the angle of Rule 2, thin_triangle_anglemin, applied to the
// faces): a face with an angle below the bound at some corner. A thin face is
// forced ("thin_triangle_forced") when every corner below the bound lies
// opposite a close pair of the point set (close_pairs.hpp): under the paper's
// Assumption 1 (the EMST lies on the surface) every mesh on these points has
// that edge and a face on it, and every face on it is thin. The others are
// "thin_triangle". Exact, with interval filters in front; argument and
// witnesses in docs/spec/certificate.md.
#include "angle_threshold.hpp"
#include "checks.hpp"
#include "close_pairs.hpp"

#include <algorithm>
#include <map>

namespace sdg::verify {

void check_thin_triangles(const TriangleMesh& m, const std::vector<ExactPoint>& point_set, const CheckOptions& options,
                          std::vector<Violation>& out, std::vector<Violation>& allowed) {
  const AngleThreshold threshold(options.bounds.thin_triangle_anglemin);
  struct Thin {
    const Triangle* triangle;
    std::array<bool, 3> corner{};  // the angle at corner k is below the bound
    std::size_t first = 3;         // the first such corner
    double degrees = 0;            // its angle, for people
  };
  std::vector<Thin> thin;
  for (const Triangle& t : m.triangles) {
    Thin found{&t};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = t.v[k], b = t.v[(k + 1) % 3], c = t.v[(k + 2) % 3];
      const std::optional<int> filtered =
          threshold.compare(m.enclosure(b) - m.enclosure(a), m.enclosure(c) - m.enclosure(a));
      if (filtered && *filtered >= 0) continue;
      const ExactVector ab = m.point(b) - m.point(a), ac = m.point(c) - m.point(a);
      if (threshold.compare(ab, ac) >= 0) continue;
      found.corner[k] = true;
      if (found.first == 3) found.first = k, found.degrees = approximate_degrees(ab, ac);
    }
    if (found.first < 3) thin.push_back(found);
  }
  // The edges opposite the thin corners, each decided once.
  auto opposite = [](const Triangle& t, std::size_t k) { return std::minmax(t.v[(k + 1) % 3], t.v[(k + 2) % 3]); };
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> pair_index;
  std::vector<std::pair<ExactPoint, ExactPoint>> pairs;
  for (const Thin& f : thin)
    for (std::size_t k = 0; k < 3; ++k)
      if (f.corner[k] && pair_index.try_emplace(opposite(*f.triangle, k), pairs.size()).second)
        pairs.push_back({m.point(opposite(*f.triangle, k).first), m.point(opposite(*f.triangle, k).second)});
  const std::vector<bool> close = close_pairs(point_set, pairs, threshold);

  Violation unforced{"thin_triangle"}, forced{"thin_triangle_forced"};
  for (const Thin& f : thin) {
    bool all_forced = true;
    for (std::size_t k = 0; k < 3; ++k)
      if (f.corner[k]) all_forced = all_forced && close[pair_index.at(opposite(*f.triangle, k))];
    const std::size_t vertex = f.triangle->v[f.first];
    if (all_forced) {
      const auto [a, b] = opposite(*f.triangle, f.first);
      add_witness(forced, {{"face", f.triangle->face}, {"vertex", vertex}, {"pair", {a, b}}, {"degrees_approx", f.degrees}},
                  options);
    } else {
      add_witness(unforced, {{"face", f.triangle->face}, {"vertex", vertex}, {"degrees_approx", f.degrees}}, options);
    }
  }
  if (unforced.count) out.push_back(std::move(unforced));
  if (forced.count) (options.allow_forced_thin ? allowed : out).push_back(std::move(forced));
}

}  // namespace sdg::verify
