#include "sdg/rules/rule04_ring_clustering.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"
#include "sdg/spatial/segment_distance.hpp"

#include <stdexcept>

namespace sdg {

Rule04::Rule04(const Params& params) : def3(params) {}

Rational smallest_squared_ring_distance(const std::vector<Point3>& points, const Ring& r1, const Ring& r2) {
  const auto& u = r1.vertices;
  const auto& w = r2.vertices;
  Rational best = -1;
  for (std::size_t i = 0; i < u.size(); ++i)
    for (std::size_t j = 0; j < w.size(); ++j) {
      const Rational d = segment_squared_distance(points[u[i]], points[u[(i + 1) % u.size()]], points[w[j]],
                                                  points[w[(j + 1) % w.size()]]);
      if (sgn(best) < 0 || d < best) best = d;
    }
  return best;
}

bool rings_belong_apart(const std::vector<Point3>& points, const Ring& r1, const Ring& r2, const Rule04& rule) {
  const Vector3 v = r2.centroid - r1.centroid;
  if (!almost_perpendicular(v, r1.normal, rule.def3) || !almost_perpendicular(v, r2.normal, rule.def3)) return false;
  return squared_length(v) > smallest_squared_ring_distance(points, r1, r2);
}

std::optional<std::pair<std::size_t, std::size_t>> rule04_violating_rings(const std::vector<Point3>& points,
                                                                          const FeatureIndex& features,
                                                                          const EdgeKey& ab, const Rule04& rule) {
  const auto& rings = features.features().rings;
  for (const auto& pair : features.connected_rings(ab.first, ab.second))
    if (rings_belong_apart(points, rings[pair.first], rings[pair.second], rule)) return pair;
  return std::nullopt;
}

Verdict rule04_ring_clustering(const std::vector<Point3>& points, const FeatureIndex& features, const EdgeKey& ab,
                               const Rule04& rule) {
  const auto pair = rule04_violating_rings(points, features, ab, rule);
  return pair ? rejected_by_rings(features, *pair) : Verdict::accept();
}

EdgeTest rule04_edge_form(const StepInputs& inputs) {
  if (!inputs.features) throw std::logic_error("Rule 4 needs the step's feature index");
  const std::vector<Point3>& points = inputs.context.points.points;
  const FeatureIndex* features = inputs.features;
  return [&points, features, rule = Rule04(inputs.context.params)](const EdgeCandidate& c) {
    return rule04_ring_clustering(points, *features, c.edge, rule);
  };
}

}  // namespace sdg
