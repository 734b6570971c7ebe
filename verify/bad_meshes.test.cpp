// Hand-made bad meshes, one per check: each is reported by exactly the planted
// violation with the right witness, in both the indexed and the brute mode.
#include "certify.hpp"
#include "test_meshes.hpp"

#include <catch2/catch.hpp>

using namespace sdg::verify;
using sdg::verify::test::off;
using nlohmann::json;

namespace {

Certificate check(const sdg::RawMesh& mesh, const std::vector<sdg::Point3>* points = nullptr,
                  CheckOptions options = {}) {
  options.brute_force = false;
  const Certificate indexed = certify(mesh, points, options);
  options.brute_force = true;
  const Certificate brute = certify(mesh, points, options);
  json a = to_json(indexed), b = to_json(brute);
  a.erase("search"), b.erase("search");
  CHECK(a == b);
  return indexed;
}

// The certificate's only violation is `check` with exactly these witnesses.
void require_only(const Certificate& c, const std::string& check, const std::vector<json>& witnesses) {
  INFO(to_json(c).dump(2));
  CHECK_FALSE(c.valid);
  REQUIRE(c.violations.size() == 1);
  CHECK(c.violations[0].check == check);
  CHECK(c.violations[0].count == witnesses.size());
  CHECK(c.violations[0].witnesses == witnesses);
}

}  // namespace

TEST_CASE("two crossing triangles: Rule 10 names the pair") {
  const auto c = check(off("OFF\n6 2 0\n0 0 0\n2 0 0\n1 2 0\n1 1 -1\n1 1 1\n1 3 0\n3 0 1 2\n3 3 4 5\n"));
  require_only(c, "face_intersection", {{{"faces", {0, 1}}}});
  CHECK(c.topology.components.size() == 2);
}

TEST_CASE("a T-junction through a face: a corner inside another face") {
  const auto c = check(off("OFF\n6 2 0\n0 0 0\n4 0 0\n0 4 0\n1 1 0\n2 1 2\n1 2 2\n3 0 1 2\n3 3 4 5\n"));
  require_only(c, "face_intersection", {{{"faces", {0, 1}}}});
}

TEST_CASE("a T-junction on an edge: a vertex inside another face's edge") {
  // face 0 = (0,1,2) above the x axis; faces 1, 2 below it use the midpoint 3 of edge 0-1.
  // Vertices 0 and 1 are also bow-ties: face 0 meets the others there without a shared edge.
  const auto c = check(off("OFF\n5 3 0\n0 0 0\n2 0 0\n1 1 0\n1 0 0\n1 -1 0\n3 0 1 2\n3 0 4 3\n3 3 4 1\n"));
  INFO(to_json(c).dump(2));
  REQUIRE(c.violations.size() == 2);
  CHECK(c.violations[0].check == "non_manifold_vertex");
  CHECK(c.violations[0].witnesses == std::vector<json>{{{"vertex", 0}, {"fans", 2}}, {{"vertex", 1}, {"fans", 2}}});
  CHECK(c.violations[1].check == "face_intersection");
  CHECK(c.violations[1].witnesses == std::vector<json>{{{"faces", {0, 1}}}, {{"faces", {0, 2}}}});
}

TEST_CASE("a fin: three faces on one edge is a Rule 9 edge, not a vertex") {
  const auto c = check(off("OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -0.5 0.866\n0.5 -0.5 -0.866\n"
                           "3 0 1 2\n3 1 0 3\n3 0 1 4\n"));
  require_only(c, "edge_multiple_faces", {{{"edge", {0, 1}}, {"faces", {0, 1, 2}}}});
  REQUIRE(c.topology.components.size() == 1);
  CHECK_FALSE(c.topology.components[0].manifold);
  CHECK_FALSE(c.topology.components[0].genus.has_value());
}

TEST_CASE("a bow-tie: two faces sharing only a vertex is a non-manifold vertex") {
  const auto c = check(off("OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n"));
  require_only(c, "non_manifold_vertex", {{{"vertex", 0}, {"fans", 2}}});
  REQUIRE(c.topology.components.size() == 2);  // faces are joined by edges only
  CHECK_FALSE(c.topology.components[0].manifold);
  CHECK_FALSE(c.topology.components[1].manifold);
}

TEST_CASE("a fold-over at 10 degrees violates Rule 12, the bound is exact") {
  // dihedral angle at edge 0-1: atan(0.173648178 / 0.984807753) = 10.0000000189...°
  const auto mesh = off("OFF\n4 2 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 0.984807753 0.173648178\n3 0 1 2\n3 1 0 3\n");
  const auto c = check(mesh);
  INFO(to_json(c).dump(2));
  require_only(c, "dihedral_angle", {c.violations.at(0).witnesses.at(0)});
  CHECK(c.violations[0].witnesses[0]["edge"] == json({0, 1}));
  CHECK(c.violations[0].witnesses[0]["faces"] == json({0, 1}));
  CHECK(c.violations[0].witnesses[0]["degrees_approx"].get<double>() == Approx(10.0));
  CHECK(c.smallest_dihedral->at("edge") == json({0, 1}));
  CheckOptions at_10;
  set_bound(at_10.bounds, "facepair_anglemin=10");
  CHECK(check(mesh, nullptr, at_10).valid);
  CheckOptions just_above;
  set_bound(just_above.bounds, "facepair_anglemin=10.0000001");
  CHECK(find_violation(check(mesh, nullptr, just_above), "dihedral_angle"));
}

TEST_CASE("two coplanar faces folded onto each other overlap (Rule 10) at a 0 degree dihedral (Rule 12)") {
  const auto c = check(off("OFF\n4 2 0\n0 0 0\n2 0 0\n1 2 0\n1 1 0\n3 0 1 2\n3 1 0 3\n"));
  INFO(to_json(c).dump(2));
  REQUIRE(c.violations.size() == 2);
  CHECK(c.violations[0].check == "face_intersection");
  CHECK(c.violations[0].witnesses == std::vector<json>{{{"faces", {0, 1}}}});
  CHECK(c.violations[1].check == "dihedral_angle");
  CHECK(c.violations[1].witnesses[0]["degrees_approx"].get<double>() == 0.0);
}

TEST_CASE("a thin triangle: an angle below 10 degrees") {
  // angle at vertex 0: atan(0.17 / 1) = 9.65°; the other face's angles are ≥ 10°. Vertex 3
  // (unreferenced) sees the short edge 1-2 at 19.3°, so the thin face is not forced.
  const auto c = check(off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 0.17 0\n1.5 0.085 0\n3 0 1 2\n"));
  require_only(c, "thin_triangle", {c.violations.at(0).witnesses.at(0)});
  CHECK(c.violations[0].witnesses[0]["face"] == 0);
  CHECK(c.violations[0].witnesses[0]["vertex"] == 0);
  CHECK(check(off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 0.18 0\n1.5 0.09 0\n3 0 1 2\n")).valid);  // 10.2°
}

TEST_CASE("structure: repeated index, collinear corners, duplicate face, polygon") {
  const auto c = check(off("OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n1 1 1\n"
                           "3 0 1 2\n3 0 0 1\n3 0 1 3\n3 2 1 0\n4 0 1 4 2\n"));
  INFO(to_json(c).dump(2));
  REQUIRE(c.violations.size() == 3);
  CHECK(c.violations[0].check == "non_triangle_face");
  CHECK(c.violations[0].witnesses == std::vector<json>{{{"face", 4}, {"corners", 4}}});
  CHECK(c.violations[1].check == "degenerate_face");
  CHECK(c.violations[1].witnesses == std::vector<json>{{{"face", 1}, {"reason", "repeated_index"}},
                                                       {{"face", 2}, {"reason", "collinear_corners"}}});
  CHECK(c.violations[2].check == "duplicate_face");
  CHECK(c.violations[2].witnesses == std::vector<json>{{{"faces", {0, 3}}}});
}

TEST_CASE("structure: an index out of range (a mesh built in memory, the readers refuse it)") {
  sdg::RawMesh mesh = off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  mesh.faces.push_back({0, 1, 7});
  require_only(check(mesh), "index_out_of_range", {{{"face", 1}}});
  CHECK_THROWS_AS(off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), sdg::InputError);
}

TEST_CASE("coincident vertices under different indices") {
  // Two faces glued along an edge whose end points are duplicated: also not joined.
  const auto c = check(off("OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 0\n1 0 0\n0 -1 0\n3 0 1 2\n3 4 3 5\n"));
  INFO(to_json(c).dump(2));
  REQUIRE(find_violation(c, "coincident_vertices"));
  CHECK(find_violation(c, "coincident_vertices")->witnesses == std::vector<json>{{{"vertices", {0, 3}}}, {{"vertices", {1, 4}}}});
}

TEST_CASE("interpolation: a missing input point and an extra vertex") {
  const auto mesh = off("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 3\n3 0 3 2\n");
  std::vector<sdg::Point3> points = {mesh.vertices[0], mesh.vertices[1], mesh.vertices[2], mesh.vertices[3]};
  CHECK(check(mesh, &points).valid);
  points.push_back(mesh.vertices[2]);  // an exact duplicate of an input point is no new point
  auto c = check(mesh, &points);
  CHECK(c.valid);
  CHECK(c.interpolation.input_points == 4);
  CHECK(c.interpolation.input_points_read == 5);
  points.push_back({10, 10, 10});   // input point 5: missing from the mesh
  points.erase(points.begin() + 1); // vertex 1 (1,0,0) is no input point any more
  c = check(mesh, &points);
  INFO(to_json(c).dump(2));
  REQUIRE(c.violations.size() == 2);
  CHECK(c.violations[0].check == "interpolation_missing_point");
  CHECK(c.violations[0].witnesses == std::vector<json>{{{"point", 4}}});
  CHECK(c.violations[1].check == "interpolation_extra_vertex");
  CHECK(c.violations[1].witnesses == std::vector<json>{{{"vertex", 1}}});
  CHECK(c.interpolation.used_points == 3);
  CHECK(c.interpolation.extra_vertices == 1);
}

TEST_CASE("Rule 11: a face that overlays an input point close above it") {
  const auto mesh = off("OFF\n3 1 0\n0 0 0\n4 0 0\n0 4 0\n3 0 1 2\n");
  std::vector<sdg::Point3> points = mesh.vertices;
  points.push_back({1, 1, ratio(1, 2)});  // 1/2 above, 1 from the two legs: atan(1/2) = 26.6° < 45°
  auto c = check(mesh, &points);
  INFO(to_json(c).dump(2));
  REQUIRE(find_violation(c, "overlaying_face"));
  CHECK(find_violation(c, "overlaying_face")->witnesses == std::vector<json>{{{"face", 0}, {"point", 3}}});
  points.back() = {1, 1, 2};  // atan(2) = 63.4° at the legs, more at the hypotenuse
  CHECK_FALSE(find_violation(check(mesh, &points), "overlaying_face"));
  points.back() = {5, 5, 0};  // in the plane but beside the face
  CHECK_FALSE(find_violation(check(mesh, &points), "overlaying_face"));
}

TEST_CASE("a file without faces is an empty mesh, not a valid surface") {
  require_only(check(off("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")), "empty_mesh", {{{"faces", 0}}});
}
