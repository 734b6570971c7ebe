// Step 3: recognition of rings (Definition 1) and paths (Definition 2), SDG(3).
// "SDG(3) is identical to SDG(2) except the classification of the edges":
// the edges of every ring get kRing, the edges of every path kPath.
//
// Ring search (docs/spec/step3.md): enumerating all cycles is exponential, but
// a ring turns by at most 180° − ring_classifier_anglemin (45°) at each vertex
// and, by condition 4, turns consistently. So rings are found by depth-first
// walks over directed edges that only continue with an allowed angle
// (condition 1) and keep the turn orientation of condition 4, started from the
// smallest vertex of the ring (all other vertices larger). Every ring of at
// most kRingLengthMax vertices is found unless a start vertex exceeds
// kRingSearchExpansionsMax walk steps; each such truncation is counted in
// Features::ring_searches_truncated and recorded in the trace.
//
// Paths: every edge with a straight continuation (angle >= path_classifier_anglemin)
// at one of its end points is a path edge. The maximal paths are enumerated by
// depth-first growth over straight continuations from every free end, then
// from every path edge not yet covered; growth is bounded per seed by
// kPathSearchExpansionsMax (truncations counted as for rings).
#pragma once

#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/steps/context.hpp"

namespace sdg {

constexpr std::size_t kRingLengthMax = 4096;
constexpr std::size_t kRingSearchExpansionsMax = 100000;
constexpr std::size_t kPathSearchExpansionsMax = 100000;

// The rings of the graph (Definition 1), sorted.
std::vector<Ring> find_rings(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace);

// The maximal paths of the graph (Definition 2), sorted.
std::vector<Path> find_paths(const Context& context, const Sdg& graph, std::size_t& truncated, Trace& trace);

// SDG(3) from SDG(2): the same edges, classified; the features in `features`.
// With def1 (def2) disabled in context.rules, no rings (paths) are recognised.
Sdg step3_features(const Context& context, Sdg graph, Features& features, Trace& trace);

}  // namespace sdg
