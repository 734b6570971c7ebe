#include "sdg/rules/rule05_path_connection.hpp"

#include "sdg/exact/interval.hpp"

#include <algorithm>

namespace sdg {

Rule05::Rule05(const Params& params) : def2(params), factor(params.path_conn_factormax) {}

bool rule05_length_holds(const std::vector<Point3>& points, const PathEnd& p, const PathEnd& c, const Rule05& rule) {
  {  // the filter: the same comparison on enclosures of the points
    const FastIntervalVector3 pp = unprotected_interval_of(points[p.point]), pi = unprotected_interval_of(points[p.inner]),
                              cp = unprotected_interval_of(points[c.point]), ci = unprotected_interval_of(points[c.inner]);
    const FastInterval f = unprotected_interval_of(rule.factor);
    const FastInterval::Protector upward;
    const FastIntervalVector3 ep = pp - pi, ec = cp - ci, pc = pp - cp;
    const FastInterval lhs = dot(pc, pc), rhs = f * f * CGAL::max(dot(ep, ep), dot(ec, ec));
    if (lhs.sup() <= rhs.inf()) return true;
    if (lhs.inf() > rhs.sup()) return false;
  }
  const Rational ep = squared_distance(points[p.point], points[p.inner]);
  const Rational ec = squared_distance(points[c.point], points[c.inner]);
  return squared_distance(points[p.point], points[c.point]) <= rule.factor * rule.factor * std::max(ep, ec);
}

Verdict rule05_path_connection(const std::vector<Point3>& points, const PathEnd& p, const PathEnd& c,
                               const Rule05& rule) {
  if (!path_angle_holds(points[p.inner], points[p.point], points[c.point], rule.def2))
    return Verdict::rejected_by_edge(p.point, p.inner);
  if (!path_angle_holds(points[p.point], points[c.point], points[c.inner], rule.def2))
    return Verdict::rejected_by_edge(c.point, c.inner);
  if (!rule05_length_holds(points, p, c, rule)) return Verdict::reject();
  return Verdict::accept();
}

}  // namespace sdg
