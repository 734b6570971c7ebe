#include "sdg/io/writers.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>

using namespace sdg;

namespace {

PointSet sample_points() {
  // Input order differs from canonical order, with one duplicate (input 3 = input 0).
  return make_point_set({{Rational(1, 10), 0, 0}, {0, 0, 0}, {0, Rational(-5, 4), 0}, {Rational(1, 10), 0, 0},
                         {0, 0, Rational(1, 1000)}},
                        "test");
}

}  // namespace

TEST_CASE("meshes round-trip exactly through .off, .ply and .obj, in input order", "[io]") {
  const PointSet points = sample_points();
  const std::size_t a = points.canonical_of_input[0], b = points.canonical_of_input[1],
                    c = points.canonical_of_input[2], d = points.canonical_of_input[4];
  const std::vector<Face> faces = {{a, b, c}, {a, c, d}};
  for (const char* name : {"writers_test_tmp.off", "writers_test_tmp.ply", "writers_test_tmp.obj"}) {
    write_mesh(name, points, faces);
    const RawMesh back = read_mesh_file(name);
    REQUIRE(back.vertices.size() == 5);
    CHECK(back.vertices[0] == Point3{Rational(1, 10), 0, 0});
    CHECK(back.vertices[3] == back.vertices[0]);
    CHECK(back.vertices[4] == Point3{0, 0, Rational(1, 1000)});
    REQUIRE(back.faces.size() == 2);
    CHECK(back.faces[0] == std::vector<std::size_t>{0, 1, 2});
    CHECK(back.faces[1] == std::vector<std::size_t>{0, 2, 4});
    std::remove(name);
  }
  CHECK_THROWS_AS(write_mesh("writers_test_tmp.xyz", points, faces), std::invalid_argument);
  CHECK_THROWS_AS(write_mesh("writers_test_tmp", points, faces), std::invalid_argument);
  CHECK_THROWS_AS(write_mesh("-", points, faces), std::invalid_argument);  // standard output needs a format
  write_mesh("writers_test_tmp.dat", points, faces, "stl");  // --output-format overrides the extension
  const std::string stl = read_file_bytes("writers_test_tmp.dat");
  std::remove("writers_test_tmp.dat");
  CHECK(stl.rfind("solid sdg\n  facet normal ", 0) == 0);
  std::size_t corners = 0;
  for (std::size_t at = 0; (at = stl.find("      vertex ", at)) != std::string::npos; ++at) ++corners;
  CHECK(corners == 3 * faces.size());
  CHECK(stl.find("endsolid sdg\n") != std::string::npos);
}

TEST_CASE("stage graphs are written as grouped obj lines or a ply edge element", "[io]") {
  const PointSet points = sample_points();
  Sdg graph(points.size());
  graph.add_edge(points.canonical_of_input[0], points.canonical_of_input[1], 1);
  graph.add_edge(points.canonical_of_input[1], points.canonical_of_input[2], 2);
  graph.info(points.canonical_of_input[1], points.canonical_of_input[2]).features = kRing;
  write_graph("writers_test_tmp.obj", points, graph);
  const std::string text = read_file_bytes("writers_test_tmp.obj");
  CHECK(text.find("g ring\nl 2 3\n") != std::string::npos);
  CHECK(text.find("g step1\nl 1 2\n") != std::string::npos);
  write_graph("writers_test_tmp.ply", points, graph);
  CHECK(read_file_bytes("writers_test_tmp.ply").find("element edge 2\n") != std::string::npos);
  CHECK(read_mesh_file("writers_test_tmp.ply").vertices.size() == 5);
  CHECK_THROWS_AS(write_graph("writers_test_tmp.off", points, graph), std::invalid_argument);
  std::remove("writers_test_tmp.obj");
  std::remove("writers_test_tmp.ply");
}

TEST_CASE("a failed write leaves neither the target nor a temporary file", "[io]") {
  const std::string target = "atomic_test_tmp.txt";
  CHECK_THROWS_AS(write_file_atomically(target,
                                        [](std::ostream& out) {
                                          out << "partial";
                                          throw std::runtime_error("disk on fire");
                                        }),
                  std::runtime_error);
  CHECK_FALSE(std::filesystem::exists(target));
  for (const auto& entry : std::filesystem::directory_iterator("."))
    CHECK(entry.path().filename().string().rfind("atomic_test_tmp.txt.tmp", 0) != 0);
  write_file_atomically(target, [](std::ostream& out) { out << "whole"; });
  CHECK(read_file_bytes(target) == "whole");
  std::remove(target.c_str());
}
