// A partition of 0 .. n−1 into classes, merged by unite (Boost.Graph's
// disjoint sets, union by rank with path compression): Kruskal's components
// in Step 1, the fans and boundary loops of the mesh, the fans of a picture.
#pragma once

#include <boost/pending/disjoint_sets.hpp>

#include <cstddef>
#include <vector>

namespace sdg {

class Partition {
 public:
  explicit Partition(std::size_t n) : rank_(n), parent_(n), sets_(rank_.data(), parent_.data()) {
    for (std::size_t v = 0; v < n; ++v) sets_.make_set(v);
  }
  Partition(const Partition&) = delete;  // sets_ points into rank_ and parent_
  Partition& operator=(const Partition&) = delete;

  // The representative of v's class (one element of it).
  std::size_t find(std::size_t v) { return sets_.find_set(v); }
  // Merges the classes of a and b; false when they are one class already.
  bool unite(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    sets_.link(a, b);
    return true;
  }

 private:
  std::vector<std::size_t> rank_, parent_;
  boost::disjoint_sets<std::size_t*, std::size_t*> sets_;
};

}  // namespace sdg
