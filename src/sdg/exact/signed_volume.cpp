#include "sdg/exact/signed_volume.hpp"

#include "sdg/exact/interval.hpp"

namespace sdg {

std::vector<int> volume_signs(const std::vector<Point3>& points, const std::vector<std::array<std::size_t, 3>>& triangles,
                              const std::vector<std::size_t>& group_of, std::size_t groups) {
  constexpr int kUndecided = 2;
  std::vector<int> sign(groups, 0);
  {
    std::vector<Interval> volume(groups, Interval(0));
    for (std::size_t id = 0; id < triangles.size(); ++id) {
      if (group_of[id] >= groups) continue;
      const auto& f = triangles[id];
      const FastIntervalVector3 a = unprotected_interval_of(points[f[0]]), b = unprotected_interval_of(points[f[1]]),
                                c = unprotected_interval_of(points[f[2]]);
      const FastInterval::Protector upward;
      volume[group_of[id]] += protected_interval(dot(a, cross(b, c)));
    }
    for (std::size_t g = 0; g < groups; ++g)
      sign[g] = volume[g].inf() > 0 ? 1 : volume[g].sup() < 0 ? -1 : kUndecided;
  }
  std::vector<Rational> exact(groups, Rational(0));
  for (std::size_t id = 0; id < triangles.size(); ++id) {
    if (group_of[id] >= groups || sign[group_of[id]] != kUndecided) continue;
    const auto& f = triangles[id];
    const Point3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
    exact[group_of[id]] += dot(Vector3{a.x, a.y, a.z}, cross(Vector3{b.x, b.y, b.z}, Vector3{c.x, c.y, c.z}));
  }
  for (std::size_t g = 0; g < groups; ++g)
    if (sign[g] == kUndecided) sign[g] = sgn(exact[g]);
  return sign;
}

}  // namespace sdg
