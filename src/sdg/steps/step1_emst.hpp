// Step 1: SDG(1) = EMST(P), the Euclidean minimum spanning tree.
//
// Indexed form: the EMST is a subgraph of every Delaunay triangulation (each
// EMST edge pq has an empty closed diametral ball, under our strict total
// order of edges), so Kruskal runs on the Delaunay edges only.
// Brute form: Prim's algorithm over all n(n−1)/2 pairs, the paper's words.
// Both rank edges by the total order of exact/edge_length_order.hpp, under
// which the EMST is unique, so both return the same tree edge for edge.
#pragma once

#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/steps/context.hpp"

namespace sdg {

Sdg step1_emst(const Context& context, Trace& trace);

// The literal O(n²) form, also chosen by step1_emst when context.brute is set.
Sdg step1_emst_brute(const Context& context, Trace& trace);

}  // namespace sdg
