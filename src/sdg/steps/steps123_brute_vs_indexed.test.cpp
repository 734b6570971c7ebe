// The literal (--brute) and indexed forms of Steps 1–3 must give
// identical graphs, edge classes and features on random inputs.
#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

void check_same(const std::vector<Point3>& points, const Params& params = {}) {
  INFO(points.size() << " points");
  const PointSet set = make_point_set(points, "random");
  Trace brute_trace(true), indexed_trace(true);
  const PipelineResult brute = run_pipeline({set, params, true}, 3, brute_trace);
  const PipelineResult indexed = run_pipeline({set, params, false}, 3, indexed_trace);
  REQUIRE(brute.stages.size() == 3);
  REQUIRE(indexed.stages.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    INFO("stage " << k + 1);
    REQUIRE(brute.stages[k].edges() == indexed.stages[k].edges());
    for (const auto& [a, b] : brute.stages[k].edges()) {
      CHECK(brute.stages[k].info(a, b).step == indexed.stages[k].info(a, b).step);
      CHECK(brute.stages[k].info(a, b).features == indexed.stages[k].info(a, b).features);
    }
  }
  CHECK(brute.stages[1].edge_count() > brute.stages[0].edge_count());  // Step 2 did something
  REQUIRE(brute.features.rings.size() == indexed.features.rings.size());
  for (std::size_t i = 0; i < brute.features.rings.size(); ++i)
    CHECK(brute.features.rings[i].vertices == indexed.features.rings[i].vertices);
  REQUIRE(brute.features.paths.size() == indexed.features.paths.size());
  for (std::size_t i = 0; i < brute.features.paths.size(); ++i)
    CHECK(brute.features.paths[i].vertices == indexed.features.paths[i].vertices);
  // Step 2 decisions, witnesses included, are the same.
  std::vector<Decision> b2, i2;
  for (const Decision& d : brute_trace.decisions())
    if (d.step == 2) b2.push_back(d);
  for (const Decision& d : indexed_trace.decisions())
    if (d.step == 2) i2.push_back(d);
  REQUIRE(b2.size() == i2.size());
  for (std::size_t i = 0; i < b2.size(); ++i) {
    CHECK(b2[i].rule == i2[i].rule);
    CHECK(b2[i].candidate == i2[i].candidate);
    CHECK(b2[i].witness == i2[i].witness);
  }
}

}  // namespace

TEST_CASE("Steps 1-3: brute and indexed agree on a sphere", "[brute-vs-indexed]") {
  testing::RandomPoints random(101);
  check_same(random.sphere(400));
}

TEST_CASE("Steps 1-3: brute and indexed agree on a plane", "[brute-vs-indexed]") {
  testing::RandomPoints random(102);
  check_same(random.plane(400));
}

TEST_CASE("Steps 1-3: brute and indexed agree on noisy blobs", "[brute-vs-indexed]") {
  testing::RandomPoints random(103);
  check_same(random.blobs(400));
}

TEST_CASE("Steps 1-3: brute and indexed agree on a grid full of ties and collinear points", "[brute-vs-indexed]") {
  // The EMST's leaves all lie on the boundary facing outwards; with the default
  // 90° cone nothing is in front of them, the half-space (180°) sees the face.
  Params half_space;
  half_space.leaf_search_cone_angle = 180;
  check_same(testing::RandomPoints::grid(7, 7, 7), half_space);
}

TEST_CASE("Steps 1-3: brute and indexed agree with wide cones and strict rules", "[brute-vs-indexed]") {
  testing::RandomPoints random(104);
  Params params;
  params.leaf_search_cone_angle = 180;
  params.leaf_srch_len_factmax = 4;
  params.edge_overlay_anglemin = 60;
  params.thin_triangle_anglemin = 30;
  check_same(random.sphere(350), params);
}
