// Step 4: extraction of different objects out of the graph, SDG(4).
//
// Mencl & Müller: "FOR EACH edge e in SDG(3) DO IF e violates the Graph
// Clustering Rule 3 OR the Ring Clustering Rule 4 THEN delete this edge."
// "The number of objects can be detected by simply identifying the disjoint
// subgraphs."
//
// Decisions (docs/spec/step4.md):
// - Every edge is judged against SDG(3) as Step 4 received it (neighbourhoods
//   of Rule 3 include edges that Step 4 deletes as well); all violators are
//   deleted together at the end. So the result does not depend on the order
//   of the edges, and deleting one bridge cannot make its neighbours "long".
// - Rule 3 is tried first; an edge that passes it is tried with Rule 4.
// - The objects are the connected components of SDG(4): those with at least
//   one edge, and the isolated points (count_objects).
// - Rule 8 (Step 6) must know which rings Step 4 separated: every pair of
//   rings whose connecting edge Rule 4 deleted is reported in Clustering.
#pragma once

#include "sdg/graph/clustering.hpp"
#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/steps/context.hpp"


namespace sdg {

// SDG(4) from SDG(3) and Step 3's features. Records every deletion (rule03 with
// the end point whose neighbourhood it fails, rule04 with the two rings) and a
// final "objects" decision whose note gives the counts.
Sdg step4_clustering(const Context& context, Sdg graph, const Features& features, Clustering& clustering,
                     Trace& trace);

}  // namespace sdg
