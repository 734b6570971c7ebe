// RapidCheck properties: random valid meshes (triangulated spheres, tori,
// bumpy grids, moved by a random rational translation) always certify with the
// right genus; moving one vertex through a neighbouring face (to its centroid,
// pushed slightly past its plane) is always caught, and the indexed search
// reports exactly what the brute-force search reports.
#include "certify.hpp"
#include "test_meshes.hpp"

#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <algorithm>
#include <map>

using namespace sdg::verify;
namespace t = sdg::verify::test;

namespace {

struct Sample {
  sdg::RawMesh mesh;
  long genus;
};

// kind 0: sphere, 1: torus, 2: grid (a disk).
Sample random_valid_mesh() {
  const int kind = *rc::gen::inRange(0, 3);
  Sample s;
  if (kind == 0) {
    s = {t::cube_surface(*rc::gen::inRange<std::size_t>(1, 6), true), 0};
  } else if (kind == 1) {
    s = {t::torus(*rc::gen::inRange<std::size_t>(12, 25), *rc::gen::inRange<std::size_t>(6, 13)), 1};
  } else {
    const auto heights = *rc::gen::container<std::vector<int>>(64, rc::gen::inRange(-3, 4));
    s = {t::grid(7, [&](std::size_t i, std::size_t j) { return ratio(heights[(i * 8 + j) % 64], 20); }), 0};
  }
  const Rational dx = ratio(*rc::gen::inRange(-1000, 1000), 7), dy = ratio(*rc::gen::inRange(-1000, 1000), 3);
  for (auto& p : s.mesh.vertices) p.x += dx, p.y += dy;
  return s;
}

}  // namespace

TEST_CASE("random valid meshes certify") {
  rc::prop("valid meshes are valid, with the right genus", [] {
    const Sample s = random_valid_mesh();
    const Certificate c = certify(s.mesh, &s.mesh.vertices, {});
    RC_ASSERT(c.valid);
    RC_ASSERT(c.topology.components.size() == 1u);
    RC_ASSERT(c.topology.components[0].orientable);
    RC_ASSERT(c.topology.components[0].genus == s.genus);
  });
}

TEST_CASE("moving a vertex through a neighbouring face is caught") {
  rc::prop("the certificate is invalid", [] {
    Sample s = random_valid_mesh();
    auto& m = s.mesh;
    // Interior edges ab with their two faces.
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> faces_of_edge;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
      for (std::size_t k = 0; k < 3; ++k)
        faces_of_edge[std::minmax(m.faces[f][k], m.faces[f][(k + 1) % 3])].push_back(f);
    std::vector<std::pair<std::size_t, std::size_t>> interior;  // (face of the moved vertex, face passed through)
    for (const auto& [edge, faces] : faces_of_edge)
      if (faces.size() == 2) interior.push_back({faces[0], faces[1]}), interior.push_back({faces[1], faces[0]});
    const auto [moving_face, through_face] = *rc::gen::elementOf(interior);
    const auto& g = m.faces[through_face];
    std::size_t v = 0;
    for (std::size_t i : m.faces[moving_face])
      if (std::find(g.begin(), g.end(), i) == g.end()) v = i;
    auto exact = [&](std::size_t i) { return ExactPoint{m.vertices[i].x, m.vertices[i].y, m.vertices[i].z}; };
    const ExactPoint a = exact(g[0]), b = exact(g[1]), c = exact(g[2]);
    const ExactVector n = cross(b - a, c - a);
    const ExactPoint centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    // From v's side of the plane of g to the other side, by t·|n| (t = 0: into the plane).
    const int side = sgn(dot(n, exact(v) - centroid)) >= 0 ? 1 : -1;
    const Rational step = ratio(*rc::gen::inRange(0, 101), 1000);
    const ExactVector offset = (-side * step) * n;
    m.vertices[v] = {centroid.x + offset.x, centroid.y + offset.y, centroid.z + offset.z};
    const Certificate cert = certify(m, &m.vertices, {});
    RC_ASSERT_FALSE(cert.valid);
    RC_ASSERT(find_violation(cert, "dihedral_angle") || find_violation(cert, "face_intersection"));
    RC_CLASSIFY(find_violation(cert, "face_intersection") != nullptr, "intersection");
    RC_CLASSIFY(find_violation(cert, "dihedral_angle") != nullptr, "dihedral");
    RC_CLASSIFY(find_violation(cert, "overlaying_face") != nullptr, "overlay");
    // The box index finds exactly what the all-pairs search finds.
    CheckOptions brute;
    brute.brute_force = true;
    nlohmann::json indexed_json = to_json(cert), brute_json = to_json(certify(m, &m.vertices, brute));
    indexed_json.erase("search"), brute_json.erase("search");
    RC_ASSERT(indexed_json == brute_json);
  });
}
