// Step 7's sorted list of edge pairs (Mencl & Müller, Operation 2): "Sort all
// pairs of incident edges of G according to their enclosed angle ... choose
// the edge pair ee (incident point p) with the smallest angle enclosed."
//
// An edge pair (p; a, b), a < b, is ordered by its key sign(d)·d²/N (d the dot
// product of pa and pb, N = |pa|²|pb|²; a larger key is a smaller angle),
// ties by (p, a, b). The queue compares certified interval enclosures of the
// keys and computes the exact rational key (once per pair, kept in ExactKeys)
// only when they overlap: the order is the exact one (docs/spec/step7.md).
// Internal to Step 7.
#pragma once

#include "sdg/core/edge_key.hpp"
#include "sdg/exact/interval.hpp"
#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <deque>
#include <tuple>
#include <memory>
#include <queue>
#include <vector>

namespace sdg::step7 {

struct EdgePair {
  Interval key;
  std::size_t id;  // index into ExactKeys
  std::size_t p, a, b;
};

// The exact keys of the pairs, computed on first request.
class ExactKeys {
 public:
  explicit ExactKeys(const std::vector<Point3>& points) : points_(points) {}
  std::size_t add() {
    keys_.emplace_back();
    return keys_.size() - 1;
  }
  const Rational& key(const EdgePair& e) const;

 private:
  const std::vector<Point3>& points_;
  mutable std::deque<std::unique_ptr<Rational>> keys_;
};

// The priority queue's "less": lower priority = larger angle, then larger (p, a, b).
struct LaterPair {
  const ExactKeys* keys;
  bool operator()(const EdgePair& x, const EdgePair& y) const {
    int c;
    if (x.key.sup() < y.key.inf()) c = -1;
    else if (x.key.inf() > y.key.sup()) c = 1;
    else c = cmp(keys->key(x), keys->key(y));
    if (c != 0) return c < 0;
    return std::tie(x.p, x.a, x.b) > std::tie(y.p, y.a, y.b);
  }
};

using EdgePairQueue = std::priority_queue<EdgePair, std::vector<EdgePair>, LaterPair>;

// The pair (p; a, b) with its key's enclosure; a and b in either order.
EdgePair make_pair_at(const std::vector<Point3>& points, ExactKeys& keys, std::size_t p, std::size_t a,
                      std::size_t b);

// The edge pairs (a, b), a < b, pushed at each point p: a flat list per point
// (a point has a few dozen pairs), used as a set.
class PushedPairs {
 public:
  explicit PushedPairs(std::size_t vertex_count) : at_(vertex_count) {}
  bool insert(std::size_t p, std::size_t a, std::size_t b);
  void erase(std::size_t p, std::size_t a, std::size_t b);
  std::size_t size() const { return size_; }

 private:
  std::vector<std::vector<EdgeKey>> at_;
  std::size_t size_ = 0;
};

}  // namespace sdg::step7
