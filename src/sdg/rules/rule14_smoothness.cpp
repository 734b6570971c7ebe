#include "sdg/rules/rule14_smoothness.hpp"

#include "sdg/core/readings.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

#include <array>
#include <stdexcept>

namespace sdg {

Verdict rule14_smoothness(const TriangulationAroundPoint& around_p, std::size_t a, std::size_t b, bool brute) {
  const bool optimal = brute ? around_p.in_optimal_triangulation_exhaustive(a, b)
                             : around_p.in_optimal_triangulation(a, b);
  if (optimal) return Verdict::accept();
  return Verdict::rejected_by_point(around_p.point());
}

TriangleTest rule14_triangle_form(const StepInputs& inputs) {
  if (!inputs.fans) throw std::logic_error("Rule 14 needs the step's triangulations around the points");
  FansAroundPoints* fans = inputs.fans;
  const bool brute = inputs.context.brute;
  const bool all_corners = inputs.readings.is("rule14_scope", "all_corners");
  return [fans, brute, all_corners](const TriangleCandidate& t) {
    Verdict v = rule14_smoothness(fans->around(t.p), t.a, t.b, brute);
    if (!v.accepted || !all_corners) return v;
    for (const auto& [corner, x, y] : {std::array{t.a, t.p, t.b}, std::array{t.b, t.p, t.a}}) {
      Verdict w = rule14_smoothness(fans->around_with(corner, y), x, y, brute);
      if (!w.accepted) return w;
    }
    return v;
  };
}

}  // namespace sdg
