// One trace decision as a sentence of `sdg explain` ("Step 4, Rule 3 (Graph
// Clustering): deleted edge 1–4; witness point 1; |ab| = 9 > …"), with the
// trace's own numbers (Rule 3's and Rule 4's values, Step 7's angle and rank);
// and the small formats the stories share.
#pragma once

#include "cli/trace_events.hpp"

#include <string>
#include <vector>

namespace sdg::cli {

std::string event_sentence(const TraceEvent& e);

// "%.4g"; a count or a position in full (14260, not 1.426e+04); indices
// joined by sep, the first `limit` of them.
std::string number_text(double v);
std::string count_text(double v);
std::string join_indices(const std::vector<std::size_t>& v, const char* sep, std::size_t limit = 16);

}  // namespace sdg::cli
