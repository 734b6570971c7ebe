#include "sdg/steps/step7_edge_pairs.hpp"

#include <algorithm>
#include <utility>

namespace sdg::step7 {

const Rational& ExactKeys::key(const EdgePair& e) const {
  auto& k = keys_[e.id];
  if (!k) {
    const Vector3 u = points_[e.a] - points_[e.p], v = points_[e.b] - points_[e.p];
    const Rational d = dot(u, v);
    k = std::make_unique<Rational>(d * d / (squared_length(u) * squared_length(v)));
    if (sgn(d) < 0) *k = -*k;
  }
  return *k;
}

EdgePair make_pair_at(const std::vector<Point3>& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b) {
  if (a > b) std::swap(a, b);
  const FastIntervalVector3 ip = unprotected_interval_of(points[p]), ia = unprotected_interval_of(points[a]),
                            ib = unprotected_interval_of(points[b]);
  const FastInterval::Protector upward;
  const FastIntervalVector3 u = ia - ip, v = ib - ip;
  const FastInterval d = dot(u, v);
  return {protected_interval(d * CGAL::abs(d) / (dot(u, u) * dot(v, v))), keys.add(), p, a, b};
}

bool PushedPairs::insert(std::size_t p, std::size_t a, std::size_t b) {
  auto& here = at_[p];
  if (std::find(here.begin(), here.end(), EdgeKey{a, b}) != here.end()) return false;
  here.push_back({a, b});
  ++size_;
  return true;
}

void PushedPairs::erase(std::size_t p, std::size_t a, std::size_t b) {
  auto& here = at_[p];
  const auto it = std::find(here.begin(), here.end(), EdgeKey{a, b});
  if (it == here.end()) return;
  *it = here.back();
  here.pop_back();
  --size_;
}

}  // namespace sdg::step7
