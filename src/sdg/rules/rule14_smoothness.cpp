#include "sdg/rules/rule14_smoothness.hpp"

namespace sdg {

Verdict rule14_smoothness(const TriangulationAroundPoint& around_p, std::size_t a, std::size_t b, bool brute) {
  const bool optimal = brute ? around_p.in_optimal_triangulation_exhaustive(a, b)
                             : around_p.in_optimal_triangulation(a, b);
  if (optimal) return Verdict::accept();
  return Verdict::rejected_by_point(around_p.point());
}

}  // namespace sdg
