#include "sdg/io/input_error.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <catch2/catch.hpp>

#include <cstring>

using namespace sdg;

namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <typename T>
std::string bytes_of(T value, bool big_endian) {
  std::string s(sizeof value, '\0');
  std::memcpy(s.data(), &value, sizeof value);
  if (big_endian) std::reverse(s.begin(), s.end());
  return s;
}

}  // namespace

TEST_CASE("xyz: comments, blank lines, extra columns, count line", "[io]") {
  const RawMesh m = read_xyz("a.xyz", "# header\n3\n\n0.1 0 0 1 0 0\n1 2 3 0 0 1 # normal\n-1e-2 5 6 1 1 1\n");
  REQUIRE(m.vertices.size() == 3);
  CHECK(m.vertices[0].x == Rational(1, 10));
  CHECK(m.vertices[2].x == Rational(-1, 100));
  CHECK(m.faces.empty());
  CHECK(message_of([] { read_xyz("b.xyz", "4\n0 0 0\n"); }) == "b.xyz: the first line declares 4 points, the file has 1");
  CHECK(message_of([] { read_xyz("c.xyz", "0 0 0\n0 0 0 nx\n"); }) == "c.xyz:2: expected 3 columns as on the first "
                                                                       "point line, found 4");
  CHECK(m.ignored == "columns 4..6 (normals)");
  CHECK(read_xyz("d.xyz", "0 0 0\n").ignored.empty());
}

TEST_CASE("xyz errors name the first bad token, show bytes safely, and say why", "[io]") {
  CHECK(message_of([] { read_xyz("a.xyz", "0 0 0 1 1 1\n0 y 0 z 1 1\n"); }) ==
        "a.xyz:2: not a decimal number: 'y'");
  CHECK(message_of([] { read_xyz("b.xyz", "0 0 \x01\xff\n"); }) == "b.xyz:1: not a decimal number: '\\x01\\xff'");
  CHECK(message_of([] { read_xyz("c.xyz", "1,2,3\n"); }).find("separated by commas") != std::string::npos);
  CHECK(message_of([] { read_xyz("d.xyz", "1,2 3 4\n"); }).find("separated by commas") != std::string::npos);
  CHECK(message_of([] { read_xyz("e.xyz", "1e999999 0 0\n"); }).find("exponent beyond the limit") != std::string::npos);
}

TEST_CASE("read_mesh_file: .pwn, --format, unknown extension", "[io]") {
  CHECK(is_input_format("pwn"));
  CHECK_FALSE(is_input_format("txt"));
  CHECK(message_of([] { read_mesh_file("points.txt"); }).find("unknown file type (.txt") != std::string::npos);
  CHECK(message_of([] { read_mesh_file("points"); }).find("no extension") != std::string::npos);
  CHECK(message_of([] { read_mesh_file("points.xyz", "csv"); }).find("unknown input format 'csv'") !=
        std::string::npos);
}

TEST_CASE("ply ascii with faces and ignored properties", "[io]") {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment x\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0 255\n1 0 0 0\n0 1.5 0 9\n3 0 1 2\n";
  const RawMesh m = read_ply("a.ply", text);
  REQUIRE(m.vertices.size() == 3);
  CHECK(m.vertices[2].y == Rational(3, 2));
  REQUIRE(m.faces.size() == 1);
  CHECK(m.faces[0] == std::vector<std::size_t>{0, 1, 2});
  CHECK(m.ignored == "vertex properties red");
  CHECK(message_of([&] { read_ply("b.ply", text + "7\n"); }).find("more data than the header declares") !=
        std::string::npos);
  std::string bad_index = text;
  bad_index.replace(bad_index.size() - 2, 1, "3");
  CHECK(message_of([&] { read_ply("c.ply", bad_index); }) == "c.ply: face 0: vertex index 3 out of range");
}

TEST_CASE("ply binary little and big endian convert floats exactly", "[io]") {
  for (bool big : {false, true}) {
    std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement extra 1\nproperty list uchar short stuff\nelement vertex 2\nproperty double x\n"
                    "property float y\nproperty int z\nend_header\n";
    s += bytes_of<std::uint8_t>(2, big) + bytes_of<std::int16_t>(-7, big) + bytes_of<std::int16_t>(9, big);
    s += bytes_of(0.1, big) + bytes_of(0.5f, big) + bytes_of<std::int32_t>(-3, big);
    s += bytes_of(1e300, big) + bytes_of(-0.25f, big) + bytes_of<std::int32_t>(4, big);
    const RawMesh m = read_ply("b.ply", s);
    REQUIRE(m.vertices.size() == 2);
    CHECK(m.vertices[0].x == Rational(0.1));  // the double nearest 0.1, exactly
    CHECK(m.vertices[0].y == Rational(1, 2));
    CHECK(m.vertices[0].z == Rational(-3));
    CHECK(m.vertices[1].x == Rational(1e300));
    CHECK(m.vertices[1].z == Rational(4));
    CHECK(message_of([&] { read_ply("t.ply", s.substr(0, s.size() - 3)); }).find("truncated binary body") !=
          std::string::npos);
    const std::string nan = s.substr(0, s.size() - 16) + bytes_of(std::nan(""), big) + s.substr(s.size() - 8);
    CHECK(message_of([&] { read_ply("n.ply", nan); }).find("NaN or infinite value") != std::string::npos);
  }
}

TEST_CASE("off and obj meshes", "[io]") {
  const RawMesh off = read_off("a.off", "OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3 255 0 0\n");
  CHECK(off.vertices.size() == 4);
  CHECK(off.faces.size() == 2);
  CHECK(message_of([] { read_off("b.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"); }) ==
        "b.off:5: vertex index 5 out of range");
  const RawMesh obj = read_obj("a.obj", "v 0 0 0\nv 1 0 0\nvt 0 0\nv 0 1 0\nf 1/1 2//3 -1\nl 1 2\n");
  REQUIRE(obj.faces.size() == 1);
  CHECK(obj.faces[0] == std::vector<std::size_t>{0, 1, 2});
  CHECK(message_of([] { read_obj("b.obj", "v 0 0 0\nf 1 2 3\n"); }).find("out of range") != std::string::npos);
}

TEST_CASE("canonical order sorts exactly, merges duplicates, keeps input indices", "[io]") {
  const std::vector<Point3> input = {{2, 0, 0}, {0, 0, 1}, {2, 0, 0}, {0, 0, 0}, {Rational(1, 3), 5, 5}};
  const PointSet set = make_point_set(input, "x");
  REQUIRE(set.size() == 4);
  CHECK(set.duplicates_merged == 1);
  CHECK(set.points[0] == Point3{0, 0, 0});
  CHECK(set.points[3] == Point3{2, 0, 0});
  CHECK(set.input_index == std::vector<std::size_t>{3, 1, 4, 0});
  CHECK(set.canonical_of_input == std::vector<std::size_t>{3, 1, 3, 0, 2});
  CHECK_THROWS_AS(make_point_set({{0, 0, 0}, {0, 0, 0}, {1, 1, 1}}, "y"), InputError);
}
