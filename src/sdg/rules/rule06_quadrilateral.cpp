#include "sdg/rules/rule06_quadrilateral.hpp"

#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

namespace sdg {

Rule06::Rule06(const Params& params) : angle_min(params.quadri_edge_anglemin) {}

Verdict rule06_quadrilateral(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& e,
                             const Rule06& rule) {
  if (graph.has_edge(e.first, e.second)) return Verdict::accept();  // valid by default
  for (const auto& [x, y] : {e, EdgeKey{e.second, e.first}}) {
    for (std::size_t w : graph.neighbours(x))  // angle at x between y − x and w − x, filtered on the points
      if (compare_angle_at(points[x], points[y], points[w], rule.angle_min) == CGAL::SMALLER)
        return Verdict::rejected_by_edge(x, w);
  }
  return Verdict::accept();
}

EdgeTest rule06_edge_form(const StepInputs& inputs) {
  const std::vector<Point3>& points = inputs.context.points.points;
  return [&points, rule = Rule06(inputs.context.params)](const EdgeCandidate& c) {
    return rule06_quadrilateral(points, c.graph, c.edge, rule);
  };
}

}  // namespace sdg
