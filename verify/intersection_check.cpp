// Rule 10 (paper: triangles may not intersect each other): two faces may meet
// only in what they share by index, S = the shared vertex, the shared edge or
// nothing. The checker's method (not the pipeline's case split): two closed
// triangles s, t meet outside S exactly when an edge of one meets the other
// outside S (proof in docs/spec/certificate.md). So each of the six edges e is
// tested against the other triangle:
//  - e is the shared edge: e ∩ t = S, nothing to test;
//  - e has one shared end v: does e leave v into the other triangle
//    (leaves_corner_into_triangle)?
//  - e has no shared end (then e misses S): does e meet the other triangle at
//    all (segment_meets_triangle)?
// Predicates: the checker's own orientation determinants (orientation.hpp),
// exact. Candidates: CGAL box_self_intersection_d on closed double boxes
// enclosing the exact coordinates, so no touching pair is missed.
#include "checks.hpp"
#include "segment_triangle.hpp"

#include <CGAL/box_intersection_d.h>

#include <algorithm>

namespace sdg::verify {
namespace {

bool shares(const Triangle& t, std::size_t v) { return std::find(t.v.begin(), t.v.end(), v) != t.v.end(); }

// The corners of t other than v (t has v as a corner).
std::pair<std::size_t, std::size_t> other_corners(const Triangle& t, std::size_t v) {
  const std::size_t k = static_cast<std::size_t>(std::find(t.v.begin(), t.v.end(), v) - t.v.begin());
  return {t.v[(k + 1) % 3], t.v[(k + 2) % 3]};
}

// Does an edge of s meet t outside the part they share?
bool edge_meets_outside_shared(const Orientation& o, const Triangle& s, const Triangle& t) {
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t p = s.v[k], q = s.v[(k + 1) % 3];
    const bool p_shared = shares(t, p), q_shared = shares(t, q);
    if (p_shared && q_shared) continue;
    if (p_shared || q_shared) {
      const std::size_t v = p_shared ? p : q, w = p_shared ? q : p;
      const auto [a, b] = other_corners(t, v);
      if (leaves_corner_into_triangle(o, v, w, a, b)) return true;
    } else if (segment_meets_triangle(o, p, q, t.v[0], t.v[1], t.v[2])) {
      return true;
    }
  }
  return false;
}

// Is the contact of triangles s and t more than their shared vertices/edge?
bool illegal_contact(const Orientation& o, const Triangle& s, const Triangle& t) {
  return edge_meets_outside_shared(o, s, t) || edge_meets_outside_shared(o, t, s);
}

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

// Calls test(i, j) for every pair of triangles whose boxes meet.
template <class Test>
void for_each_candidate_pair(const TriangleMesh& m, Test test) {
  std::vector<Box> boxes;
  boxes.reserve(m.triangles.size());
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    CGAL::Bbox_3 box;
    for (std::size_t v : m.triangles[t].v) {
      const IntervalVector3& e = m.enclosure(v);  // encloses the exact point
      box += CGAL::Bbox_3(e.x.inf(), e.y.inf(), e.z.inf(), e.x.sup(), e.y.sup(), e.z.sup());
    }
    boxes.emplace_back(box, t);
  }
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(),
                                [&](const Box& x, const Box& y) { test(x.info(), y.info()); });
}

}  // namespace

void check_intersections(const TriangleMesh& m, const CheckOptions& options, std::vector<Violation>& out) {
  std::vector<std::pair<std::size_t, std::size_t>> illegal;  // face indices
  {
    const Orientation o(m.vertices);
    CGAL::Protect_FPU_rounding<true> upward;  // the orientation filter's contract
    auto test = [&](std::uint32_t i, std::uint32_t j) {
      if (illegal_contact(o, m.triangles[i], m.triangles[j]))
        illegal.push_back(std::minmax(m.triangles[i].face, m.triangles[j].face));
    };
    if (options.brute_force) {
      for (std::uint32_t i = 0; i < m.triangles.size(); ++i)
        for (std::uint32_t j = i + 1; j < m.triangles.size(); ++j) test(i, j);
    } else {
      for_each_candidate_pair(m, test);
    }
  }
  std::sort(illegal.begin(), illegal.end());
  illegal.erase(std::unique(illegal.begin(), illegal.end()), illegal.end());
  Violation v{"face_intersection"};
  for (auto [f1, f2] : illegal) add_witness(v, {{"faces", {f1, f2}}}, options);
  if (v.count) out.push_back(std::move(v));
}

}  // namespace sdg::verify
