// Step 6: connection of associated edges in the graph, SDG(6).
//
// Mencl & Müller: "FOR EACH edge e in SDG(5) DO 1. Search the nearest almost
// parallel edge e1 according to Definition 4 and the Search Space Rule 7.
// 2. Define the not selfcrossing quadrilateral q = e e1 ea eb. IF q fulfills
// Rule 1 AND Rule 2 AND ea and eb of q do not violate Rule 6 AND they do not
// violate Rule 8 THEN insert ea and eb."
//
// Decisions (docs/spec/step6.md):
// - The edges e are those of SDG(5), in increasing (smaller, larger) index
//   order; the partners e1 are searched among the edges of SDG(5) too (the
//   new edges ea, eb are neither visited nor partners). Rules 1, 2, 6 and 8
//   judge against the current graph, with the quadrilateral edges inserted
//   for earlier e.
// - "Nearest": by the distance between midpoints (the quantity of Rule 7);
//   ties by the smaller edge. e1 must share no point with e (else there is no
//   quadrilateral), be almost parallel to e (Definition 4) and lie in its
//   search space (Rule 7). Only the nearest such e1 is tried, as the paper
//   says; if its quadrilateral fails, e gets none.
// - Pairing: with e = ab and e1 = cd, q = a b d c (ea = ac, eb = bd) when
//   (b − a)·(d − c) > 0, else q = a b c d (ea = ad, eb = bc). Both edges run
//   "the same way round", which is the not self-crossing quadrilateral for
//   nearly parallel sides (the sign is never 0: the edges are almost parallel).
// - ea and eb are inserted together or not at all; an edge already in the
//   graph is valid by default (Rule 6) and not inserted again. For two new
//   edges, Rule 1 also holds between ea and eb.
// - Indexed nearest search: a kd-tree over the midpoints visited nearest
//   first (by a certified lower bound of the squared distance to e's
//   midpoint); it stops when every midpoint not yet visited is certainly
//   farther than the best qualifying one so far, so every qualifying edge at
//   least as near has been examined. Brute: all edges. Both forms examine a
//   candidate the same way: skipped when its distance enclosure is certainly
//   beyond the best's; qualification decided by the interval filters of
//   Definition 4 and Rule 7 (exact predicates when undecided); distances
//   compared exactly unless the enclosures already separate them; ties by the
//   smaller edge. The result is the minimum of (exact squared distance, edge)
//   over the qualifying edges, whatever the visiting order.
#pragma once

#include "sdg/defs/def4_almost_parallel.hpp"
#include "sdg/exact/segment_enclosure.hpp"
#include "sdg/graph/clustering.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule07_search_space.hpp"
#include "sdg/spatial/box.hpp"
#include "sdg/spatial/point_kd_tree.hpp"
#include "sdg/steps/context.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace sdg {

// The edges e1 may be drawn from, with a kd-tree over their midpoints.
struct MidpointIndex {
  MidpointIndex(const std::vector<Point3>& points, std::vector<EdgeKey> edges);
  std::vector<EdgeKey> edges;     // sorted
  std::vector<Point3> midpoints;  // exact
  std::vector<Box> boxes;         // point_box of each midpoint (interval filter of the distances)
  std::vector<SegmentEnclosure> enclosures;  // of each edge (the filters of Definition 4, Rule 7)
  PointKdTree tree;
};

struct AssociatedEdgeSearch {
  explicit AssociatedEdgeSearch(const Params& params, bool search_space = true, bool parallel_after_nearest = false)
      : def4(params), rule07(params), search_space(search_space), parallel_after_nearest(parallel_after_nearest) {}
  Def4 def4;
  Rule07 rule07;
  bool search_space;  // false: Rule 7 is disabled (docs/spec/rules.md)
  // Reading step6_partner = nearest_in_search_space: the search ignores
  // Definition 4, which the step then asks of the nearest edge found.
  bool parallel_after_nearest;
};

// e1 qualifies for e: no common point, Definition 4, Rule 7 (when enabled).
bool is_associated(const std::vector<Point3>& points, const EdgeKey& e, const EdgeKey& e1,
                   const AssociatedEdgeSearch& search);

// The nearest qualifying edge of index.edges (by midpoint distance, ties: smaller edge).
// brute: every edge is examined; otherwise the kd-tree's nearest-first visit.
// visited (optional): incremented once per candidate examined.
std::optional<EdgeKey> nearest_associated_edge(const std::vector<Point3>& points, const MidpointIndex& index,
                                               const EdgeKey& e, const AssociatedEdgeSearch& search, bool brute,
                                               std::size_t* visited = nullptr);

// The two connecting edges (ea, eb) of the not self-crossing quadrilateral of e and e1.
std::pair<EdgeKey, EdgeKey> quadrilateral_sides(const std::vector<Point3>& points, const EdgeKey& e,
                                                const EdgeKey& e1);

// SDG(6) from SDG(5). Rule 8 needs Step 3's rings and Step 4's separated ring pairs.
// Records, for every e, the insertion of ea/eb or the rule that refused them.
Sdg step6_associated_edges(const Context& context, Sdg graph, const Features& features,
                           const Clustering& clustering, Trace& trace);

}  // namespace sdg
