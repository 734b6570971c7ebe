#include "sdg/rules/rule05_path_connection.hpp"

#include "sdg/exact/length_predicates.hpp"

namespace sdg {

Rule05::Rule05(const Params& params) : def2(params), factor(params.path_conn_factormax) {}

bool rule05_length_holds(const std::vector<Point3>& points, const PathEnd& p, const PathEnd& c, const Rule05& rule) {
  return within_scaled_longer(points[p.point], points[c.point], rule.factor, points[p.point], points[p.inner],
                              points[c.point], points[c.inner]);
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
