// Step 7's sorted list of edge pairs (Mencl & Müller, Operation 2): "Sort all
// pairs of incident edges of G according to their enclosed angle ... choose
// the edge pair ee (incident point p) with the smallest angle enclosed."
//
// An edge pair (p; a, b), a < b, is ordered by its key sign(d)·d²/N (d the dot
// product of pa and pb, N = |pa|²|pb|²; a larger key is a smaller angle),
// ties by (p, a, b) (exact/angle_key.hpp). The queue compares certified
// enclosures of the keys and computes the exact rational key (once per pair,
// kept in ExactKeys) only when they overlap: the order is the exact one
// (docs/spec/step7.md).
// Internal to Step 7.
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/exact/angle_key.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <algorithm>
#include <cstdint>
#include <tuple>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sdg::step7 {

// Point indices in 32 bits (Step 7 holds millions of pairs; a point set has
// fewer than 2^32 points, checked by ExactKeys).
struct EdgePair {
  AngleKeyBounds key;
  std::uint32_t id;  // the pair's number, the key of its exact key in ExactKeys
  std::uint32_t p, a, b;
};

// The exact keys of the pairs, computed on first request and kept only for
// the pairs that needed one (few: the enclosures decide almost every
// comparison).
class ExactKeys {
 public:
  explicit ExactKeys(const std::vector<Point3>& points);
  std::uint32_t add();
  // The numbers of `count` new pairs: the first of them, the others follow.
  std::uint32_t add(std::size_t count);
  const Rational& key(const EdgePair& e) const;

 private:
  const std::vector<Point3>& points_;
  std::uint32_t next_ = 0;
  mutable std::unordered_map<std::uint32_t, Rational> keys_;
};

// The priority queue's "less": lower priority = larger angle, then larger (p, a, b).
struct LaterPair {
  const ExactKeys* keys;
  bool operator()(const EdgePair& x, const EdgePair& y) const {
    const std::optional<int> apart = compare_angle_key_bounds(x.key, y.key);
    const int c = apart ? *apart : cmp(keys->key(x), keys->key(y));
    if (c != 0) return c < 0;
    return std::tie(x.p, x.a, x.b) > std::tie(y.p, y.a, y.b);
  }
};

// The sorted list as a binary heap (std::push_heap and std::pop_heap, as
// std::priority_queue does). The queue grows to about twice its first size
// while Step 7 runs; its array grows by a quarter when full (not doubled:
// less unused room, and less alive at once while it moves).
class EdgePairQueue {
 public:
  explicit EdgePairQueue(LaterPair later) : later_(later) {}
  // The queue of `pairs` (any order).
  void assign(std::vector<EdgePair> pairs) {
    heap_ = std::move(pairs);
    std::make_heap(heap_.begin(), heap_.end(), later_);
  }
  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const EdgePair& top() const { return heap_.front(); }
  void pop() {
    std::pop_heap(heap_.begin(), heap_.end(), later_);
    heap_.pop_back();
  }
  void push(const EdgePair& e) {
    if (heap_.size() == heap_.capacity()) heap_.reserve(heap_.size() + heap_.size() / 4 + 16);
    heap_.push_back(e);
    std::push_heap(heap_.begin(), heap_.end(), later_);
  }
  // Frees the array of an empty queue.
  void release() {
    if (heap_.empty()) std::vector<EdgePair>().swap(heap_);
  }

 private:
  LaterPair later_;
  std::vector<EdgePair> heap_;
};

// The pair (p; a, b) with its key's enclosure; a and b in either order.
EdgePair make_pair_at(const EnclosedPoints& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b);
// The same with the pair's number given (keys.add(count) reserved it).
EdgePair make_pair_at(const EnclosedPoints& points, std::uint32_t id, std::size_t p, std::size_t a, std::size_t b);

}  // namespace sdg::step7
