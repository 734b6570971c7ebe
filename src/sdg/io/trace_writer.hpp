// The trace as a file (docs/spec/trace.md): one JSON object per decision and
// line, candidate and witness as input indices, the witness kind under its
// name (core/verdict.hpp).
#pragma once

#include "sdg/core/point_set.hpp"
#include "sdg/graph/trace.hpp"

#include <string>

namespace sdg {

// Writes `trace` atomically to `path`. with_values = false leaves out the
// numbers (an index-only fixture of a real scan must carry nothing derived
// from its coordinates).
void write_trace(const std::string& path, const Trace& trace, const PointSet& points, bool with_values = true);

}  // namespace sdg
