// Rule 3 (Graph Clustering) recomputed by `sdg explain --edge` for any edge of
// SDG(3), kept or deleted: at each end point p the neighbourhood Nbhd(p) of
// radius |ab| in SDG(3) (replayed from the trace), its size and average edge
// length, the limit clustering_factormax × average and whether |ab| stays
// within it (exactly, as the rule decides: rule03_graph_clustering.hpp), and,
// when condition 1 fails, the rings and paths condition 2 finds it connecting.
// So "why did this long edge survive?" has an answer. The lengths are display
// only; the verdicts are the library's exact comparisons.
#pragma once

#include "cli/explain_story.hpp"

#include "sdg/core/params.hpp"
#include "sdg/exact/rational.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sdg::cli {

// {"ends": [{"point", "length", "nbhd_edges", "nbhd_average_length",
//   "clustering_factormax", "limit", "condition1_holds"}, ...],
//  "condition1_holds", "condition2": [{"kind": "two rings" | "a ring and a path",
//  "features": [[vertices], [vertices]]}, ...], "verdict", "deciding"}, or null
// when ab is not an edge of SDG(3).
nlohmann::json rule03_story(const TraceIndex& index, const std::vector<Point3>& points, const Params& params,
                            const Edge& ab);

// The lines `sdg explain` prints for it.
std::string rule03_text(const nlohmann::json& rule03);

}  // namespace sdg::cli
