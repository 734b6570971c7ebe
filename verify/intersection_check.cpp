// Rule 10 (paper: a new triangle must not intersect the mesh): two faces may
// meet only in what they share.
//  - no shared vertex: any contact is illegal (CGAL do_intersect, exact);
//  - one shared vertex v, faces vab and vcd: their intersection is convex and
//    contains v, so it is more than {v} exactly when segment ab meets vcd or
//    segment cd meets vab (a ray from v through a second common point leaves
//    both triangles through ab and cd; the nearer exit lies in the other face);
//  - a shared edge uw, faces uwa and uwb: in different planes they meet in uw
//    only; in one plane they overlap exactly when a and b lie on the same side
//    of the line uw (folded onto each other).
// Kernel: Epeck (filtered exact predicates on the exact input rationals).
// Candidates: CGAL box_self_intersection_d on closed double boxes enclosing
// the exact coordinates (CGAL::to_interval), so no touching pair is missed.
#include "checks.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>

namespace sdg::verify {
namespace {

using K = CGAL::Epeck;
using ExactNumber = K::FT::ET;

K::FT to_ft(const Rational& q) { return K::FT(ExactNumber(q.get_mpq_t())); }

struct Geometry {
  std::vector<K::Point_3> points;
  explicit Geometry(const std::vector<ExactPoint>& vertices) {
    points.reserve(vertices.size());
    for (const ExactPoint& p : vertices) points.emplace_back(to_ft(p.x), to_ft(p.y), to_ft(p.z));
  }
  K::Triangle_3 triangle(const Triangle& t) const { return {points[t.v[0]], points[t.v[1]], points[t.v[2]]}; }
};

// Is the contact of triangles s and t more than their shared vertices/edge?
bool illegal_contact(const Geometry& g, const Triangle& s, const Triangle& t) {
  std::size_t shared = 0, s_only[3], t_only[3], common[3];
  std::size_t ns = 0, nt = 0;
  for (std::size_t v : s.v) {
    if (std::find(t.v.begin(), t.v.end(), v) != t.v.end()) common[shared++] = v;
    else s_only[ns++] = v;
  }
  for (std::size_t v : t.v)
    if (std::find(s.v.begin(), s.v.end(), v) == s.v.end()) t_only[nt++] = v;
  const auto& P = g.points;
  switch (shared) {
    case 0:
      return CGAL::do_intersect(g.triangle(s), g.triangle(t));
    case 1:
      return CGAL::do_intersect(K::Segment_3(P[s_only[0]], P[s_only[1]]), g.triangle(t)) ||
             CGAL::do_intersect(K::Segment_3(P[t_only[0]], P[t_only[1]]), g.triangle(s));
    case 2: {
      const K::Point_3 &u = P[common[0]], &w = P[common[1]], &a = P[s_only[0]], &b = P[t_only[0]];
      return CGAL::coplanar(u, w, a, b) && CGAL::coplanar_orientation(u, w, a, b) == CGAL::POSITIVE;
    }
    default:
      return false;  // same vertex set: reported as duplicate_face, never reaches here
  }
}

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

// Calls test(i, j) for every pair of triangles whose boxes meet.
template <class Test>
void for_each_candidate_pair(const TriangleMesh& m, const Geometry& g, Test test) {
  std::vector<Box> boxes;
  boxes.reserve(m.triangles.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    CGAL::Bbox_3 box;
    for (std::size_t v : m.triangles[t].v) box += g.points[v].bbox();  // encloses the exact point
    boxes.emplace_back(box, t);
  }
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(),
                                [&](const Box& x, const Box& y) { test(x.info(), y.info()); });
}

}  // namespace

void check_intersections(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  const Geometry g(m.vertices);
  std::vector<std::pair<std::size_t, std::size_t>> illegal;  // face indices
  auto test = [&](std::uint32_t i, std::uint32_t j) {
    if (illegal_contact(g, m.triangles[i], m.triangles[j])) illegal.push_back(std::minmax(m.triangles[i].face, m.triangles[j].face));
  };
  if (options.brute_force) {
    for (std::uint32_t i = 0; i < m.triangles.size(); ++i)
      for (std::uint32_t j = i + 1; j < m.triangles.size(); ++j) test(i, j);
  } else {
    for_each_candidate_pair(m, g, test);
  }
  std::sort(illegal.begin(), illegal.end());
  illegal.erase(std::unique(illegal.begin(), illegal.end()), illegal.end());
  Violation v{"face_intersection"};
  for (auto [f1, f2] : illegal) add_witness(v, {{"faces", {f1, f2}}}, options);
  if (v.count) out.push_back(std::move(v));
}

}  // namespace sdg::verify
