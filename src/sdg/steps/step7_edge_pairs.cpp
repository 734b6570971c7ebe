#include "sdg/steps/step7_edge_pairs.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace sdg::step7 {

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

PushedPairs::PushedPairs(std::size_t vertex_count) : at_(vertex_count) {
  if (vertex_count > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("Step 7: more than 2^32 - 1 points");
}

bool PushedPairs::insert(std::size_t p, std::size_t a, std::size_t b) {
  auto& here = at_[p];
  const std::pair<std::uint32_t, std::uint32_t> ab(a, b);
  if (std::find(here.begin(), here.end(), ab) != here.end()) return false;
  here.push_back(ab);
  ++size_;
  return true;
}

void PushedPairs::insert_all_at(std::size_t p, const std::vector<std::size_t>& neighbours) {
  auto& here = at_[p];
  if (!here.empty()) throw std::logic_error("PushedPairs::insert_all_at: the point has pairs");
  here.reserve(neighbours.size() * (neighbours.size() - std::min<std::size_t>(neighbours.size(), 1)) / 2);
  for (std::size_t i = 0; i < neighbours.size(); ++i)
    for (std::size_t j = i + 1; j < neighbours.size(); ++j)
      here.emplace_back(std::uint32_t(neighbours[i]), std::uint32_t(neighbours[j]));
}

void PushedPairs::recount() {
  size_ = 0;
  for (const auto& here : at_) size_ += here.size();
}

void PushedPairs::erase(std::size_t p, std::size_t a, std::size_t b) {
  auto& here = at_[p];
  const auto it = std::find(here.begin(), here.end(), std::pair<std::uint32_t, std::uint32_t>(a, b));
  if (it == here.end()) return;
  *it = here.back();
  here.pop_back();
  --size_;
}

}  // namespace sdg::step7
