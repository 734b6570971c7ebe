// Rule 2 (Thin Triangle Rule), Mencl & Müller: "An edge ab to be inserted in
// the graph has to fulfill: there is no point p where one of the angles
// arc(a, b, p) and arc(b, a, p) with ab is smaller than thin_triangle_anglemin"
// (10°), arc(a, b, p) being the angle at a in the triangle abp.
//
// Reading (docs/spec/rule02.md, DESIGN §4): word for word every point beyond b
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

#include "sdg/context.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/verdict.hpp"
#include "sdg/spatial/point_kd_tree.hpp"

#include <vector>

namespace sdg {

// Rule 2 prepared once per step.
struct Rule02 {
  explicit Rule02(const Params& params);
  AngleThreshold thin;   // thin_triangle_anglemin
  bool bounded;          // thin_triangle_anglemin < 90°
  Rational reach;        // > tan(thin_triangle_anglemin) when bounded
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

// Reading rule02_point_range = beside_unforced: every point beside ab except
// one that makes ab thin at one end only, say b, and shares a graph edge with
// the other end a: the thin triangle abp is then forced by the short edge ap
// (every triangle on ap whose third corner is as far as b is thin).
bool forced_by_short_edge(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& candidate,
                          std::size_t p, const Rule02& rule);
Verdict rule02_thin_triangle_unforced(const Context& context, const Sdg& graph, const EdgeKey& candidate,
                                      const Rule02& rule, const PointKdTree* index);

// Reading rule02_in_step7 = induced_triangle: the triangle p a b of a Step 7
// edge pair at p is refused when its angle at a or at b is below
// thin_triangle_anglemin (witness p).
Verdict rule02_induced_triangle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                                const Rule02& rule);

// Brute when context.brute or index == nullptr, indexed otherwise.
Verdict rule02_thin_triangle(const Context& context, const EdgeKey& candidate, const Rule02& rule,
                             const PointKdTree* index);

}  // namespace sdg
