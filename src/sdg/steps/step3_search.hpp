// What Step 3's ring search (step3_rings.cpp) and path growth
// (step3_paths.cpp) share: the trace line of a feature decision and the
// canonical form of a cycle (docs/spec/step3.md, docs/spec/trace.md).
// Internal to Step 3.
#pragma once

#include "sdg/graph/trace.hpp"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace sdg::step3 {

// A Step 3 decision: a feature (ring, path) or a search bound, with its note.
inline Decision feature_decision(const std::string& rule, std::vector<std::size_t> candidate, bool accepted,
                                 std::string note) {
  Decision d;
  d.step = 3;
  d.rule = rule;
  d.candidate = std::move(candidate);
  d.accepted = accepted;
  d.note = std::move(note);
  return d;
}

// Rotates a cycle to start at its smallest vertex, then orients it so that the
// second vertex is smaller than the last.
inline std::vector<std::size_t> canonical_cycle(std::vector<std::size_t> c) {
  std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
  if (c.size() > 2 && c[1] > c.back()) std::reverse(c.begin() + 1, c.end());
  return c;
}

}  // namespace sdg::step3
