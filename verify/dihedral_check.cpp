// Rule 12 bound: at every interior edge uw (exactly two faces uwa, uwb) the
// interior dihedral angle, i.e. the angle between (w−u)×(a−u) and (w−u)×(b−u)
// (folded shut: 0°, flat: 180°), must not be below facepair_anglemin. Exact
// (angle_threshold.hpp); the smallest angle is found by exact comparisons.
#include "angle_threshold.hpp"
#include "checks.hpp"

namespace sdg::verify {
namespace {

std::size_t third_corner(const Triangle& t, const Edge& e) {
  for (std::size_t v : t.v)
    if (v != e.a && v != e.b) return v;
  return t.v[0];  // unreachable for non-degenerate triangles
}

}  // namespace

std::optional<nlohmann::json> check_dihedral_angles(const TriangleMesh& m, const CheckOptions& options,
                                                    std::vector<Violation>& out) {
  const AngleThreshold threshold(options.bounds.facepair_anglemin);
  Violation v{"dihedral_angle"};
  std::optional<std::pair<Vector3, Vector3>> smallest;
  const Edge* smallest_edge = nullptr;
  for (const Edge& e : m.edges) {
    if (e.count != 2) continue;
    const Triangle& t1 = m.triangles[m.edge_triangles[e.first]];
    const Triangle& t2 = m.triangles[m.edge_triangles[e.first + 1]];
    const Point3& u = m.point(e.a);
    const Vector3 axis = m.point(e.b) - u;
    const Vector3 n1 = cross(axis, m.point(third_corner(t1, e)) - u);
    const Vector3 n2 = cross(axis, m.point(third_corner(t2, e)) - u);
    if (threshold.compare(n1, n2) < 0)
      add_witness(v, {{"edge", {e.a, e.b}}, {"faces", {t1.face, t2.face}},
                      {"degrees_approx", approximate_degrees(n1, n2)}}, options);
    if (!smallest || compare_angles(n1, n2, smallest->first, smallest->second) < 0) {
      smallest = {{n1, n2}};
      smallest_edge = &e;
    }
  }
  if (v.count) out.push_back(std::move(v));
  if (!smallest) return std::nullopt;
  const Triangle& t1 = m.triangles[m.edge_triangles[smallest_edge->first]];
  const Triangle& t2 = m.triangles[m.edge_triangles[smallest_edge->first + 1]];
  return nlohmann::json{{"edge", {smallest_edge->a, smallest_edge->b}},
                        {"faces", {t1.face, t2.face}},
                        {"degrees_approx", approximate_degrees(smallest->first, smallest->second)}};
}

}  // namespace sdg::verify
