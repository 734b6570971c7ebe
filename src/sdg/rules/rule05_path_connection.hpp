// Rule 5 (Path Connection Rule), Mencl & Müller: "An edge e connecting two
// end points of recognized feature paths pth1 and pth2 is valid iff the
// definition for paths is not violated at both end points of e with respect
// to pth1 and pth2 (not necessarily distinct) and the length of e does not
// exceed the length of one of the end edges of pth1 or pth2 by a certain
// factor: |e| <= path_conn_factormax · max(|e1|, |e2|)."
//
// Readings (docs/spec/rule05.md):
//  - A path end is an end point x of an open path together with its end edge
//    x y (y the next vertex of the path). "The definition for paths is not
//    violated at x" is Definition 2 at x for the edges xy and e:
//    angle(y − x, z − x) >= path_classifier_anglemin (z the other end of e),
//    exactly as def2_path.hpp decides it. The same at the other end.
//  - The length bound is Rule 5's (the max of both end edges; Step 5's
//    algorithm text names only one, Rule 5 governs), "<=", compared squared.
//  - The two ends may belong to the same path (pth1 = pth2), but must be
//    different points.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/defs/def2_path.hpp"
#include "sdg/graph/sdg.hpp"

#include <vector>

namespace sdg {

struct PathEnd {
  std::size_t point;  // the end point x
  std::size_t inner;  // its neighbour y on the path: the end edge is xy
  bool operator<(const PathEnd& o) const { return point != o.point ? point < o.point : inner < o.inner; }
  bool operator==(const PathEnd& o) const { return point == o.point && inner == o.inner; }
};

struct Rule05 {
  explicit Rule05(const Params& params);
  Def2 def2;
  Rational factor;  // path_conn_factormax
};

// |pc|² <= factor² · max(|e_p|², |e_c|²): the length condition alone.
bool rule05_length_holds(const std::vector<Point3>& points, const PathEnd& p, const PathEnd& c, const Rule05& rule);

// Rule 5 for the connection of p and c: accepted, or rejected with witness_kind
// "edge" and the end edge (x, y) at which Definition 2 fails, or with no witness
// when only the length bound fails.
Verdict rule05_path_connection(const std::vector<Point3>& points, const PathEnd& p, const PathEnd& c,
                                   const Rule05& rule);

}  // namespace sdg
