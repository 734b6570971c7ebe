// Step 5: connection of features of the same kind, SDG(5).
//
// Mencl & Müller: "FOR EACH end point p_path_end of a path pth in the graph DO
// IF there is another path end point p_connect in the neighborhood of
// p_path_end AND the connection satisfies the path definition at its start
// and end AND it does not exceed path_conn_factormax · |e_path_end| AND it
// does not violate Rule 1 AND it does not violate Rule 2 THEN connect."
//
// Decisions (docs/spec/step5.md):
// - The paths are Step 3's, restricted to SDG(4): a path that lost edges in
//   Step 4 is cut there into its surviving runs, and runs of at least two
//   edges (Definition 2) are paths again, with new end points at the cut.
//   Closed paths have no end points unless Step 4 cut them.
// - "In the neighbourhood of": within the length bound of Rule 5, i.e.
//   |pc| <= path_conn_factormax · max(|e_p|, |e_c|); no other pair can be
//   valid. Indexed: every such pair lies in the ball of radius
//   path_conn_factormax·|e_p| around p or in that around c, so querying a
//   kd-tree with the ball box around every end finds every pair. Brute: all
//   pairs of ends.
// - Order: the candidate pairs (p, c) that satisfy Rule 5 are tried in
//   increasing exact length |pc| (ties: the edge's point indices, then the
//   end edges'); each is tested with Rules 1 and 2 against the current graph
//   (with the connections made so far) and added when both hold. An end point
//   joined once is no longer a path end (it is now inside a longer path), so
//   later pairs using it are skipped. The result is independent of input
//   order and of the order in which paths were reported.
#pragma once

#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/rules/rule05_path_connection.hpp"
#include "sdg/steps/context.hpp"

#include <vector>

namespace sdg {

// The ends of Step 3's paths that survive in `graph` (cut as described), sorted, unique.
std::vector<PathEnd> path_ends(const Features& features, const Sdg& graph);

// Every pair of ends (p, c) at different points with |pc| <= path_conn_factormax ·
// max(|e_p|, |e_c|) and no edge pc in the graph, as p < c, sorted by the order above.
// context.brute: all pairs; otherwise through a kd-tree.
std::vector<std::pair<PathEnd, PathEnd>> path_connection_candidates(const Context& context, const Sdg& graph,
                                                                    const std::vector<PathEnd>& ends);

// SDG(5) from SDG(4). Records every candidate pair: inserted, or the rule that refused it.
Sdg step5_path_connection(const Context& context, Sdg graph, const Features& features, Trace& trace);

}  // namespace sdg
