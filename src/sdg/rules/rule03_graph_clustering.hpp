// Rule 3 (Graph Clustering Rule), Mencl & Müller: each edge ab has to fulfil
//  1. |ab| <= clustering_factormax · average{|e| : e ∈ Nbhd(a)} and the same
//     at b, where Nbhd(p) = {e = a_e b_e : dist(a_e, p) <= |ab| or
//     dist(b_e, p) <= |ab|}, the graph edges with an end point inside the
//     sphere of radius |ab| around p; or
//  2. ab connects two rings or a ring with a path (feature_connection.hpp).
//
// Readings (docs/spec/rule03.md):
//  - The sphere is closed (<=, the paper's formula) and ab itself belongs to
//    Nbhd(a) and Nbhd(b) (its end point a lies at distance 0 from a): the
//    literal set. Each edge counts once, even when both end points are inside.
//  - "does not exceed ... by more than a factor": passes when k·|ab| <= f·Σ|e|
//    (k = |Nbhd(p)|), decided exactly, equality included
//    (compare_scaled_length_sum, exact/length_predicates.hpp).
//  - The graph is the one Step 4 received (SDG(3)); see step4_clustering.hpp.
//
// Brute form: every edge of the graph is tested for Nbhd(p). Indexed form: a
// kd-tree returns every point in a box containing the closed ball; the exact
// distance test keeps those inside; Nbhd(p) is the union of their incident
// edges — the same set, since an edge is in Nbhd(p) exactly when one of its
// end points is in the ball.
#pragma once

#include "sdg/core/rule_context.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <vector>

namespace sdg {

struct Rule03 {
  explicit Rule03(const Params& params);
  Rational factor;  // clustering_factormax
};

// The neighbours of every point of a graph in two flat arrays, for the many
// Nbhd(p) of Step 4 on its fixed graph: neighbours of v, increasing, are
// target[offset[v]] .. target[offset[v + 1] − 1].
struct Adjacency {
  explicit Adjacency(const Sdg& graph);
  std::vector<std::size_t> offset, target;
};

// Nbhd(p) for radius |ab|, sorted. index == nullptr: the brute form.
// adjacency (indexed form, optional): graph's Adjacency, read instead of graph.
std::vector<EdgeKey> clustering_neighbourhood(const std::vector<Point3>& points, const Sdg& graph, std::size_t p,
                                              const EdgeKey& ab, const PointKdTree* index,
                                              const Adjacency* adjacency = nullptr);

// k·|ab| compared with factor·Σ_{e ∈ nbhd} |e|, k = nbhd.size() (exact).
Comparison compare_with_average_length(const std::vector<Point3>& points, const EdgeKey& ab,
                                       const std::vector<EdgeKey>& nbhd, const Rational& factor);

// Condition 1 at the end point p of ab.
bool rule03_length_holds_at(const std::vector<Point3>& points, const Sdg& graph, std::size_t p, const EdgeKey& ab,
                            const Rule03& rule, const PointKdTree* index, const Adjacency* adjacency = nullptr);

// Rule 3 for the edge ab of `graph`: accepted, or rejected with the end point
// (a first, then b) where condition 1 fails (and condition 2 does not hold).
// Brute when context.brute or index == nullptr.
Verdict rule03_graph_clustering(const RuleContext& context, const Sdg& graph, const FeatureIndex& features,
                                const EdgeKey& ab, const Rule03& rule, const PointKdTree* index,
                                const Adjacency* adjacency = nullptr);

// The rule as Step 4 applies it to an edge of SDG(3) (registry.cpp): over the
// points' kd-tree and, in the indexed form, an Adjacency of SDG(3) it builds.
EdgeTest rule03_edge_form(const StepInputs& inputs);

}  // namespace sdg
