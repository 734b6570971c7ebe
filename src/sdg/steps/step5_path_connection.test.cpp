#include "sdg/steps/step5_path_connection.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/steps/step3_features.hpp"
#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace sdg;
using testing::canonical;

TEST_CASE("Step 5: path ends of Step 3's paths cut by Step 4's deletions", "[step5]") {
  Features f;
  f.paths.push_back({{0, 1, 2, 3, 4, 5}, false});
  Sdg g(6);
  for (std::size_t i = 0; i < 5; ++i) g.add_edge(i, i + 1, 1);
  CHECK(path_ends(f, g) == std::vector<PathEnd>{{0, 1}, {5, 4}});
  g.remove_edge(2, 3);
  CHECK(path_ends(f, g) == std::vector<PathEnd>{{0, 1}, {2, 1}, {3, 4}, {5, 4}});
  g.add_edge(2, 3, 1);
  g.remove_edge(1, 2);  // 0-1 alone is no path (one edge)
  CHECK(path_ends(f, g) == std::vector<PathEnd>{{2, 3}, {5, 4}});
  // A closed path has no ends until Step 4 cuts it.
  Features ring;
  ring.paths.push_back({{0, 1, 2, 3, 4, 5}, true});
  Sdg c(6);
  for (std::size_t i = 0; i < 6; ++i) c.add_edge(i, (i + 1) % 6, 1);
  CHECK(path_ends(ring, c).empty());
  c.remove_edge(5, 0);
  CHECK(path_ends(ring, c) == std::vector<PathEnd>{{0, 1}, {5, 4}});
  c.add_edge(5, 0, 1);
  c.remove_edge(2, 3);
  CHECK(path_ends(ring, c) == std::vector<PathEnd>{{2, 1}, {3, 4}});
}

TEST_CASE("Step 5 scenario (Fig. 7): collinear scan line pieces are joined, too far or thin are not",
          "[step5][scenario]") {
  // Line y = 0: x = 0..4 and x = 11/2..19/2 (gap 3/2 <= 2·1): joined.
  // Line y = 10: x = 0..4 and x = 13/2..21/2 (gap 5/2 > 2·1): not joined.
  // Line y = 20: x = 0..4 and x = 11/2..19/2, and a point (19/4, 20 + 1/20) beside the gap:
  // Rule 2 refuses the connection.
  std::vector<Point3> pts;
  auto add_line = [&](const Rational& x0, const Rational& y, int count) {
    for (int i = 0; i < count; ++i) pts.push_back({x0 + i, y, 0});
  };
  add_line(0, 0, 5), add_line(Rational(11, 2), 0, 5);
  add_line(0, 10, 5), add_line(Rational(13, 2), 10, 5);
  add_line(0, 20, 5), add_line(Rational(11, 2), 20, 5);
  pts.push_back({Rational(19, 4), Rational(401, 20), 0});
  std::sort(pts.begin(), pts.end(), lexicographically_less);
  const PointSet set = canonical(pts);
  auto at = [&](const Rational& x, const Rational& y) {
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.points[i] == Point3{x, y, 0}) return i;
    FAIL("no such point");
    return std::size_t(0);
  };
  Sdg g(set.size());
  for (const Rational y : {Rational(0), Rational(10), Rational(20)})
    for (int i = 0; i < 4; ++i) g.add_edge(at(i, y), at(i + 1, y), 1);
  for (const auto& [x0, y] : {std::pair<Rational, Rational>{Rational(11, 2), 0}, {Rational(13, 2), 10}, {Rational(11, 2), 20}})
    for (int i = 0; i < 4; ++i) g.add_edge(at(x0 + i, y), at(x0 + i + 1, y), 1);
  const Params params;
  for (bool brute : {false, true}) {
    const Context context{set, params, brute};
    Trace trace3;
    Features features;
    const Sdg sdg3 = step3_features(context, g, features, trace3);
    REQUIRE(path_ends(features, sdg3).size() == 12);
    Trace trace(true);
    const Sdg sdg5 = step5_path_connection(context, sdg3, features, trace);
    CHECK(sdg5.has_edge(at(4, 0), at(Rational(11, 2), 0)));
    CHECK_FALSE(sdg5.has_edge(at(4, 10), at(Rational(13, 2), 10)));
    CHECK_FALSE(sdg5.has_edge(at(4, 20), at(Rational(11, 2), 20)));
    CHECK(sdg5.edge_count() == sdg3.edge_count() + 1);
    CHECK(sdg5.info(at(4, 0), at(Rational(11, 2), 0)).step == 5);
    bool thin = false, inserted = false;
    for (const Decision& d : trace.decisions()) {
      thin = thin || (d.rule == "rule02_thin_triangle" && !d.accepted &&
                      d.witness == std::vector<std::size_t>{at(Rational(19, 4), Rational(401, 20))});
      if (d.rule == "step5_path_connection" && d.accepted) {
        inserted = true;
        CHECK(d.note == "path ends joined: Rules 5, 1 and 2 hold");
      }
    }
    CHECK(thin);
    CHECK(inserted);
  }
  // Without Rule 2 the line y = 20 is joined as well, and the note does not claim Rule 2.
  RuleSet without02;
  without02.disable("rule02");
  const Context context{set, params, false, without02};
  Trace trace3;
  Features features;
  const Sdg sdg3 = step3_features(context, g, features, trace3);
  Trace trace(true);
  const Sdg sdg5 = step5_path_connection(context, sdg3, features, trace);
  CHECK(sdg5.has_edge(at(4, 20), at(Rational(11, 2), 20)));
  std::set<std::string> notes;
  for (const Decision& d : trace.decisions())
    if (d.rule == "step5_path_connection" && d.accepted) notes.insert(d.note);
  CHECK(notes == std::set<std::string>{"path ends joined: Rules 5 and 1 hold"});
}

TEST_CASE("Step 5: candidate pairs through the kd-tree equal all pairs", "[step5]") {
  testing::RandomPoints random(21);
  for (int shape = 0; shape < 3; ++shape) {
    const auto pts = shape == 0 ? random.sphere(400) : shape == 1 ? random.plane(400) : random.blobs(400);
    const PointSet set = make_point_set(pts, "ends");
    const Params params;
    // Random path ends: every point an end, with a random nearby inner point (end edge lengths vary).
    std::vector<PathEnd> ends;
    for (std::size_t i = 0; i < set.size(); i += 2) ends.push_back({i, (i + 1 + std::size_t(random.integer(0, 3))) % set.size()});
    std::sort(ends.begin(), ends.end());
    const Sdg graph(set.size());
    const auto brute = path_connection_candidates({set, params, true}, graph, ends);
    const auto indexed = path_connection_candidates({set, params, false}, graph, ends);
    CHECK(brute == indexed);
    CHECK(brute.size() > 100);
  }
}
