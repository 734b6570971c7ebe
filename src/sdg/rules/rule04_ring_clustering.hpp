// Rule 4 (Ring Clustering Rule), Mencl & Müller: "An edge connecting two
// different rings r1, r2 is invalid if the following holds:
//  1. The connecting vector of the two centers of gravity is 'almost
//     perpendicular' to the normals of both rings (Definition 3).
//  2. The length of the connecting vector of the two centers of gravity
//     exceeds the smallest distance between edges of the two rings."
//
// Readings (docs/spec/rule04.md):
//  - "connecting two different rings": feature_connection.hpp; when ab
//    connects several pairs of rings it is invalid as soon as one pair
//    satisfies both conditions (pairs tried in increasing order; the first
//    such pair is the witness).
//  - Centre of gravity g and normal n are Step 3's (Ring::centroid, the
//    exact Newell normal). v = g2 − g1; v = 0 is perpendicular to nothing.
//  - Condition 2: |v| > min over ring edges e1 of r1, e2 of r2 of dist(e1, e2)
//    (closed segments; "exceeds": strict), compared squared, exactly.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/defs/def3_almost_perpendicular.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace sdg {

struct Rule04 {
  explicit Rule04(const Params& params);
  Def3 def3;
};

// The smallest squared distance between an edge of r1 and an edge of r2.
Rational smallest_squared_ring_distance(const std::vector<Point3>& points, const Ring& r1, const Ring& r2);

// Conditions 1 and 2 for the rings r1 and r2 (independent of the edge).
bool rings_belong_apart(const std::vector<Point3>& points, const Ring& r1, const Ring& r2, const Rule04& rule);

// The first pair of rings connected by ab that makes it invalid, if any.
std::optional<std::pair<std::size_t, std::size_t>> rule04_violating_rings(const std::vector<Point3>& points,
                                                                          const FeatureIndex& features,
                                                                          const EdgeKey& ab, const Rule04& rule);

// Verdict form: witness_kind "rings", witness = the vertices of r1 followed by those of r2.
Verdict rule04_ring_clustering(const std::vector<Point3>& points, const FeatureIndex& features, const EdgeKey& ab,
                               const Rule04& rule);

// The rule as Step 4 applies it to an edge of SDG(3) (registry.cpp).
EdgeTest rule04_edge_form(const StepInputs& inputs);

}  // namespace sdg
