#include "sdg/rules/rule03_graph_clustering.hpp"

#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

using namespace sdg;
using testing::canonical;

TEST_CASE("Rule 3: average of lengths compared exactly, equality included", "[rule03]") {
  // |ab| = √8 = 2√2, two more edges of length √2: k = 3, Σ = 4√2, 3·2√2 = 6√2 = (3/2)·4√2.
  const std::vector<Point3> pts{{0, 0, 0}, {2, 2, 0}, {3, 3, 0}, {4, 4, 0}};
  const EdgeKey ab{0, 1};
  const std::vector<EdgeKey> nbhd{{0, 1}, {1, 2}, {2, 3}};
  CHECK(compare_with_average_length(pts, ab, nbhd, Rational(3, 2)) == CGAL::EQUAL);
  CHECK(compare_with_average_length(pts, ab, nbhd, Rational(3, 2) + Rational("1/1000000000000")) == CGAL::SMALLER);
  CHECK(compare_with_average_length(pts, ab, nbhd, Rational(3, 2) - Rational("1/1000000000000")) == CGAL::LARGER);
  CHECK(compare_with_average_length(pts, ab, nbhd, 3) == CGAL::SMALLER);
  CHECK(compare_with_average_length(pts, ab, nbhd, 1) == CGAL::LARGER);
  // Different radicands that are equal sums: √2 + √8 = √18 (|ab| = 3√2, nbhd lengths √2, √8, √18).
  const std::vector<Point3> q{{0, 0, 0}, {1, 1, 0}, {3, 3, 0}, {6, 6, 0}};
  // ab = 0..3 (√72 = 6√2), nbhd {01: √2, 12: √8, 23: √18, 03: 6√2}: Σ = 12√2, k = 4: 4·6√2 = 2·12√2.
  CHECK(compare_with_average_length(q, {0, 3}, {{0, 1}, {1, 2}, {2, 3}, {0, 3}}, 2) == CGAL::EQUAL);
}

TEST_CASE("Rule 3: Nbhd(p) is the closed ball of radius |ab| and contains ab", "[rule03]") {
  // a = 1 at the origin, b = 3 at distance 1; point 2 at distance exactly 1 from a; point 4 far.
  const PointSet set = canonical({{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {Rational(101, 100), 5, 0}});
  Sdg g(5);
  g.add_edge(1, 3, 3);  // ab, |ab| = 1
  g.add_edge(0, 1, 3);  // at a
  g.add_edge(2, 4, 3);  // 2 is at distance 1 from a: inside (closed ball)
  const PointKdTree kd(set.points);
  for (const PointKdTree* index : {static_cast<const PointKdTree*>(nullptr), &kd}) {
    CHECK(clustering_neighbourhood(set.points, g, 1, {1, 3}, index) == std::vector<EdgeKey>{{0, 1}, {1, 3}, {2, 4}});
    // At b: 1 is at distance 1, 0 at 2, 2 at √2, 4 beyond.
    CHECK(clustering_neighbourhood(set.points, g, 3, {1, 3}, index) == std::vector<EdgeKey>{{0, 1}, {1, 3}});
  }
}

TEST_CASE("Rule 3: a long edge is deleted unless it connects two rings or a ring and a path", "[rule03]") {
  // Two unit-spaced chains 0-1-2-3 and 4-5-6-7 on the x axis, joined by 3-4 of length 10.
  std::vector<Point3> pts;
  for (int i = 0; i < 4; ++i) pts.push_back({i, 0, 0});
  for (int i = 0; i < 4; ++i) pts.push_back({13 + i, 0, 0});
  const PointSet set = canonical(pts);
  Sdg g(8);
  for (int i = 0; i < 3; ++i) g.add_edge(i, i + 1, 1), g.add_edge(4 + i, 5 + i, 1);
  g.add_edge(3, 4, 1);
  const Params params;
  const Rule03 rule(params);
  const Features none;
  const FeatureIndex no_features(none, 8);
  const PointKdTree kd(set.points);
  for (bool brute : {true, false}) {
    const RuleContext context{set, params, brute};
    // Nbhd(3) for radius 10: points 0..4 (4 at distance exactly 10), edges 01 12 23 34 45:
    // k = 5, Σ = 14, 5·10 > 3·14.
    const Verdict bridge = rule03_graph_clustering(context, g, no_features, {3, 4}, rule, &kd);
    CHECK_FALSE(bridge.accepted);
    CHECK(bridge.witness_kind == WitnessKind::kPoint);
    CHECK(bridge.witness == std::vector<std::size_t>{3});
    CHECK(rule03_graph_clustering(context, g, no_features, {0, 1}, rule, &kd).accepted);
  }
  // The same graph with a path 0-1-2-3 and a (fictitious) ring through 4, 5, 6: the bridge
  // 3-4 now connects a path with a ring, condition 2 holds.
  Features f;
  f.paths.push_back({{0, 1, 2, 3}, false});
  f.rings.push_back({{4, 5, 6}, {0, 0, 1}, {14, 0, 0}});
  const FeatureIndex features(f, 8);
  const RuleContext context{set, params, false};
  CHECK(rule03_graph_clustering(context, g, features, {3, 4}, rule, &kd).accepted);
  // A path only on both sides is not enough.
  Features paths_only;
  paths_only.paths.push_back({{0, 1, 2, 3}, false});
  paths_only.paths.push_back({{4, 5, 6, 7}, false});
  CHECK_FALSE(rule03_graph_clustering(context, g, FeatureIndex(paths_only, 8), {3, 4}, rule, &kd).accepted);
  // Equality passes ("does not exceed"): 5·10 = (25/7)·14 at both end points.
  Params loose = params;
  loose.clustering_factormax = Rational(25, 7);
  CHECK(rule03_graph_clustering({set, loose, false}, g, no_features, {3, 4}, Rule03(loose), &kd).accepted);
}

TEST_CASE("Rule 3: the flat adjacency lists each point's neighbours in increasing order", "[rule03]") {
  Sdg g(5);
  g.add_edge(3, 1, 1);
  g.add_edge(1, 0, 1);
  g.add_edge(1, 4, 1);
  const Adjacency adjacency(g);
  CHECK(adjacency.offset == std::vector<std::size_t>{0, 1, 4, 4, 5, 6});
  CHECK(adjacency.target == std::vector<std::size_t>{1, 0, 3, 4, 1, 1});
}

TEST_CASE("Rule 3: brute and indexed neighbourhoods agree on random graphs", "[rule03]") {
  testing::RandomPoints random(7);
  const PointSet set = testing::point_set(random.blobs(400), "blobs");
  const std::size_t n = set.size();
  Sdg g(n);
  for (std::size_t i = 0; i < 12 * n; ++i) {
    const auto a = std::size_t(random.integer(0, long(n) - 1)), b = std::size_t(random.integer(0, long(n) - 1));
    if (a != b && a / 40 == b / 40) g.add_edge(a, b, 1);  // local-ish random edges
  }
  const PointKdTree kd(set.points);
  const Adjacency adjacency(g);
  std::size_t compared = 0;
  for (const EdgeKey& e : g.edges()) {
    for (std::size_t p : {e.first, e.second}) {
      const std::vector<EdgeKey> brute = clustering_neighbourhood(set.points, g, p, e, nullptr);
      REQUIRE(brute == clustering_neighbourhood(set.points, g, p, e, &kd));
      REQUIRE(brute == clustering_neighbourhood(set.points, g, p, e, &kd, &adjacency));
      ++compared;
    }
  }
  CHECK(compared > 500);
}
