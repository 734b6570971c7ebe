// An edge of the surface description graph as the pair of its canonical point
// indices (smaller, larger): the key every layer uses for edges (graph,
// spatial indices, rules, steps, the trace).
#pragma once

#include <cstddef>
#include <functional>
#include <utility>

namespace sdg {

using EdgeKey = std::pair<std::size_t, std::size_t>;  // (smaller, larger) canonical index

inline EdgeKey edge_key(std::size_t a, std::size_t b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

// For hashed containers keyed by edges.
struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& e) const {
    return std::hash<std::size_t>()(e.first * 0x9E3779B97F4A7C15ull ^ e.second);
  }
};

}  // namespace sdg
