#include "sdg/steps/step2_leaf_extension.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/rules/rule01_overlaying_edges.hpp"
#include "sdg/rules/rule02_thin_triangle.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/testing/random_points.hpp"
#include "sdg/testing/unsorted_point_set.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

using namespace sdg;

namespace {

Rational q(long p, long d = 1) { return Rational(p, d); }

// The point set in the given order; canonical index of input i.
struct Scene {
  PointSet set;
  std::size_t operator[](std::size_t input) const { return set.canonical_of_input[input]; }
};

Scene scene(const std::vector<Point3>& points) { return {make_point_set(points, "test")}; }

// 23 of the 24 points of a circle: the EMST is the arc; its leaves see each other.
PointSet open_arc() {
  std::vector<Point3> arc;
  for (int k = 0; k < 23; ++k) {
    const double t = k * 3.14159265358979323846 / 12;
    arc.push_back(testing::RandomPoints::point(std::cos(t), std::sin(t), 0));
  }
  return make_point_set(arc, "arc");
}

std::optional<std::size_t> closest(const Scene& s, std::size_t leaf, std::size_t neighbour, const Params& params = {}) {
  const LeafSearch search(params, s.set.points);
  const PointKdTree index(s.set.points);
  const auto brute = closest_in_search_cone(s.set.points, s[leaf], s[neighbour], search, nullptr);
  const auto indexed = closest_in_search_cone(s.set.points, s[leaf], s[neighbour], search, &index);
  CHECK(brute == indexed);
  return brute;
}

}  // namespace

TEST_CASE("Step 2: the search cone has a 45° half-angle, boundary included", "[step2]") {
  // leaf 1 at the origin, its EMST neighbour 0 behind it on the x-axis.
  const Scene on_boundary = scene({{-1, 0, 0}, {0, 0, 0}, {1, 1, 0}});
  CHECK(closest(on_boundary, 1, 0) == on_boundary[2]);
  const Scene outside = scene({{-1, 0, 0}, {0, 0, 0}, {1, q(1001, 1000), 0}});
  CHECK_FALSE(closest(outside, 1, 0));
  Params wide;
  wide.leaf_search_cone_angle = 180;  // the half-space in front of the leaf
  const Scene sideways = scene({{-1, 0, 0}, {0, 0, 0}, {0, 1, 0}});
  CHECK_FALSE(closest(sideways, 1, 0));
  CHECK(closest(sideways, 1, 0, wide) == sideways[2]);
}

TEST_CASE("Step 2: the length bound leaf_srch_len_factmax * |e_leaf| is inclusive", "[step2]") {
  const Scene at_bound = scene({{-1, 0, 0}, {0, 0, 0}, {2, 0, 0}});
  CHECK(closest(at_bound, 1, 0) == at_bound[2]);
  const Scene beyond = scene({{-1, 0, 0}, {0, 0, 0}, {q(2000001, 1000000), 0, 0}});
  CHECK_FALSE(closest(beyond, 1, 0));
}

TEST_CASE("Step 2: the closest cone point wins, ties go to the smaller canonical index", "[step2]") {
  const Scene s = scene({{-1, 0, 0}, {0, 0, 0}, {1, q(1, 2), 0}, {1, q(-1, 2), 0}, {q(1, 2), 0, 0}});
  CHECK(closest(s, 1, 0) == s[4]);
  const Scene tie = scene({{-1, 0, 0}, {0, 0, 0}, {1, q(1, 2), 0}, {1, q(-1, 2), 0}});
  CHECK(closest(tie, 1, 0) == std::min(tie[2], tie[3]));
}

TEST_CASE("Step 2: the two leaves of an open circle arc are joined across the gap", "[step2]") {
  const PointSet set = open_arc();
  const Params params;
  Trace trace(true);
  const Context context{set, params, false};
  const PipelineResult result = run_pipeline(context, 2, trace);
  const Sdg& sdg2 = result.stages[1];
  CHECK(sdg2.edge_count() == 23);
  CHECK(sdg2.has_edge(set.canonical_of_input[0], set.canonical_of_input[22]));
  CHECK(sdg2.info(set.canonical_of_input[0], set.canonical_of_input[22]).step == 2);
  // The trace has one Step 2 decision per leaf: one accepted, one "no longer a leaf".
  int accepted = 0, skipped = 0;
  for (const Decision& d : trace.decisions()) {
    if (d.step != 2) continue;
    accepted += d.accepted ? 1 : 0;
    skipped += d.rule == "leaf" ? 1 : 0;
  }
  CHECK(accepted == 1);
  CHECK(skipped == 1);
}

TEST_CASE("Step 2: a cone point that fails Rule 2 is not replaced by the next one", "[step2]") {
  // Leaf 1, neighbour 0. The closest cone point is 2, but point 4 (outside the
  // cone) sees the edge 1-2 under 6.7° at 2 (Rule 2); 3 would pass but is not
  // the closest, so the leaf stays a leaf.
  const std::vector<Point3> pts = {{-1, 0, 0}, {0, 0, 0}, {q(18, 10), 0, 0}, {q(19, 10), q(5, 10), 0},
                                   {q(1, 10), q(2, 10), 0}};
  const Scene s = scene(pts);
  Sdg sdg1(s.set.size());
  sdg1.add_edge(s[0], s[1], 1);
  sdg1.add_edge(s[2], s[3], 1);
  sdg1.add_edge(s[2], s[4], 1);
  for (bool brute : {false, true}) {
    const Params params;
    Trace trace(true);
    const Sdg sdg2 = step2_leaf_extension({s.set, params, brute}, sdg1, trace);
    CHECK_FALSE(sdg2.has_edge(s[1], s[2]));
    CHECK_FALSE(sdg2.has_edge(s[1], s[3]));
    bool rule2_rejected = false;
    for (const Decision& d : trace.decisions())
      if (d.rule == "rule02_thin_triangle" && !d.accepted && d.candidate == std::vector<std::size_t>{s[1], s[2]})
        rule2_rejected = d.witness == std::vector<std::size_t>{s[4]} ? true : rule2_rejected;
    CHECK(rule2_rejected);
  }
}

TEST_CASE("Step 2: leaves are visited by the length of their edge, shortest first", "[step2]") {
  // Two leaves that are each other's closest cone point: 1 = (0,0,0) with its
  // neighbour 0 at distance 1, and 2 = (3/2,0,0) with its neighbour 3 at
  // distance 4/5. The leaf with the shorter edge (2) is visited first, although
  // its canonical index is larger; its edge to 1 makes 1 no longer a leaf. The
  // ends 0 and 3 are leaves too: each after the other end of its edge (tie in
  // length, smaller index first), with nothing in its cone.
  const std::vector<Point3> pts = {{-1, 0, 0}, {0, 0, 0}, {q(3, 2), 0, 0}, {q(23, 10), 0, 0}};
  const Scene s = scene(pts);
  REQUIRE(s[1] < s[2]);
  Sdg sdg1(s.set.size());
  sdg1.add_edge(s[0], s[1], 1);
  sdg1.add_edge(s[2], s[3], 1);
  for (bool brute : {false, true}) {
    const Params params;
    Trace trace(true);
    const Sdg sdg2 = step2_leaf_extension({s.set, params, brute}, sdg1, trace);
    CHECK(sdg2.has_edge(s[1], s[2]));
    std::vector<std::vector<std::size_t>> visited;
    for (const Decision& d : trace.decisions())
      if (d.step == 2) visited.push_back(d.candidate);
    CHECK(visited == std::vector<std::vector<std::size_t>>{{s[2], s[1]}, {s[3]}, {s[0]}, {s[1]}});
  }
}

TEST_CASE("Step 2 does not depend on the order of the points", "[step2]") {
  testing::RandomPoints random(5);
  std::vector<Point3> points = random.sphere(500);
  // The steps fed the points unsorted, as given and in another order
  // (make_point_set would sort both back into the same canonical order):
  // other indices, the same geometry, no length tied, so the same SDG(2).
  auto edges_by_coordinates = [](const PointSet& set) {
    const Params params;
    Trace trace;
    const Sdg sdg2 = run_pipeline({set, params, false}, 2, trace).stages[1];
    std::set<std::pair<std::string, std::string>> out;
    auto key = [&](std::size_t c) {
      const Point3& p = set.points[c];
      return p.x.get_str() + " " + p.y.get_str() + " " + p.z.get_str();
    };
    for (const auto& [a, b] : sdg2.edges()) out.insert(std::minmax(key(a), key(b)));
    return out;
  };
  const auto sorted = edges_by_coordinates(make_point_set(points, "sorted"));
  CHECK(edges_by_coordinates(testing::unsorted_point_set(points)) == sorted);
  std::reverse(points.begin(), points.end());
  std::rotate(points.begin(), points.begin() + 137, points.end());
  CHECK(edges_by_coordinates(testing::unsorted_point_set(points)) == sorted);
}

TEST_CASE("Step 2: no leaf of SDG(2) on a 2,000-point torus has a valid cone candidate left", "[step2]") {
  testing::RandomPoints random(2000);
  std::vector<Point3> torus;
  for (int i = 0; i < 2000; ++i) {
    const double u = random.uniform(0, 6.283185307179586), v = random.uniform(0, 6.283185307179586);
    const double r = 1 + 0.35 * std::cos(v);
    torus.push_back(testing::RandomPoints::point(r * std::cos(u), r * std::sin(u), 0.35 * std::sin(v)));
  }
  const PointSet set = make_point_set(torus, "torus");
  const Params params;
  Trace trace;
  const PipelineResult result = run_pipeline({set, params, false}, 3, trace);
  const Sdg& sdg1 = result.stages[0];
  const Sdg& sdg2 = result.stages[1];
  const LeafSearch search(params, set.points);
  const Rule01 rule01(params);
  const Rule02 rule02(params);
  const PointKdTree index(set.points);
  std::size_t leaves = 0, extended = 0;
  for (std::size_t v = 0; v < sdg2.vertex_count(); ++v) {
    if (sdg1.degree(v) == 1 && sdg2.degree(v) > 1) ++extended;
    if (sdg2.degree(v) != 1) continue;
    ++leaves;
    const auto p = closest_in_search_cone(set.points, v, sdg2.neighbours(v).front(), search, &index);
    if (!p) continue;
    const EdgeKey e = edge_key(v, *p);
    const bool valid = rule01_overlaying_edges_brute(EnclosedPoints(set.points), sdg2, e, rule01).accepted &&
                       rule02_thin_triangle_brute(set.points, e, rule02).accepted;
    CHECK_FALSE(valid);
  }
  CHECK(leaves > 0);
  CHECK(extended > 50);
}

TEST_CASE("Step 2: the note of an insertion names the rules in force only", "[step2]") {
  const PointSet set = open_arc();
  const Params params;
  auto inserted_notes = [&](const RuleSet& rules) {
    Trace trace(true);
    run_pipeline(Context{set, params, false, rules}, 2, trace);
    std::vector<std::string> notes;
    for (const Decision& d : trace.decisions())
      if (d.step == 2 && d.accepted) notes.push_back(d.note);
    return notes;
  };
  CHECK(inserted_notes(RuleSet()) == std::vector<std::string>{"closest cone point; length, Rule 1 and Rule 2 hold"});
  RuleSet without02;
  without02.disable("rule02");
  CHECK(inserted_notes(without02) == std::vector<std::string>{"closest cone point; length and Rule 1 hold"});
  RuleSet neither;
  neither.disable("rule01");
  neither.disable("rule02");
  CHECK(inserted_notes(neither) == std::vector<std::string>{"closest cone point; length holds"});
}
