// See segment_triangle.hpp. Only signs of orientation determinants decide.
//  - Segment pq against the plane of abc: both end points strictly on one side:
//    no contact. Not both in the plane: the segment meets the plane in one
//    point, which lies in the closed triangle exactly when the signs of
//    orient3(p, q, a, b), orient3(p, q, b, c), orient3(p, q, c, a) are not of
//    both strict signs (the line pq passes through or along the triangle).
//  - Both end points in the plane: projected along an axis on which the
//    triangle keeps its area (the projection is then one to one on the plane),
//    the segment meets the triangle when an end point lies in it or the segment
//    meets one of its sides (closed 2-D segment tests).
//  - Leaving a corner: q − v lies in the plane of vab and in the closed cone of
//    a − v and b − v, i.e. (a − v) × (q − v) and (q − v) × (b − v) do not point
//    against (a − v) × (b − v).
#include "segment_triangle.hpp"

namespace sdg::verify {
namespace {

// An axis along which the triangle abc projects with non-zero area, and the sign of that area.
std::pair<int, int> projection_axis(const Orientation& o, std::size_t a, std::size_t b, std::size_t c) {
  for (int k = 0; k < 3; ++k)
    if (const int s = o.orient2(k, a, b, c)) return {k, s};
  return {2, 0};  // unreachable for the non-degenerate triangles of the mesh
}

// For x collinear with pq in the projection along k: does x lie on the closed segment pq?
bool between(const Orientation& o, int k, std::size_t x, std::size_t p, std::size_t q) {
  for (int c : {(k + 1) % 3, (k + 2) % 3}) {
    const int xp = o.compare_coordinate(c, x, p), xq = o.compare_coordinate(c, x, q);
    if (xp * xq > 0) return false;  // beyond both end points in this coordinate
  }
  return true;
}

// Closed segments pq and xy, projected along k, meet.
bool segments_meet(const Orientation& o, int k, std::size_t p, std::size_t q, std::size_t x, std::size_t y) {
  const int d1 = o.orient2(k, p, q, x), d2 = o.orient2(k, p, q, y);
  if (d1 * d2 > 0) return false;
  const int d3 = o.orient2(k, x, y, p), d4 = o.orient2(k, x, y, q);
  if (d3 * d4 > 0) return false;
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && between(o, k, x, p, q)) || (d2 == 0 && between(o, k, y, p, q)) ||
         (d3 == 0 && between(o, k, p, x, y)) || (d4 == 0 && between(o, k, q, x, y));
}

bool coplanar_segment_meets_triangle(const Orientation& o, std::size_t p, std::size_t q, std::size_t a,
                                     std::size_t b, std::size_t c) {
  const auto [k, s] = projection_axis(o, a, b, c);
  auto inside = [&](std::size_t x) {
    return o.orient2(k, a, b, x) * s >= 0 && o.orient2(k, b, c, x) * s >= 0 && o.orient2(k, c, a, x) * s >= 0;
  };
  return inside(p) || inside(q) || segments_meet(o, k, p, q, a, b) || segments_meet(o, k, p, q, b, c) ||
         segments_meet(o, k, p, q, c, a);
}

}  // namespace

bool segment_meets_triangle(const Orientation& o, std::size_t p, std::size_t q, std::size_t a, std::size_t b,
                            std::size_t c) {
  const int op = o.orient3(a, b, c, p), oq = o.orient3(a, b, c, q);
  if (op * oq > 0) return false;
  if (op == 0 && oq == 0) return coplanar_segment_meets_triangle(o, p, q, a, b, c);
  const int s[3] = {o.orient3(p, q, a, b), o.orient3(p, q, b, c), o.orient3(p, q, c, a)};
  const bool positive = s[0] > 0 || s[1] > 0 || s[2] > 0, negative = s[0] < 0 || s[1] < 0 || s[2] < 0;
  return !(positive && negative);
}

bool leaves_corner_into_triangle(const Orientation& o, std::size_t v, std::size_t q, std::size_t a, std::size_t b) {
  if (o.orient3(v, a, b, q) != 0) return false;
  const auto [k, s] = projection_axis(o, v, a, b);
  return o.orient2(k, v, a, q) * s >= 0 && o.orient2(k, v, q, b) * s >= 0;
}

}  // namespace sdg::verify
