#include "sdg/rules/rule01_overlaying_edges.hpp"

#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }

bool overlay(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Params& params = {}) {
  const Rule01 rule(params);
  const bool result = edges_overlay(a, b, c, d, rule);
  // The rule is symmetric in the two edges and in the orientation of each.
  CHECK(edges_overlay(c, d, a, b, rule) == result);
  CHECK(edges_overlay(b, a, d, c, rule) == result);
  return result;
}

}  // namespace

TEST_CASE("Rule 1: two edges crossing on top of each other in a nearly flat tetrahedron overlay", "[rule01]") {
  CHECK(overlay({-1, 0, 0}, {1, 0, 0}, {0, -1, q(1, 100)}, {0, 1, q(1, 100)}));
  CHECK(overlay({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}));  // exactly crossing: flat, 180°
}

TEST_CASE("Rule 1: crossing edges far apart in height do not violate", "[rule01]") {
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1}));
}

TEST_CASE("Rule 1: parallel edges side by side and a flat fan do not violate", "[rule01]") {
  CHECK_FALSE(overlay({0, 0, 0}, {1, 0, 0}, {0, q(1, 10), 0}, {1, q(1, 10), 0}));
  // A fan: edges sharing a point are outside the rule; disjoint fan edges never cross.
  const std::vector<Point3> fan = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const PointSet set = testing::point_set(fan, "fan");
  Sdg graph(set.size());
  const std::size_t centre = set.canonical_of_input[0];
  for (std::size_t i = 2; i < 5; ++i) graph.add_edge(centre, set.canonical_of_input[i], 1);
  const Rule01 rule(Params{});
  const EdgeKey candidate = edge_key(centre, set.canonical_of_input[1]);
  const EnclosedPoints enclosed(set.points);
  CHECK(rule01_overlaying_edges_brute(enclosed, graph, candidate, rule).accepted);
  CHECK(rule01_overlaying_edges_indexed(enclosed, graph, candidate, rule, rule01_index(enclosed, graph, rule))
            .accepted);
}

TEST_CASE("Rule 1: T-shapes and segments that miss each other do not overlay", "[rule01]") {
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}));  // c on ab: closest point is an end point
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {2, -1, 0}, {2, 1, 0}));  // lines cross outside ab
}

TEST_CASE("Rule 1: collinear edges violate exactly when they share a stretch", "[rule01]") {
  CHECK(overlay({0, 0, 0}, {2, 0, 0}, {1, 0, 0}, {3, 0, 0}));
  CHECK_FALSE(overlay({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}));
}

TEST_CASE("Rule 1 at its threshold: the planes' angle equal to edge_overlay_anglemin passes", "[rule01]") {
  // atan(1/2) + atan(1/3) = 45°: the interior dihedral at ab is exactly 135°.
  Params params;
  params.edge_overlay_anglemin = 45;
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {0, -2, 1}, {0, 3, 1}, params));
  CHECK(overlay({-1, 0, 0}, {1, 0, 0}, {0, -2, 1}, {0, q(301, 100), 1}, params));
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {0, -2, 1}, {0, q(299, 100), 1}, params));
  // The default 25° (cos² irrational) around tan(25°)-ish heights.
  CHECK(overlay({-1, 0, 0}, {1, 0, 0}, {0, -1, q(2, 10)}, {0, 1, q(2, 10)}));        // 2·atan(0.2) ≈ 22.6°
  CHECK_FALSE(overlay({-1, 0, 0}, {1, 0, 0}, {0, -1, q(23, 100)}, {0, 1, q(23, 100)}));  // ≈ 25.9°
}

TEST_CASE("tan_upper_bound is a certified, tight upper bound", "[rule01]") {
  const Rational t = tan_upper_bound(45);
  CHECK(t > 1);
  CHECK(t < Rational(1000001, 1000000));
  CHECK(tan_upper_bound(0) > 0);
  CHECK_THROWS(tan_upper_bound(90));
}

TEST_CASE("Rule 1: the indexed form returns the brute form's witness", "[rule01]") {
  testing::RandomPoints random(7);
  std::vector<Point3> raw;
  for (int i = 0; i < 400; ++i) raw.push_back(testing::RandomPoints::point(random.uniform(0, 1), random.uniform(0, 1),
                                                                          random.uniform(0, 0.05)));
  const PointSet set = testing::point_set(raw, "random");
  // A random pair of points at most 0.2 apart.
  auto near_pair = [&]() -> EdgeKey {
    for (;;) {
      const std::size_t a = std::size_t(random.integer(0, long(set.size()) - 1));
      const std::size_t b = std::size_t(random.integer(0, long(set.size()) - 1));
      if (a != b && squared_distance(set.points[a], set.points[b]) < Rational(1, 25)) return edge_key(a, b);
    }
  };
  Sdg graph(set.size());
  for (int i = 0; i < 300; ++i) {
    const EdgeKey e = near_pair();
    graph.add_edge(e.first, e.second, 1);
  }
  for (const Rational& theta : {Rational(25), Rational(60), Rational(90)}) {
    Params params;
    params.edge_overlay_anglemin = theta;
    const Rule01 rule(params);
    const EnclosedPoints enclosed(set.points);
    const EdgeBoxTree index = rule01_index(enclosed, graph, rule);
    int rejected = 0;
    for (int i = 0; i < 400; ++i) {
      const EdgeKey e = near_pair();
      const Verdict brute = rule01_overlaying_edges_brute(enclosed, graph, e, rule);
      const Verdict indexed = rule01_overlaying_edges_indexed(enclosed, graph, e, rule, index);
      REQUIRE(brute.accepted == indexed.accepted);
      REQUIRE(brute.witness == indexed.witness);
      rejected += brute.accepted ? 0 : 1;
    }
    CHECK(rejected > 20);  // the comparison is not vacuous
  }
}
