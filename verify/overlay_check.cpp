// Rule 11 (paper: a triangle is not inserted when it overlays the data: a
// point p lying just above triangle abc makes the triangle abp nearly folded
// onto abc at ab). Checker's reading, given the input points: face abc
// overlays input point p (p not at a corner) when p projects orthogonally into
// the closed triangle and, at some edge xy, the interior dihedral angle between
// abc and xyp is below overlay_anglemin (a point in the face itself: 0°).
// Exact rationals behind an interval filter; candidates by CGAL box_intersection_d: such a p lies within
// L·tan(overlay_anglemin) of the face (L its longest edge), so the face's box
// is enlarged by a generous upper bound of that distance.
#include "angle_threshold.hpp"
#include "checks.hpp"

#include <CGAL/Bbox_3.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sdg::verify {
namespace {

// Interval filter: true when p certainly projects outside the triangle.
// Runs under the rounding guard of check_overlaying_faces.
bool certainly_beside(const std::vector<UnprotectedIntervalVector3>& vertex, const Triangle& t,
                      const UnprotectedIntervalVector3& p) {
  const UnprotectedIntervalVector3 &a = vertex[t.v[0]], &b = vertex[t.v[1]], &c = vertex[t.v[2]];
  const UnprotectedIntervalVector3 n = cross(b - a, c - a);
  const UnprotectedIntervalVector3* corner[3] = {&a, &b, &c};
  for (std::size_t k = 0; k < 3; ++k) {
    const UnprotectedIntervalVector3 &x = *corner[k], &y = *corner[(k + 1) % 3];
    if (certain_sign(dot(n, cross(y - x, p - x))) == -1) return true;
  }
  return false;
}

// Exact; call with the default rounding mode.
bool face_overlays_point(const TriangleMesh& m, const Triangle& t, const ExactPoint& p, const AngleThreshold& threshold) {
  const ExactPoint *corner[3] = {&m.point(t.v[0]), &m.point(t.v[1]), &m.point(t.v[2])};
  for (const ExactPoint* c : corner)
    if (*c == p) return false;
  const ExactVector n = cross(*corner[1] - *corner[0], *corner[2] - *corner[0]);
  ExactVector side_normal[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const ExactPoint &x = *corner[k], &y = *corner[(k + 1) % 3];
    side_normal[k] = cross(y - x, p - x);  // normal of the triangle xyp
    if (sgn(dot(n, side_normal[k])) < 0) return false;  // projection outside, beyond edge xy
  }
  for (const ExactVector& s : side_normal)
    if (is_zero(s) || threshold.compare(n, s) < 0) return true;
  return false;
}

CGAL::Bbox_3 enclosing_box(const ExactPoint& p) {
  const auto x = CGAL::to_interval(p.x), y = CGAL::to_interval(p.y), z = CGAL::to_interval(p.z);
  return {x.first, y.first, z.first, x.second, y.second, z.second};
}

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

}  // namespace

void check_overlaying_faces(const TriangleMesh& m, const std::vector<ExactPoint>& points, const CheckOptions& options,
                            std::vector<Violation>& out) {
  const AngleThreshold threshold(options.bounds.overlay_anglemin);
  std::vector<std::pair<std::size_t, std::size_t>> found;  // (face, input point)
  // One index per distinct input position (the smallest).
  std::vector<std::size_t> distinct(points.size());
  std::iota(distinct.begin(), distinct.end(), 0);
  std::stable_sort(distinct.begin(), distinct.end(),
                   [&](std::size_t i, std::size_t j) { return lexicographically_less(points[i], points[j]); });
  distinct.erase(std::unique(distinct.begin(), distinct.end(),
                             [&](std::size_t i, std::size_t j) { return points[i] == points[j]; }),
                 distinct.end());
  std::vector<UnprotectedIntervalVector3> point_enclosures(points.size()), vertex_enclosures;
  for (std::size_t p : distinct) point_enclosures[p] = unprotected(enclose(points[p]));
  for (const IntervalVector3& v : m.enclosures) vertex_enclosures.push_back(unprotected(v));
  // Called only under an upward rounding guard (the unprotected filter needs it).
  auto test = [&](std::uint32_t t, std::size_t p) {
    if (certainly_beside(vertex_enclosures, m.triangles[t], point_enclosures[p])) return;
    CGAL::Protect_FPU_rounding<true> nearest(CGAL_FE_TONEAREST);  // exact code runs in the default mode
    if (face_overlays_point(m, m.triangles[t], points[p], threshold)) found.push_back({m.triangles[t].face, p});
  };
  if (threshold.degrees() == 0) {
    // nothing is below 0°
  } else if (options.brute_force) {
    CGAL::Protect_FPU_rounding<true> upward;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
      for (std::size_t p : distinct) test(t, p);
  } else {
    // tan θ rounded up generously; θ ≥ 90° (tan unbounded) takes every point.
    const double degrees = threshold.degrees().get_d();
    const double tan_up = degrees >= 89.999 ? std::numeric_limits<double>::infinity()
                                            : std::tan(degrees * M_PI / 180.0) * (1 + 1e-6) + 1e-12;
    std::vector<Box> faces, point_boxes;
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
      CGAL::Bbox_3 box;
      for (std::size_t v : m.triangles[t].v) box += enclosing_box(m.point(v));
      double longest = 0;  // an upper bound of the longest squared edge length
      for (std::size_t k = 0; k < 3; ++k) {
        const IntervalVector3 e = m.enclosure(m.triangles[t].v[(k + 1) % 3]) - m.enclosure(m.triangles[t].v[k]);
        longest = std::max(longest, dot(e, e).sup());
      }
      const double r = std::isinf(tan_up) ? std::numeric_limits<double>::max() / 4
                                          : std::sqrt(longest) * (1 + 1e-6) * tan_up;
      faces.emplace_back(CGAL::Bbox_3(box.xmin() - r, box.ymin() - r, box.zmin() - r, box.xmax() + r,
                                      box.ymax() + r, box.zmax() + r),
                         t);
    }
    for (std::size_t p : distinct) point_boxes.emplace_back(enclosing_box(points[p]), static_cast<std::uint32_t>(p));
    CGAL::Protect_FPU_rounding<true> upward;
    CGAL::box_intersection_d(faces.begin(), faces.end(), point_boxes.begin(), point_boxes.end(),
                             [&](const Box& f, const Box& p) { test(f.info(), p.info()); });
  }
  std::sort(found.begin(), found.end());
  Violation v{"overlaying_face"};
  for (auto [f, p] : found) add_witness(v, {{"face", f}, {"point", p}}, options);
  if (v.count) out.push_back(std::move(v));
}

}  // namespace sdg::verify
