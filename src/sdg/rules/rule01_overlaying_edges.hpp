// Rule 1 (Overlaying Edges Rule), Mencl & Müller: "No overlay of edges may
// occur in the graph ... each pair of arbitrary edges ab and cd (a, b, c, d
// pairwise distinct) fulfills: both dihedral angles at ab and cd in the
// tetrahedron abcd do not fall below edge_overlay_anglemin" (25°).
//
// Reading (docs/spec/rule01.md): word for word the rule rejects two
// parallel edges side by side and a flat fan, and accepts two edges crossing
// on top of each other — the opposite of Figures 2 and 3(a). We read it as:
// ab and cd OVERLAY when the closest points of their lines lie strictly inside
// both segments (they cross when seen along their common perpendicular), or
// when they are collinear and share a stretch of positive length. Such a pair
// violates the rule when the tetrahedron abcd is nearly flat at ab or at cd:
// when the angle between the two faces' planes, 180° minus the interior
// dihedral angle (angle_predicates.hpp), is below edge_overlay_anglemin.
// Collinear overlapping edges always violate it. Pairs that share a point or
// do not overlay never violate it.
//
// Brute form: every edge of the graph. Indexed form: a EdgeBoxTree holding a
// reach box of every graph edge; a violator cd has distance < tan θ/2 ·
// max(|ab|, |cd|) from ab (proof in rule01.md), so the reach boxes of the two
// edges (each inflated by tan θ/2 times its own length) meet. Both forms test
// candidates in increasing edge order and report the first violator, so they
// return the same witness.
#pragma once

#include "sdg/core/rule_context.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/enclosed_points.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/spatial/edge_box_tree.hpp"

#include <optional>
#include <vector>

namespace sdg {

// Rule 1 prepared once per step (the MPFR work of the threshold).
struct Rule01 {
  explicit Rule01(const Params& params);
  AngleThreshold flat;   // 180° − edge_overlay_anglemin: a dihedral angle above it is "nearly flat"
  bool bounded;          // edge_overlay_anglemin < 90°: violators lie within a finite reach
  Rational reach;        // > tan(edge_overlay_anglemin) / 2 when bounded
};

// True when ab and cd violate Rule 1 (exact). Precondition: a, b, c, d pairwise distinct.
bool edges_overlay(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Rule01& rule);

// The box to register edge e under in the EdgeBoxTree of Rule 1 (also the query box).
Box rule01_reach_box(const EnclosedPoints& points, const EdgeKey& e, const Rule01& rule);

// A EdgeBoxTree with every edge of `graph`.
EdgeBoxTree rule01_index(const EnclosedPoints& points, const Sdg& graph, const Rule01& rule);

// Rule 1's index over a step's graph as the step adds edges: built from the
// graph when the run is indexed, absent when it is brute (get() is null, and
// rule01_overlaying_edges takes the brute form), with the rule prepared from
// the parameters. The step calls edge_added for each edge it adds. The
// context must outlive it.
class Rule01Index {
 public:
  Rule01Index(const RuleContext& context, const Sdg& graph);
  const Rule01& rule() const { return rule_; }
  const EdgeBoxTree* get() const { return tree_ ? &*tree_ : nullptr; }
  void edge_added(const EdgeKey& e);

 private:
  const EnclosedPoints& points_;
  Rule01 rule_;
  std::optional<EdgeBoxTree> tree_;
};

// The candidate ab against every edge of the graph (the rule's words).
Verdict rule01_overlaying_edges_brute(const EnclosedPoints& points, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule01& rule);

// The same answer through the index. Precondition: every edge of `graph` has been
// inserted into `index` with rule01_reach_box (the index may hold more edges,
// e.g. removed ones; those are ignored).
Verdict rule01_overlaying_edges_indexed(const EnclosedPoints& points, const Sdg& graph,
                                        const EdgeKey& candidate, const Rule01& rule, const EdgeBoxTree& index);

// Brute when context.brute or index == nullptr, indexed otherwise.
Verdict rule01_overlaying_edges(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate,
                                const Rule01& rule, const EdgeBoxTree* index);

// The rule as Steps 2, 5, 6 and 7 apply it to a new edge (registry.cpp):
// over the step's Rule01Index; in Step 6 it also holds between the two new
// sides of a quadrilateral (EdgeCandidate::partner).
EdgeTest rule01_edge_form(const StepInputs& inputs);

}  // namespace sdg
