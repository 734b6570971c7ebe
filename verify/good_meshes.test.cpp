// Good meshes certify, with the right topology: Möbius strip (non-orientable,
// valid), torus (genus 1), cube with split faces (genus 0), octahedron, a
// disk-like grid; and files read through certify_files get their SHA-256.
#include "certify.hpp"
#include "test_meshes.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace sdg::verify;
namespace t = sdg::verify::test;

namespace {

Certificate valid_certificate(const sdg::RawMesh& mesh) {
  CheckOptions options;
  const Certificate c = certify(mesh, &mesh.vertices, options);
  INFO(to_json(c).dump(2));
  CHECK(c.valid);
  CHECK(c.violations.empty());
  CHECK(c.interpolation.used_points == c.interpolation.input_points);
  REQUIRE(c.topology.components.size() == 1);
  return c;
}

}  // namespace

TEST_CASE("a Möbius strip is valid and non-orientable") {
  const auto c = valid_certificate(t::moebius(12));
  const auto& m = c.topology.components[0];
  CHECK_FALSE(m.orientable);
  CHECK_FALSE(m.oriented);
  CHECK(m.manifold);
  CHECK(m.boundary_loops == 1);
  CHECK(m.euler_characteristic == 0);
  CHECK_FALSE(m.genus.has_value());
}

TEST_CASE("a torus is valid, closed, orientable, genus 1") {
  const auto c = valid_certificate(t::torus(24, 12));
  const auto& m = c.topology.components[0];
  CHECK(m.closed);
  CHECK(m.orientable);
  CHECK(m.oriented);
  CHECK(m.euler_characteristic == 0);
  CHECK(m.genus == 1);
  CHECK(c.smallest_dihedral.has_value());
}

TEST_CASE("a cube with its faces split is valid, genus 0") {
  const auto c = valid_certificate(t::cube_surface(3, false));
  const auto& m = c.topology.components[0];
  CHECK(m.faces == 6 * 9 * 2);
  CHECK(m.closed);
  CHECK(m.oriented);
  CHECK(m.euler_characteristic == 2);
  CHECK(m.genus == 0);
  CHECK(c.smallest_dihedral->at("degrees_approx").get<double>() == Approx(90.0));
}

TEST_CASE("a triangulated sphere and an octahedron are valid, genus 0") {
  CHECK(valid_certificate(t::cube_surface(6, true)).topology.components[0].genus == 0);
  const auto octahedron = t::off("OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                                 "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n");
  const auto c = valid_certificate(octahedron);
  CHECK(c.topology.components[0].genus == 0);
  CHECK(c.topology.components[0].oriented);
}

TEST_CASE("a bumpy grid is a valid disk with one boundary loop") {
  const auto c = valid_certificate(t::grid(5, [](std::size_t i, std::size_t j) {
    return ratio(static_cast<long>((i * 7 + j * 3) % 5), 20);
  }));
  const auto& m = c.topology.components[0];
  CHECK(m.boundary_loops == 1);
  CHECK(m.euler_characteristic == 1);
  CHECK(m.genus == 0);
  CHECK_FALSE(m.closed);
}

TEST_CASE("two disjoint tori: two components, total Euler characteristic 0") {
  auto a = t::torus(16, 8), b = t::torus(16, 8);
  for (auto& p : b.vertices) p.z += 10;
  const std::size_t offset = a.vertices.size();
  for (auto& p : b.vertices) a.vertices.push_back(p);
  for (auto f : b.faces) {
    for (auto& i : f) i += offset;
    a.faces.push_back(f);
  }
  const auto c = certify(a, nullptr, {});
  CHECK(c.valid);
  CHECK(c.topology.components.size() == 2);
  CHECK(c.topology.euler_characteristic == 0);
  CHECK_FALSE(c.interpolation.checked);
}

TEST_CASE("certify_files reads the files, hashes them, and refuses unreadable input") {
  const std::string dir = std::filesystem::temp_directory_path().string();
  const std::string mesh_path = dir + "/sdg_verify_test_octahedron.off", points_path = dir + "/sdg_verify_test_points.xyz";
  std::ofstream(mesh_path) << "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
                              "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
  std::ofstream(points_path) << "1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n";
  const Certificate c = certify_files(mesh_path, points_path, {});
  CHECK(c.valid);
  CHECK(c.mesh_sha256.size() == 64);
  CHECK(c.input_sha256 == sha256_hex("1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"));
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const auto json = to_json(c);
  for (const char* key : {"valid", "violations", "topology", "interpolation", "input_sha256", "mesh_sha256", "bounds"})
    CHECK(json.contains(key));
  CHECK(json["bounds"]["facepair_anglemin"] == "60");
  CHECK_THROWS_AS(certify_files(dir + "/sdg-verify-does-not-exist.off", std::nullopt, {}), sdg::InputError);
  std::filesystem::remove(mesh_path);
  std::filesystem::remove(points_path);
}

TEST_CASE("bounds are parsed exactly and refused when unknown or out of range") {
  Bounds b;
  set_bound(b, "thin_triangle_anglemin=12.5");
  CHECK(b.thin_triangle_anglemin == ratio(25, 2));
  CHECK_THROWS_AS(set_bound(b, "nonsense=1"), std::invalid_argument);
  CHECK_THROWS_AS(set_bound(b, "facepair_anglemin=200"), std::invalid_argument);
  CHECK_THROWS_AS(set_bound(b, "facepair_anglemin"), std::invalid_argument);
  CHECK_THROWS_AS(set_bound(b, "facepair_anglemin=abc"), std::invalid_argument);
}

TEST_CASE("the octahedron read from ascii and binary PLY certifies the same") {
  const float xyz[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const std::int32_t faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  const std::string header_tail =
      "element vertex 6\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 8\nproperty list uchar int vertex_indices\nend_header\n";
  std::string ascii = "ply\nformat ascii 1.0\n" + header_tail;
  std::string binary = "ply\nformat binary_little_endian 1.0\n" + header_tail;
  for (const auto& p : xyz) {
    ascii += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    binary.append(reinterpret_cast<const char*>(p), sizeof p);  // x86: little endian
  }
  for (const auto& f : faces) {
    ascii += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    binary += static_cast<char>(3);
    binary.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  const Certificate a = certify(sdg::read_ply("a.ply", ascii), nullptr, {});
  const Certificate b = certify(sdg::read_ply("b.ply", binary), nullptr, {});
  CHECK(a.valid);
  CHECK(to_json(a) == to_json(b));
  REQUIRE(b.topology.components.size() == 1);
  CHECK(b.topology.components[0].genus == 0);
}
