// Step 3: SDG(3) marks the edges of the rings and paths that
// step3_rings.cpp and step3_paths.cpp find (docs/spec/step3.md).
#include "sdg/steps/step3_features.hpp"

namespace sdg {

Sdg step3_features(const Context& context, Sdg graph, Features& features, Trace& trace) {
  features = Features{};
  // The definitions the rule set disables classify nothing (docs/spec/rules.md).
  if (context.rules.enabled("def1")) features.rings = find_rings(context, graph, features.ring_searches_truncated, trace);
  if (context.rules.enabled("def2")) features.paths = find_paths(context, graph, features.path_searches_truncated, trace);
  for (const Ring& r : features.rings)
    for (std::size_t i = 0; i < r.vertices.size(); ++i)
      graph.info(r.vertices[i], r.vertices[(i + 1) % r.vertices.size()]).features |= kRing;
  for (const Path& p : features.paths) {
    const std::size_t m = p.vertices.size();
    for (std::size_t i = 0; i + 1 < m; ++i) graph.info(p.vertices[i], p.vertices[i + 1]).features |= kPath;
    if (p.closed) graph.info(p.vertices[m - 1], p.vertices[0]).features |= kPath;
  }
  return graph;
}

}  // namespace sdg
