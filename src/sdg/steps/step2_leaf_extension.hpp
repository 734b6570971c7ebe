// Step 2: extension of the graph at the leaf points of the EMST, SDG(2).
//
// Mencl & Müller: "FOR EACH leaf point p_leaf: find the closest point p_add (if
// there is one) in the search cone defined by the restriction of the angle
// arc(e_leaf, p_leaf p_add). IF |e_add| <= leaf_srch_len_factmax · |e_leaf| AND
// e_add fulfills Rule 1 AND Rule 2 THEN add the edge p_leaf p_add."
//
// Decisions (docs/spec/step2.md):
// - The cone's apex is the leaf l, its axis the outward continuation l − q of
//   the leaf edge ql; leaf_search_cone_angle (90°) is the FULL opening, so p is
//   in the cone iff angle(l − q, p − l) <= half of it (45°), boundary included.
// - Only the closest point of the cone is tried, as the paper says; if it is
//   farther than leaf_srch_len_factmax·|e_leaf| or fails Rule 1 or Rule 2 the
//   leaf gets no edge. (Restricting the search to the length ball first gives
//   the same result and is what both forms do.) Ties in distance: smaller index.
// - The leaves are those of SDG(1), processed once each in increasing canonical
//   index (so the result does not depend on input order). Rules 1 and 2 see the
//   current graph, with the edges added for earlier leaves. A leaf that has
//   meanwhile received an edge from an earlier leaf is no longer a leaf and is
//   skipped. Edges are only added, so no new leaves can arise.
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/exact/angle_filter.hpp"
#include "sdg/spatial/point_kd_tree.hpp"
#include "sdg/steps/context.hpp"

#include <optional>

namespace sdg {

// The search cone and length bound, prepared once per step for these points.
// p is in the cone of leaf l with neighbour q iff angle(l − q, p − l) <= half
// the opening, i.e. iff angle(q − l, p − l) >= 180° − half (exactly the same
// test, evaluated through an interval-filtered exact predicate).
struct LeafSearch {
  LeafSearch(const Params& params, const std::vector<Point3>& points);
  std::vector<Box> boxes;         // point_box of every point
  AngleThreshold opposite_angle;  // 180° − leaf_search_cone_angle / 2
  AngleFilter in_cone;            // compare(q, l, p) != SMALLER: p in the cone
  Rational length_factor;         // leaf_srch_len_factmax
};

// The closest point p (ties: smaller index) in the search cone of the leaf with
// |leaf p| <= length_factor · |neighbour leaf|; none if there is no such point.
// index == nullptr: every point is examined (brute form).
// reference: the edge whose length, times leaf_srch_len_factmax, bounds |e_add|
// (default: the leaf edge; reading step2_length_reference, docs/spec/readings.md).
std::optional<std::size_t> closest_in_search_cone(const std::vector<Point3>& points, std::size_t leaf,
                                                  std::size_t neighbour, const LeafSearch& search,
                                                  const PointKdTree* index,
                                                  std::optional<EdgeKey> reference = std::nullopt);

// SDG(2) from SDG(1). Records one Decision per leaf in the trace.
Sdg step2_leaf_extension(const Context& context, Sdg graph, Trace& trace);

}  // namespace sdg
