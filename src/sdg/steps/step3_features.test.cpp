#include "sdg/steps/step3_features.hpp"

#include "sdg/defs/def2_path.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }
const double kPi = 3.14159265358979323846;

// Points in input order and a graph given by input indices.
struct Scene {
  PointSet set;
  Sdg graph;
  std::size_t operator[](std::size_t input) const { return set.canonical_of_input[input]; }
  std::vector<std::size_t> canonical(const std::vector<std::size_t>& input) const {
    std::vector<std::size_t> out;
    for (std::size_t i : input) out.push_back((*this)[i]);
    return out;
  }
};

Scene scene(const std::vector<Point3>& points, const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  Scene s{make_point_set(points, "test"), Sdg(points.size())};
  for (const auto& [a, b] : edges) s.graph.add_edge(s[a], s[b], 2);
  return s;
}

std::vector<std::pair<std::size_t, std::size_t>> chain(std::size_t n, bool closed) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i + 1 < n; ++i) out.emplace_back(i, i + 1);
  if (closed) out.emplace_back(n - 1, 0);
  return out;
}

Features features_of(const Scene& s, Sdg* sdg3 = nullptr, const Params& params = {}) {
  Features f;
  Trace trace;
  const Sdg out = step3_features({s.set, params, false}, s.graph, f, trace);
  if (sdg3) *sdg3 = out;
  return f;
}

std::vector<Point3> circle(int n, double radius = 1, double z = 0) {
  std::vector<Point3> out;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * k / n;
    out.push_back(testing::RandomPoints::point(radius * std::cos(t), radius * std::sin(t), z));
  }
  return out;
}

}  // namespace

TEST_CASE("Step 3: a 16-gon cycle is one ring, SDG(3) keeps the edges of SDG(2)", "[step3]") {
  const Scene s = scene(circle(16), chain(16, true));
  Sdg sdg3;
  const Features f = features_of(s, &sdg3);
  REQUIRE(f.rings.size() == 1);
  CHECK(f.rings[0].vertices.size() == 16);
  CHECK(f.rings[0].vertices.front() == *std::min_element(f.rings[0].vertices.begin(), f.rings[0].vertices.end()));
  CHECK(sdg3.edges() == s.graph.edges());
  for (const auto& [a, b] : sdg3.edges()) {
    CHECK((sdg3.info(a, b).features & kRing) != 0);
    CHECK((sdg3.info(a, b).features & kPath) == 0);  // 157.5° < 170°: not a path
    CHECK(sdg3.info(a, b).step == s.graph.info(a, b).step);
  }
  CHECK(f.ring_searches_truncated == 0);
}

TEST_CASE("Step 3: a ring with a spur and a chord: only the ring cycle is a ring", "[step3]") {
  auto points = circle(16);
  points.push_back({0, 0, 0});  // centre, joined to vertex 0 and vertex 8 (a chord through the middle)
  auto edges = chain(16, true);
  edges.emplace_back(16, 0);
  edges.emplace_back(16, 8);
  const Scene s = scene(points, edges);
  Sdg sdg3;
  const Features f = features_of(s, &sdg3);
  REQUIRE(f.rings.size() == 1);
  CHECK(f.rings[0].vertices.size() == 16);
  CHECK((sdg3.info(s[16], s[0]).features & kRing) == 0);
  // The chord 0-16-8 is straight: a path of two edges.
  REQUIRE(f.paths.size() == 1);
  CHECK(f.paths[0].vertices.size() == 3);
  CHECK((sdg3.info(s[16], s[0]).features & kPath) != 0);
}

TEST_CASE("Step 3: a 48-gon is a ring and a closed path (edges in both groups)", "[step3]") {
  const Scene s = scene(circle(48), chain(48, true));
  Sdg sdg3;
  const Features f = features_of(s, &sdg3);
  REQUIRE(f.rings.size() == 1);
  REQUIRE(f.paths.size() == 1);
  CHECK(f.paths[0].closed);
  CHECK(f.paths[0].vertices.size() == 48);
  for (const auto& [a, b] : sdg3.edges()) CHECK(sdg3.info(a, b).features == (kRing | kPath));
}

TEST_CASE("Step 3: a straight polyline is one path", "[step3]") {
  std::vector<Point3> line;
  for (int i = 0; i < 6; ++i) line.push_back({i, 2 * i, q(i, 3)});
  const Scene s = scene(line, chain(6, false));
  Sdg sdg3;
  const Features f = features_of(s, &sdg3);
  REQUIRE(f.paths.size() == 1);
  CHECK_FALSE(f.paths[0].closed);
  CHECK(f.paths[0].vertices == s.canonical({0, 1, 2, 3, 4, 5}));
  CHECK(f.rings.empty());
  for (const auto& [a, b] : sdg3.edges()) CHECK(sdg3.info(a, b).features == kPath);
}

TEST_CASE("Step 3: a polyline with one 160° bend is split into two paths at the bend", "[step3]") {
  // Direction (1,0,0), then turned by 20°: cos 20° ≈ 0.939693, sin 20° ≈ 0.342020.
  const Rational c(939693, 1000000), sn(342020, 1000000);
  std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  pts.push_back({2 + c, sn, 0});
  pts.push_back({2 + 2 * c, 2 * sn, 0});
  const Scene s = scene(pts, chain(5, false));
  const Features f = features_of(s);
  REQUIRE(f.paths.size() == 2);
  CHECK(f.paths[0].vertices == s.canonical({0, 1, 2}));
  CHECK(f.paths[1].vertices == s.canonical({2, 3, 4}));
}

TEST_CASE("Step 3: a fork with two straight continuations gives both maximal paths", "[step3]") {
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, q(1, 100), 0}, {3, q(-1, 100), 0}};
  const Scene s = scene(pts, {{0, 1}, {1, 2}, {2, 3}, {2, 4}});
  const Features f = features_of(s);
  REQUIRE(f.paths.size() == 2);
  CHECK(f.paths[0].vertices.size() == 4);
  CHECK(f.paths[1].vertices.size() == 4);
  CHECK(f.paths[0].vertices != f.paths[1].vertices);
}

TEST_CASE("Step 3: a single edge, or two edges at an angle, is no path", "[step3]") {
  const Scene s = scene({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1}, {1, 2}});
  const Features f = features_of(s);
  CHECK(f.paths.empty());
  CHECK(f.rings.empty());
}

TEST_CASE("Step 3: every path edge of a random SDG lies on a reported path", "[step3]") {
  testing::RandomPoints random(3);
  std::vector<Point3> pts;
  for (int i = 0; i < 300; ++i) pts.push_back(testing::RandomPoints::point(random.uniform(0, 1), random.uniform(0, 1), 0));
  const PointSet set = make_point_set(pts, "random");
  Sdg graph(set.size());
  for (std::size_t i = 0; i + 1 < set.size(); ++i) graph.add_edge(i, i + 1, 2);  // lexicographic chain: long straight-ish runs
  Features f;
  Trace trace;
  const Sdg sdg3 = step3_features({set, Params{}, false}, graph, f, trace);
  CHECK(f.path_searches_truncated == 0);
  std::set<EdgeKey> on_paths;
  for (const Path& p : f.paths)
    for (std::size_t i = 0; i + 1 < p.vertices.size(); ++i) on_paths.insert(edge_key(p.vertices[i], p.vertices[i + 1]));
  const Def2 def{Params{}};
  for (const auto& [a, b] : sdg3.edges()) {
    bool straight = false;
    for (std::size_t v : {a, b}) {
      const std::size_t u = v == a ? b : a;
      for (std::size_t w : sdg3.neighbours(v))
        if (w != u && path_angle_holds(set.points[u], set.points[v], set.points[w], def)) straight = true;
    }
    CHECK(((sdg3.info(a, b).features & kPath) != 0) == straight);
    CHECK(on_paths.count({a, b}) == (straight ? 1u : 0u));
  }
}

TEST_CASE("Step 3: a ring longer than kRingLengthMax is not reported but the bound hit is", "[step3]") {
  const std::size_t n = kRingLengthMax + 8;
  const Scene s = scene(circle(int(n), 100), chain(n, true));
  Features f;
  Trace trace(true);
  step3_features({s.set, Params{}, false}, s.graph, f, trace);
  CHECK(f.rings.empty());
  CHECK(f.ring_searches_truncated >= 1);  // start vertices whose walks reached the bound
  bool traced = false;
  for (const Decision& d : trace.decisions()) traced = traced || d.rule == "ring_search_bound";
  CHECK(traced);
  REQUIRE(f.paths.size() == 1);  // still one closed path
  CHECK(f.paths[0].closed);
}

TEST_CASE("Step 3: a ring with a bypass around one vertex gives both rings (branching walk search)", "[step3]") {
  auto points = circle(16);
  const double t = 2 * kPi / 16;
  points.push_back(testing::RandomPoints::point(1.03 * std::cos(t), 1.03 * std::sin(t), 0));  // 16: beside vertex 1
  auto edges = chain(16, true);
  edges.emplace_back(0, 16);
  edges.emplace_back(16, 2);
  const Scene s = scene(points, edges);
  const Features f = features_of(s);
  REQUIRE(f.rings.size() == 2);
  std::set<std::size_t> in_first(f.rings[0].vertices.begin(), f.rings[0].vertices.end());
  std::set<std::size_t> in_second(f.rings[1].vertices.begin(), f.rings[1].vertices.end());
  CHECK(in_first.size() == 16);
  CHECK(in_second.size() == 16);
  CHECK(in_first.count(s[1]) + in_second.count(s[1]) == 1);
  CHECK(in_first.count(s[16]) + in_second.count(s[16]) == 1);
  CHECK(f.ring_searches_truncated == 0);
}
