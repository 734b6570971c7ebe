#include "sdg/sdg.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

TEST_CASE("Library: sdg::reconstruct returns the mesh in input indices, every stage and the report", "[library]") {
  // A regular tetrahedron, one point duplicated, in an order that is not canonical.
  const std::vector<sdg::Point3> points = {{1, 1, 1}, {-1, -1, 1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, 1}};
  sdg::Options options;
  options.trace = true;
  const sdg::Result r = sdg::reconstruct(points, sdg::Params(), options);
  CHECK(r.mesh.size() == 4);
  CHECK(r.stages.size() == 7);
  CHECK(r.report.duplicates_merged == 1);
  CHECK(r.report.objects == 1);
  CHECK(r.report.boundary_loops == 0);
  CHECK(r.report.stages.back().step == 7);
  CHECK_FALSE(r.trace.decisions().empty());
  std::set<std::size_t> used;
  for (const sdg::Face& f : r.mesh) used.insert(f.begin(), f.end());
  CHECK(used == std::set<std::size_t>{0, 1, 2, 3});  // the duplicate (input 4) maps to input 0
  // Consistent orientation: every edge is run once in each direction.
  std::set<std::pair<std::size_t, std::size_t>> directed;
  for (const sdg::Face& f : r.mesh)
    for (int k = 0; k < 3; ++k) CHECK(directed.insert({f[k], f[(k + 1) % 3]}).second);
}

TEST_CASE("Library: an evenly sampled sphere gives one closed, orientable object", "[library]") {
  // A Fibonacci sphere (six decimals), the kind of sample the paper's assumptions describe.
  std::vector<sdg::Point3> points;
  const std::size_t n = 400;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(n), r = std::sqrt(1 - z * z), t = 2.399963229728653 * double(i);
    points.push_back(sdg::testing::RandomPoints::point(r * std::cos(t), r * std::sin(t), z));
  }
  const sdg::Result r = sdg::reconstruct(points);
  CHECK(r.mesh.size() == 2 * n - 4);  // Euler: a closed triangulated sphere
  CHECK(r.report.objects == 1);
  CHECK(r.report.boundary_loops == 0);
  CHECK(r.report.points_in_no_face == 0);
  CHECK(r.report.non_orientable_objects == 0);
}
