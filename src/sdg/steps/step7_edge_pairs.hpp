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
#include <cstdint>
#include <memory>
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

// The sorted list as a binary heap of pairs, stored in blocks of 2^15 pairs
// (1 MiB): the queue grows to about twice its first size while Step 7 runs,
// and a block array grows without a vector's reallocation (old and new array
// alive at once) or its unused room. The queue's order is LaterPair's, a
// strict total order on the pairs it holds (each pair is held once), so which
// pair top() gives never depends on the heap's layout.
class EdgePairQueue {
 public:
  explicit EdgePairQueue(LaterPair later) : later_(later) {}
  // The queue of n pairs: fill(n), then write each slot (distinct slots may be
  // written from several threads), then heapify().
  void fill(std::size_t n) {
    release();
    grow_to(n);
    size_ = n;
  }
  EdgePair& slot(std::size_t i) { return at(i); }
  void heapify() {
    for (std::size_t i = size_ / 2; i-- > 0;) sift_down(i);
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  const EdgePair& top() const { return at(0); }
  void pop() {
    at(0) = at(size_ - 1);
    --size_;
    if (size_ > 1) sift_down(0);
  }
  void push(const EdgePair& e) {
    grow_to(size_ + 1);
    at(size_) = e;
    sift_up(size_++);
  }
  // Frees the blocks of an empty queue.
  void release() {
    if (size_ == 0) std::vector<std::unique_ptr<EdgePair[]>>().swap(blocks_);
  }

 private:
  static constexpr std::size_t kBlockBits = 15, kBlock = std::size_t(1) << kBlockBits;
  EdgePair& at(std::size_t i) { return blocks_[i >> kBlockBits][i & (kBlock - 1)]; }
  const EdgePair& at(std::size_t i) const { return blocks_[i >> kBlockBits][i & (kBlock - 1)]; }
  void grow_to(std::size_t n) {
    // Left uninitialised (EdgePair is trivial): a small queue touches only what it uses.
    while (blocks_.size() * kBlock < n) blocks_.emplace_back(new EdgePair[kBlock]);
  }
  void sift_up(std::size_t i) {
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (!later_(at(parent), at(i))) return;
      std::swap(at(parent), at(i));
      i = parent;
    }
  }
  void sift_down(std::size_t i) {
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= size_) return;
      if (c + 1 < size_ && later_(at(c), at(c + 1))) ++c;
      if (!later_(at(i), at(c))) return;
      std::swap(at(i), at(c));
      i = c;
    }
  }
  LaterPair later_;
  std::vector<std::unique_ptr<EdgePair[]>> blocks_;
  std::size_t size_ = 0;
};

// The pair (p; a, b) with its key's enclosure; a and b in either order.
EdgePair make_pair_at(const EnclosedPoints& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b);
// The same with the pair's number given (keys.add(count) reserved it).
EdgePair make_pair_at(const EnclosedPoints& points, std::uint32_t id, std::size_t p, std::size_t a, std::size_t b);

}  // namespace sdg::step7
