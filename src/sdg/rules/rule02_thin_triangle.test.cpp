#include "sdg/rules/rule02_thin_triangle.hpp"

#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }

bool thin(const Point3& a, const Point3& b, const Point3& p, const Params& params = {}) {
  const Rule02 rule(params);
  const bool result = makes_thin_triangle(a, b, p, rule);
  CHECK(makes_thin_triangle(b, a, p, rule) == result);
  return result;
}

}  // namespace

TEST_CASE("Rule 2: a point close beside the middle of the edge rejects it", "[rule02]") {
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(1, 10), 0}));
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, 0, 0}));  // on the segment: angle 0°
}

TEST_CASE("Rule 2: a point far beyond an end point on the same line does not count", "[rule02]") {
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {10, 0, 0}));
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {3, q(1, 100), 0}));  // beyond b, tiny angle at a, but not beside
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {2, q(1, 100), 0}));  // exactly 90° at b: not beside
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {0, 0, 0}));          // an end point is not p
}

TEST_CASE("Rule 2: a point well beside the edge passes", "[rule02]") {
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, 1, 0}));
}

TEST_CASE("Rule 2 at its threshold: an angle equal to thin_triangle_anglemin passes", "[rule02]") {
  Params params;
  params.thin_triangle_anglemin = 45;
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, 1, 0}, params));        // exactly 45° at a and at b
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(999, 1000), 0}, params));  // just below
  CHECK(thin({0, 0, 0}, {3, 0, 0}, {1, 1, 0}, params));             // 45° at a, atan(1/2) at b
  // The default 10°: tan 10° ≈ 0.176327
  CHECK(thin({0, 0, 0}, {2, 0, 0}, {1, q(176, 1000), 0}));
  CHECK_FALSE(thin({0, 0, 0}, {2, 0, 0}, {1, q(177, 1000), 0}));
}

TEST_CASE("Rule 2: the indexed form returns the brute form's witness", "[rule02]") {
  testing::RandomPoints random(11);
  const PointSet set = testing::point_set(random.sphere(600), "sphere");
  for (const Rational& theta : {Rational(10), Rational(30), Rational(90)}) {
    Params params;
    params.thin_triangle_anglemin = theta;
    const Rule02 rule(params);
    const PointKdTree index(set.points);
    int rejected = 0;
    for (int i = 0; i < 500; ++i) {
      const std::size_t a = std::size_t(random.integer(0, long(set.size()) - 1));
      const std::size_t b = std::size_t(random.integer(0, long(set.size()) - 1));
      if (a == b) continue;
      const Verdict brute = rule02_thin_triangle_brute(set.points, edge_key(a, b), rule);
      const Verdict indexed = rule02_thin_triangle_indexed(set.points, edge_key(a, b), rule, index);
      REQUIRE(brute.accepted == indexed.accepted);
      REQUIRE(brute.witness == indexed.witness);
      rejected += brute.accepted ? 0 : 1;
    }
    CHECK(rejected > 20);
  }
}

namespace {

// The close pair of docs/spec/readings.md#rule02_point_range: a = (0,0,0) and
// p = (1/50, 1/20, 0) (|ap| ≈ 0.054), b = (1,0,0) far; p lies beside ab and
// makes it thin at b only (≈ 2.9°; 68° at a). With q = (-1/100, -1/20, 3/100)
// on b's side of ap, the triangle a p q has no angle below 10°, so a thin
// triangle on ap is no longer forced there.
struct ClosePair {
  std::vector<Point3> points;
  Sdg graph;
  EdgeKey candidate;
  std::size_t p;
};

ClosePair close_pair(bool with_fair_point, bool ap_in_graph = true) {
  std::vector<Point3> pts = {{0, 0, 0}, {q(1, 50), q(1, 20), 0}, {1, 0, 0}};
  if (with_fair_point) pts.push_back({q(-1, 100), q(-1, 20), q(3, 100)});
  Sdg g(pts.size());
  if (ap_in_graph) g.add_edge(0, 1, 1);
  return {pts, g, edge_key(0, 2), 1};
}

Verdict judge(const ClosePair& c, Rule02::PointRange range, bool brute) {
  const PointSet set = make_point_set(c.points, "test");
  const Params params;
  // canonical order differs from the input order: map the candidate and the graph
  std::vector<std::size_t> to(c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) to[i] = set.canonical_of_input[i];
  Sdg g(c.points.size());
  for (const auto& [a, b] : c.graph.edges()) g.add_edge(to[a], to[b], 1);
  const RuleContext context{set, params, brute};
  const Rule02 rule(params, range);
  const PointKdTree index(set.points);
  Verdict v = rule02_in_reading(context, g, edge_key(to[c.candidate.first], to[c.candidate.second]), rule,
                                brute ? nullptr : &index);
  for (auto& w : v.witness) w = set.input_index[w];
  return v;
}

}  // namespace

TEST_CASE("Rule 2, reading beside_unforced: a thin triangle forced by a close pair is allowed", "[rule02][readings]") {
  for (bool brute : {true, false}) {
    CHECK(judge(close_pair(false), Rule02::PointRange::beside_unforced, brute).accepted);
    const Verdict all = judge(close_pair(false), Rule02::PointRange::all_beside, brute);
    CHECK_FALSE(all.accepted);
    CHECK(all.witness == std::vector<std::size_t>{1});
  }
}

TEST_CASE("Rule 2, reading beside_unforced: not forced when a fair triangle on the short edge exists", "[rule02][readings]") {
  for (bool brute : {true, false}) {
    const Verdict v = judge(close_pair(true), Rule02::PointRange::beside_unforced, brute);
    CHECK_FALSE(v.accepted);
    CHECK(v.witness == std::vector<std::size_t>{1});
    // the loose reading exempts it all the same
    CHECK(judge(close_pair(true), Rule02::PointRange::beside_except_short_edge, brute).accepted);
  }
}

TEST_CASE("Rule 2, reading beside_unforced: the short edge must be an edge of the graph", "[rule02][readings]") {
  for (bool brute : {true, false}) {
    CHECK_FALSE(judge(close_pair(false, false), Rule02::PointRange::beside_unforced, brute).accepted);
    CHECK_FALSE(judge(close_pair(false, false), Rule02::PointRange::beside_except_short_edge, brute).accepted);
  }
}

TEST_CASE("Rule 2, reading beside_unforced: a cap (thin at both ends) is never exempt", "[rule02][readings]") {
  // p beside the middle of ab, joined to both ends: thin at a and at b.
  const std::vector<Point3> pts = {{0, 0, 0}, {1, q(1, 20), 0}, {2, 0, 0}};
  ClosePair c{pts, Sdg(3), edge_key(0, 2), 1};
  c.graph.add_edge(0, 1, 1);
  c.graph.add_edge(1, 2, 1);
  for (bool brute : {true, false})
    for (auto range : {Rule02::PointRange::beside_unforced, Rule02::PointRange::beside_except_short_edge})
      CHECK_FALSE(judge(c, range, brute).accepted);
}

TEST_CASE("Rule 2, reading beside_except_needle: exempt on a short edge, not on a cap thin at one end", "[rule02][readings]") {
  for (bool brute : {true, false}) {
    // the close pair is a needle (|short edge| < |ab| sin θ) with or without a fair triangle on it
    CHECK(judge(close_pair(false), Rule02::PointRange::beside_except_needle, brute).accepted);
    CHECK(judge(close_pair(true), Rule02::PointRange::beside_except_needle, brute).accepted);
    CHECK_FALSE(judge(close_pair(false, false), Rule02::PointRange::beside_except_needle, brute).accepted);
  }
  // p = (0.6, 0.1, 0) over ab = (0,0,0)-(1,0,0): 9.46° at a, 14.0° at b, joined to b, |bp| = 0.41 > sin 10° = 0.174
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {q(3, 5), q(1, 10), 0}};
  ClosePair cap{pts, Sdg(3), edge_key(0, 1), 1};
  cap.graph.add_edge(1, 2, 1);
  for (bool brute : {true, false}) {
    const Verdict v = judge(cap, Rule02::PointRange::beside_except_needle, brute);
    CHECK_FALSE(v.accepted);
    CHECK(v.witness == std::vector<std::size_t>{2});
    CHECK(judge(cap, Rule02::PointRange::beside_except_short_edge, brute).accepted);
    CHECK(judge(cap, Rule02::PointRange::beside_unforced, brute).accepted);  // no point on a's side of bp
  }
  // exactly at the scale bound, sin²30° = 1/4: |bp| = |ab| / 2 is still a needle (1 − 1/4 = cos²30°)
  Params p30;
  p30.thin_triangle_anglemin = 30;
  const Rule02 rule30(p30, Rule02::PointRange::beside_except_needle);
  CHECK(short_at_scale_of({1, 0, 0}, {1, q(1, 2), 0}, {0, 0, 0}, {1, 0, 0}, rule30));
  CHECK_FALSE(short_at_scale_of({1, 0, 0}, {1, q(501, 1000), 0}, {0, 0, 0}, {1, 0, 0}, rule30));
}

TEST_CASE("Rule 2, reading beside_except_forced_or_needle: either exemption, and neither on a cap with a fair side",
          "[rule02][readings]") {
  const auto fon = Rule02::PointRange::beside_except_forced_or_needle;
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {q(3, 5), q(1, 10), 0}};
  ClosePair cap{pts, Sdg(3), edge_key(0, 1), 1};
  cap.graph.add_edge(1, 2, 1);
  ClosePair fair_side{{pts[0], pts[1], pts[2], {q(7, 10), q(-3, 10), 0}}, Sdg(4), edge_key(0, 1), 1};
  fair_side.graph.add_edge(1, 2, 1);
  for (bool brute : {true, false}) {
    CHECK(judge(close_pair(true), fon, brute).accepted);   // a needle, not forced
    CHECK(judge(cap, fon, brute).accepted);                // forced, not a needle
    CHECK_FALSE(judge(close_pair(false, false), fon, brute).accepted);  // the short edge is no graph edge
    const Verdict v = judge(fair_side, fon, brute);         // neither
    CHECK_FALSE(v.accepted);
    CHECK(v.witness == std::vector<std::size_t>{2});
    CHECK(judge(fair_side, Rule02::PointRange::beside_except_short_edge, brute).accepted);
  }
}

TEST_CASE("Rule 2, reading neighbours_beside: only graph neighbours of a or b count", "[rule02][readings]") {
  for (bool brute : {true, false}) {
    CHECK_FALSE(judge(close_pair(false), Rule02::PointRange::neighbours_beside, brute).accepted);
    CHECK(judge(close_pair(false, false), Rule02::PointRange::neighbours_beside, brute).accepted);
  }
}
