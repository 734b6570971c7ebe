#include "sdg/steps/step7_edge_pairs.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace sdg::step7 {

ExactKeys::ExactKeys(const std::vector<Point3>& points) : points_(points) {
  if (points.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("Step 7: more than 2^32 - 1 points");
}

std::uint32_t ExactKeys::add() {
  if (next_ == std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("Step 7: more than 2^32 - 1 edge pairs");
  return next_++;
}

std::uint32_t ExactKeys::add(std::size_t count) {
  if (count >= std::size_t(std::numeric_limits<std::uint32_t>::max() - next_))
    throw std::length_error("Step 7: more than 2^32 - 1 edge pairs");
  const std::uint32_t first = next_;
  next_ += std::uint32_t(count);
  return first;
}

const Rational& ExactKeys::key(const EdgePair& e) const {
  auto it = keys_.find(e.id);
  if (it == keys_.end()) it = keys_.emplace(e.id, angle_key_at(points_[e.p], points_[e.a], points_[e.b])).first;
  return it->second;
}

EdgePair make_pair_at(const EnclosedPoints& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b) {
  return make_pair_at(points, keys.add(), p, a, b);
}

EdgePair make_pair_at(const EnclosedPoints& points, std::uint32_t id, std::size_t p, std::size_t a, std::size_t b) {
  if (a > b) std::swap(a, b);
  return {angle_key_bounds_at(points.box(p), points.box(a), points.box(b)), id, std::uint32_t(p), std::uint32_t(a),
          std::uint32_t(b)};
}

}  // namespace sdg::step7
