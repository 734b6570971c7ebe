#include "sdg/rules/rule13_edge_pair_angle.hpp"

namespace sdg {

Verdict rule13_edge_pair_angle(const std::vector<Point3>& points, std::size_t p, std::size_t a, std::size_t b,
                               const AngleThreshold& edgepair_anglemax) {
  if (compare_angle_at(points[p], points[a], points[b], edgepair_anglemax) == CGAL::LARGER)
    return Verdict::reject();
  return Verdict::accept();
}

}  // namespace sdg
