#include "sdg/rules/rule10_triangle_intersection.hpp"

#include "sdg/exact/exact_doubles.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace sdg {

namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
using Doubles = CGAL::Exact_predicates_inexact_constructions_kernel;

// The test of the header on points of one kernel (only its exact predicates are used).
template <class Kernel>
bool closed_triangles_intersect(const std::vector<typename Kernel::Point_3>& P, const Face& f, const Face& g) {
  std::size_t shared[3], f_only[3], g_only[3];
  std::size_t ns = 0, nf = 0, ng = 0;
  for (std::size_t x : f) (std::find(g.begin(), g.end(), x) != g.end() ? shared[ns++] : f_only[nf++]) = x;
  for (std::size_t x : g)
    if (std::find(f.begin(), f.end(), x) == f.end()) g_only[ng++] = x;
  // Triangles and segments are built only in the case that needs them (Epeck's allocate).
  auto triangle = [&](const Face& t) { return typename Kernel::Triangle_3(P[t[0]], P[t[1]], P[t[2]]); };
  auto segment = [&](const std::size_t* e) { return typename Kernel::Segment_3(P[e[0]], P[e[1]]); };
  switch (ns) {
    case 0:
      return CGAL::do_intersect(triangle(f), triangle(g));
    case 1:
      return CGAL::do_intersect(segment(f_only), triangle(g)) || CGAL::do_intersect(segment(g_only), triangle(f));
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

}  // namespace

struct TriangleIntersection::Points {
  std::vector<Doubles::Point_3> images;  // exact double images (a positive scaling), when they exist
  std::vector<Exact::Point_3> exact;     // otherwise the rational points
};

TriangleIntersection::TriangleIntersection(const std::vector<Point3>& points, Route route) : points_(new Points) {
  if (route == Route::automatic)
    if (const auto images = exact_double_images(points)) {
      points_->images.reserve(points.size());
      for (const auto& c : *images) points_->images.emplace_back(c[0], c[1], c[2]);
      return;
    }
  points_->exact.reserve(points.size());
  for (const Point3& q : points) points_->exact.emplace_back(Exact::FT(q.x), Exact::FT(q.y), Exact::FT(q.z));
}

TriangleIntersection::~TriangleIntersection() = default;

bool TriangleIntersection::on_double_images() const { return points_->exact.empty(); }

bool TriangleIntersection::intersect(const Face& f, const Face& g) const {
  return on_double_images() ? closed_triangles_intersect<Doubles>(points_->images, f, g)
                                : closed_triangles_intersect<Exact>(points_->exact, f, g);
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
    if (id >= faces.size()) continue;  // a face removed again (the index keeps its box)
    const Face& f = faces.faces()[id];
    if (test.intersect(candidate, f)) return {false, "face", {f[0], f[1], f[2]}};
  }
  return Verdict::accept();
}

}  // namespace sdg
