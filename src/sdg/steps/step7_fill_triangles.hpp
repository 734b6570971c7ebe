// Step 7: filling the wire frame with triangles (Mencl & Müller, Operations 2–4).
//
// "Sort all pairs of incident edges of G according to their enclosed angle ...
// WHILE there is an edge pair of G which was not yet considered DO choose the
// edge pair ee (incident point p) with the smallest angle enclosed. IF the edge
// pair ee, the point p and the induced triangle fulfill Rules 1, 2, 9, 10, 11,
// 12, 13 AND p fulfills Rule 14 THEN add the face abc to FT, add the (possibly)
// new edge to SDG(6), insert the (possibly) new edge pairs in the sorted list."
//
// Decisions (docs/spec/step7.md):
// - An edge pair is (p; a, b), a < b, pa and pb edges of G. Order: the angle at
//   p, increasing, compared exactly (the key sign(d)·d²/(|pa|²|pb|²) is strictly
//   decreasing in the angle); ties by (p, a, b) lexicographically.
// - Each pair enters the queue once (at the start, or when the closing edge of
//   an accepted triangle creates it) and is considered when popped; a pair
//   refused by Rules 1, 2, 9–13 is not reconsidered, one refused by Rule 14
//   returns to the queue when a face at its point is inserted (rule14.md).
// - "Considered" when its triangle already is in FT (inserted through another
//   pair of the same triangle): the pair is popped and recorded as
//   `face_exists`, nothing changes.
// - Rules 1 and 2 concern edges to be inserted: they are checked for the
//   closing edge ab only, and only when ab is not yet in G (pa, pb are in G).
// - A degenerate triangle (p, a, b collinear) is refused (Definition 5's remark).
// - Rules are evaluated cheapest first, in the order of rules_of_step(7)
//   (rules/registry.hpp), then the user-defined ones; the verdict is the
//   conjunction of the enabled ones and the first failing rule is recorded.
// - Definition 5 for Rule 14 sees the current G (N(p)) and the faces of FT at p.
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/steps/context.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sdg {

struct Step7Result {
  Sdg graph;                                 // G with the closing edges (step 7)
  std::vector<Face> faces;                   // FT, canonical triples, in order of insertion
  std::size_t pairs_considered = 0;
  std::map<std::string, std::size_t> verdicts;  // "accepted", "face_exists", "rule09", ... -> count
};

// `progress`, when given, is called about every 1% of the edge pairs with the
// fraction considered so far (pairs considered / pairs queued so far).
// `graph` is taken by value: the pipeline moves the last stage in.
Step7Result step7_fill_triangles(const Context& context, Sdg graph, Trace& trace,
                                 const std::function<void(double)>& progress = {});

}  // namespace sdg
