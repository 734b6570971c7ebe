#include "sdg/rules/rule10_triangle_intersection.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

namespace sdg {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;

struct TriangleIntersection::Points {
  std::vector<Kernel::Point_3> p;
};

TriangleIntersection::TriangleIntersection(const std::vector<Point3>& points) : points_(new Points) {
  points_->p.reserve(points.size());
  for (const Point3& q : points) points_->p.emplace_back(Kernel::FT(q.x), Kernel::FT(q.y), Kernel::FT(q.z));
}

TriangleIntersection::~TriangleIntersection() = default;

bool TriangleIntersection::intersect(const Face& f, const Face& g) const {
  const auto& P = points_->p;
  std::size_t shared[3], f_only[3], g_only[3];
  std::size_t ns = 0, nf = 0, ng = 0;
  for (std::size_t x : f) (std::find(g.begin(), g.end(), x) != g.end() ? shared[ns++] : f_only[nf++]) = x;
  for (std::size_t x : g)
    if (std::find(f.begin(), f.end(), x) == f.end()) g_only[ng++] = x;
  // The lazy Triangle_3 / Segment_3 objects allocate: built only in the case that needs them.
  auto triangle = [&](const Face& t) { return Kernel::Triangle_3(P[t[0]], P[t[1]], P[t[2]]); };
  switch (ns) {
    case 0:
      return CGAL::do_intersect(triangle(f), triangle(g));
    case 1:
      return CGAL::do_intersect(Kernel::Segment_3(P[f_only[0]], P[f_only[1]]), triangle(g)) ||
             CGAL::do_intersect(Kernel::Segment_3(P[g_only[0]], P[g_only[1]]), triangle(f));
    case 2: {
      const auto& u = P[shared[0]];
      const auto& v = P[shared[1]];
      const auto& a = P[f_only[0]];
      const auto& b = P[g_only[0]];
      return CGAL::orientation(u, v, a, b) == CGAL::COPLANAR &&
             CGAL::coplanar_orientation(u, v, a, b) == CGAL::POSITIVE;
    }
    default:
      return false;
  }
}

Verdict rule10_triangle_intersection_brute(const FaceSet& faces, const Face& candidate,
                                           const TriangleIntersection& test) {
  for (const Face& f : faces.faces())
    if (test.intersect(candidate, f)) return {false, "face", {f[0], f[1], f[2]}};
  return Verdict::accept();
}

Verdict rule10_triangle_intersection_indexed(const std::vector<Point3>& points, const FaceSet& faces,
                                             const Face& candidate, const TriangleIntersection& test,
                                             const FaceBoxTree& index) {
  std::vector<std::size_t> near;
  index.query(triangle_box(points, candidate), near);
  for (std::size_t id : near) {
    const Face& f = faces.faces()[id];
    if (test.intersect(candidate, f)) return {false, "face", {f[0], f[1], f[2]}};
  }
  return Verdict::accept();
}

}  // namespace sdg
