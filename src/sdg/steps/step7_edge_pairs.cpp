#include "sdg/steps/step7_edge_pairs.hpp"

#include <algorithm>
#include <utility>

namespace sdg::step7 {

const Rational& ExactKeys::key(const EdgePair& e) const {
  auto& k = keys_[e.id];
  if (!k) k = std::make_unique<Rational>(angle_key_at(points_[e.p], points_[e.a], points_[e.b]));
  return *k;
}

EdgePair make_pair_at(const std::vector<Point3>& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b) {
  if (a > b) std::swap(a, b);
  return {angle_key_bounds_at(points[p], points[a], points[b]), keys.add(), p, a, b};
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
