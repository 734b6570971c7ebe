// Rule 2 (Thin Triangle Rule), Mencl & Müller: "An edge ab to be inserted in
// the graph has to fulfill: there is no point p where one of the angles
// arc(a, b, p) and arc(b, a, p) with ab is smaller than thin_triangle_anglemin"
// (10°), arc(a, b, p) being the angle at a in the triangle abp.
//
// Reading (docs/spec/rule02.md): word for word every point beyond b
// on (or near) the line ab gives a tiny angle at a, and any dense sample would
// reject almost every edge. Figure 3(b) shows a point close beside the edge. So
// only points p that lie BESIDE the segment count — both angles at a and at b
// are below 90°, i.e. p projects strictly inside ab — and ab is rejected when
// one of those two angles is below thin_triangle_anglemin. A point on the open
// segment itself (angle 0°) therefore always rejects; the end points are not p.
//
// Brute form: every point of P. Indexed form: a violator p has distance
// < tan θ · |ab| from the segment (rule02.md), so it lies in the segment's reach
// box; a kd-tree returns every point in that box. Both test in increasing point
// order and report the first violator.
#pragma once

#include "sdg/core/readings.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/rule_inputs.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <vector>

namespace sdg {

// Rule 2 prepared once per step.
struct Rule02 {
  // Which points count (reading rule02_point_range, docs/spec/readings.md).
  enum class PointRange { all_beside, neighbours_beside, beside_unforced, beside_except_short_edge, beside_except_needle,
                          beside_except_forced_or_needle };
  explicit Rule02(const Params& params, PointRange range = PointRange::all_beside);
  Rule02(const Params& params, const ReadingSet& readings);
  PointRange range;
  Rational degrees;      // thin_triangle_anglemin
  AngleThreshold thin;   // thin_triangle_anglemin
  bool bounded;          // thin_triangle_anglemin < 90°
  Rational reach;        // > tan(thin_triangle_anglemin) when bounded
  Rational spindle;      // >= cot(thin_triangle_anglemin / 2) / 2 when bounded (beside_unforced)
};

// True when the point p makes ab thin (exact). Precondition: a != b; p may be anything.
bool makes_thin_triangle(const Point3& a, const Point3& b, const Point3& p, const Rule02& rule);

// The candidate ab against every point (the rule's words).
Verdict rule02_thin_triangle_brute(const std::vector<Point3>& points, const EdgeKey& candidate, const Rule02& rule);

// The same answer through a kd-tree over the same points.
Verdict rule02_thin_triangle_indexed(const std::vector<Point3>& points, const EdgeKey& candidate, const Rule02& rule,
                                     const PointKdTree& index);

// Reading rule02_point_range = neighbours_beside (docs/spec/readings.md): only
// the graph neighbours of a and of b count, in increasing point order (the
// rule looks at a handful of points; brute and indexed are the same loop).
Verdict rule02_thin_triangle_neighbours(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                                        const Rule02& rule);

// Reading rule02_point_range = beside_unforced (docs/spec/readings.md): every
// point beside ab counts except one whose thin triangle is forced: p makes ab
// thin at one end only, say b, p shares a graph edge with the other end a, and
// every triangle on that short edge ap on b's side is thin — no point x other
// than a and p on b's side of the line ap (the half-space of the direction from
// ap towards b) sees ap under an angle of thin_triangle_anglemin or more. Then
// no triangulation containing ap (an edge of the graph, on the surface by
// Assumption 1) avoids a thin triangle on that side, and Rule 2 does not forbid it.
// index == nullptr: the brute form (every point); otherwise a kd-tree query of
// the ball that holds every point seeing ap under the bound or more.
bool every_triangle_on_is_thin(const std::vector<Point3>& points, std::size_t a, std::size_t p, std::size_t b,
                               const Rule02& rule, const PointKdTree* index);
// beside_except_needle: the short edge np (n the end of ab that p is close
// to) is no longer than |ab|·sin θ. Then every triangle n p x whose corner x
// lies at least |ab| from n has an angle of at most θ at x (law of sines:
// sin∠x = |np|·sin∠p / |nx| ≤ sin θ, and ∠x < ∠p): the thin triangle abp is
// a needle on a short edge, not a cap whose apex p lies over the middle of ab.
// Exact: 1 − |np|²/|ab|² ≥ cos²θ.
bool short_at_scale_of(const Point3& n, const Point3& p, const Point3& a, const Point3& b, const Rule02& rule);
bool forced_by_short_edge(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                          std::size_t p, const Rule02& rule, const PointKdTree* index);
// The readings that exempt a point thin at one end only and joined to the
// other end, by rule.range: beside_unforced (when forced_by_short_edge's last
// test holds), beside_except_short_edge (always), beside_except_needle (when
// short_at_scale_of holds) and beside_except_forced_or_needle (either).
Verdict rule02_thin_triangle_unforced(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule02& rule, const PointKdTree* index);

// Reading rule02_in_step7 = induced_triangle: the triangle p a b of a Step 7
// edge pair at p is refused when its angle at a or at b is below
// thin_triangle_anglemin (witness p).
Verdict rule02_induced_triangle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                                const Rule02& rule);

// The rule in the reading of rule.range: the graph is needed for every range
// but all_beside. Brute when context.brute or index == nullptr.
Verdict rule02_in_reading(const RuleContext& context, const Sdg& graph, const EdgeKey& candidate, const Rule02& rule,
                          const PointKdTree* index);

// Brute when context.brute or index == nullptr, indexed otherwise.
Verdict rule02_thin_triangle(const RuleContext& context, const EdgeKey& candidate, const Rule02& rule,
                             const PointKdTree* index);

// The rule as Steps 2, 5, 6 and 7 apply it to a new edge (registry.cpp), in
// the reading rule02_point_range, over the points' kd-tree.
EdgeTest rule02_edge_form(const StepInputs& inputs);
// Step 7 under the reading rule02_in_step7 = induced_triangle: the triangle
// pab itself (rule02_induced_triangle); otherwise an empty test, and Step 7
// applies the edge form to the closing edge.
TriangleTest rule02_triangle_form(const StepInputs& inputs);

}  // namespace sdg
