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

Verdict rule14_smoothness_admitted(TriangulationAroundPoint& around_p, std::size_t a, std::size_t b, bool brute,
                                   const TriangulationAroundPoint::TriangleAdmits& admits) {
  const bool optimal = brute ? around_p.in_optimal_admitted_triangulation_exhaustive(a, b, admits)
                             : around_p.in_optimal_admitted_triangulation(a, b, admits);
  if (optimal) return Verdict::accept();
  return Verdict::rejected_by_point(around_p.point());
}

TriangleTest rule14_triangle_form(const StepInputs& inputs) {
  if (!inputs.fans) throw std::logic_error("Rule 14 needs the step's triangulations around the points");
  FansAroundPoints* fans = inputs.fans;
  const bool brute = inputs.context.brute;
  const bool all_corners = inputs.readings.is("rule14_scope", "all_corners");
  // At `at`, the pair (x, y): under def5_completion = admitted_triangles the
  // completions there use only what the step admits now.
  auto judge = [fans, brute](TriangulationAroundPoint& around, std::size_t at, std::size_t x, std::size_t y) {
    const auto& admits = fans->admits();
    if (!admits) return rule14_smoothness(around, x, y, brute);
    return rule14_smoothness_admitted(around, x, y, brute,
                                      [&admits, at](std::size_t u, std::size_t v) { return admits(at, u, v); });
  };
  return [fans, all_corners, judge](const TriangleCandidate& t) {
    Verdict v = judge(fans->around(t.p), t.p, t.a, t.b);
    if (!v.accepted || !all_corners) return v;
    for (const auto& [corner, x, y] : {std::array{t.a, t.p, t.b}, std::array{t.b, t.p, t.a}}) {
      Verdict w = judge(fans->around_with(corner, y), corner, x, y);
      if (!w.accepted) return w;
    }
    return v;
  };
}

}  // namespace sdg
