// Brute force = indexed through all seven steps on inputs large enough for the
// indexes to matter (k-d trees of many leaves, box trees of many nodes, Step 7
// on meshes of hundreds of faces): the literal O(n²) form of every rule
// (`--brute`) gives the same SDG(1) .. SDG(7), with the step that added each
// edge and Step 3's feature classes, and the same faces in the same order. The
// property of pipeline_properties.cpp draws small sets (RapidCheck sizes them
// down); here every shape family of generators.hpp runs at 300 points (CI),
// and at 1,000 points together with the committed fixture inputs (label long).
#include "generators.hpp"
#include "pipeline_runs.hpp"

#include "sdg/io/raw_mesh.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace sdg;
using namespace sdg::proptest;

namespace {

void require_brute_equals_indexed(const std::string& name, const std::vector<Point3>& points) {
  INFO(name << " (" << points.size() << " points)");
  REQUIRE(distinct_points(points).size() >= 300);
  const Run indexed = run_by_input_index(points, false), brute = run_by_input_index(points, true);
  REQUIRE(indexed.stages.size() == std::size_t(kFinalStage));
  for (std::size_t k = 0; k < indexed.stages.size(); ++k) {
    INFO("SDG(" << k + 1 << ")");
    CHECK(indexed.stages[k] == brute.stages[k]);
  }
  CHECK(indexed.faces == brute.faces);
}

void require_for_shapes(const std::vector<Shape>& shapes, std::size_t n, std::uint64_t seed) {
  for (Shape shape : shapes) {
    std::vector<Point3> points = make_points(shape, n, seed);
    // Poisson-disk sampling may stop a few points short of n, and a collinear
    // draw may repeat a point: draw more until 300 distinct points are there.
    for (std::size_t more = n; distinct_points(points).size() < 300; more += n / 10)
      points = make_points(shape, more, seed);
    require_brute_equals_indexed(std::string(shape_name(shape)) + " seed=" + std::to_string(seed), points);
  }
}

}  // namespace

TEST_CASE("Steps 1-7: brute force equals indexed on 300 points of uniform random surfaces", "[brute]") {
  require_for_shapes({Shape::sphere, Shape::torus, Shape::plane, Shape::cylinder, Shape::blobs}, 300, 1);
}

TEST_CASE("Steps 1-7: brute force equals indexed on 300 points of Poisson-disk surfaces", "[brute]") {
  require_for_shapes({Shape::pd_sphere, Shape::pd_hemisphere, Shape::pd_cylinder, Shape::pd_torus, Shape::pd_mobius},
                     300, 1);
}

TEST_CASE("Steps 1-7: brute force equals indexed on 300 tied or degenerate points", "[brute]") {
  // Grids: every length tied many times; cospherical: exactly on one sphere;
  // collinear: no face at all.
  require_for_shapes({Shape::grid, Shape::cospherical, Shape::collinear}, 300, 1);
}

TEST_CASE("Steps 1-7: brute force equals indexed on 1,000 points of every shape", "[.long][brute]") {
  require_for_shapes(all_shapes(), 1000, 2);
}

TEST_CASE("Steps 1-7: brute force equals indexed on the committed fixture inputs", "[.long][brute]") {
  for (const char* bundle : {"sphere", "torus", "mobius", "hemisphere", "cube", "plane-hole", "linked-tori"}) {
    const std::string path = std::string(SDG_SOURCE_DIR) + "/fixtures/certified/" + bundle + "/input.xyz";
    require_brute_equals_indexed(bundle, read_mesh_file(path).vertices);
  }
}
