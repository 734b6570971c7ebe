// Rule 12 bound: at every interior edge uw (exactly two faces uwa, uwb) the
// interior dihedral angle, i.e. the angle between (w−u)×(a−u) and (w−u)×(b−u)
// (folded shut: 0°, flat: 180°), must not be below facepair_anglemin. Exact
// (angle_threshold.hpp), with interval filters in front; the smallest angle is
// found by exact comparisons (ties keep the first edge in (a, b) order).
#include "angle_threshold.hpp"
#include "checks.hpp"

namespace sdg::verify {
namespace {

std::size_t third_corner(const Triangle& t, const Edge& e) {
  for (std::size_t v : t.v)
    if (v != e.a && v != e.b) return v;
  return t.v[0];  // unreachable for non-degenerate triangles
}

// The two face normals at an interior edge, exact or enclosed.
struct EdgeNormals {
  const TriangleMesh& m;
  const Edge& e;
  std::size_t a() const { return third_corner(m.triangles[m.edge_triangles[e.first]], e); }
  std::size_t b() const { return third_corner(m.triangles[m.edge_triangles[e.first + 1]], e); }
  std::pair<ExactVector, ExactVector> exact() const {
    const ExactPoint& u = m.point(e.a);
    const ExactVector axis = m.point(e.b) - u;
    return {cross(axis, m.point(a()) - u), cross(axis, m.point(b()) - u)};
  }
  std::pair<IntervalVector3, IntervalVector3> enclosed() const {
    const IntervalVector3& u = m.enclosure(e.a);
    const IntervalVector3 axis = m.enclosure(e.b) - u;
    return {cross(axis, m.enclosure(a()) - u), cross(axis, m.enclosure(b()) - u)};
  }
  nlohmann::json witness() const {
    const auto [n1, n2] = exact();
    return {{"edge", {e.a, e.b}},
            {"faces", {m.triangles[m.edge_triangles[e.first]].face, m.triangles[m.edge_triangles[e.first + 1]].face}},
            {"degrees_approx", approximate_degrees(n1, n2)}};
  }
};

// sign(angle at x − angle at y), exact.
int compare_dihedral(const EdgeNormals& x, const EdgeNormals& y) {
  const auto [x1, x2] = x.enclosed();
  const auto [y1, y2] = y.enclosed();
  if (const std::optional<int> s = compare_angles(x1, x2, y1, y2)) return *s;
  const auto [ex1, ex2] = x.exact();
  const auto [ey1, ey2] = y.exact();
  return compare_angles(ex1, ex2, ey1, ey2);
}

}  // namespace

std::optional<nlohmann::json> check_dihedral_angles(const TriangleMesh& m, const CheckOptions& options,
                                                    std::vector<Violation>& out) {
  const AngleThreshold threshold(options.bounds.facepair_anglemin);
  Violation v{"dihedral_angle"};
  std::optional<EdgeNormals> smallest;
  for (const Edge& e : m.edges) {
    if (e.count != 2) continue;
    const EdgeNormals normals{m, e};
    const auto [i1, i2] = normals.enclosed();
    std::optional<int> verdict = threshold.compare(i1, i2);
    if (!verdict) {
      const auto [n1, n2] = normals.exact();
      verdict = threshold.compare(n1, n2);
    }
    if (*verdict < 0) add_witness(v, normals.witness(), options);
    if (!smallest || compare_dihedral(normals, *smallest) < 0) smallest.emplace(normals);
  }
  if (v.count) out.push_back(std::move(v));
  if (!smallest) return std::nullopt;
  return smallest->witness();
}

}  // namespace sdg::verify
