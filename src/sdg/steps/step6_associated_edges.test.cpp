#include "sdg/steps/step6_associated_edges.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/steps/step2_leaf_extension.hpp"
#include "sdg/steps/step3_features.hpp"
#include "sdg/steps/step4_clustering.hpp"
#include "sdg/steps/step5_path_connection.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <string>

using namespace sdg;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Upto6 {
  std::vector<Sdg> stages;  // SDG(3) .. SDG(6)
  Clustering clustering;
};

Upto6 run_upto6(const PointSet& set, const Params& params, bool brute) {
  Trace trace;
  const Context context{set, params, brute};
  Features features;
  Upto6 r;
  r.stages.push_back(step3_features(context, step2_leaf_extension(context, step1_emst(context, trace), trace), features, trace));
  r.stages.push_back(step4_clustering(context, r.stages.back(), features, r.clustering, trace));
  r.stages.push_back(step5_path_connection(context, r.stages.back(), features, trace));
  r.stages.push_back(step6_associated_edges(context, r.stages.back(), features, r.clustering, trace));
  return r;
}

// Two scan lines y = 0 and y = 1, x = 0 .. n−1, each a chain; optionally joined at x = 0.
struct Ladder {
  PointSet set;
  Sdg graph{0};
  std::size_t at(int x, int y) const { return std::size_t(2 * x + y); }  // canonical: (x, y) lexicographic
};

Ladder ladder(int n, bool joined) {
  std::vector<Point3> pts;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < 2; ++y) pts.push_back({x, y, 0});
  Ladder l{make_point_set(pts, "ladder"), Sdg(pts.size())};
  for (int x = 0; x + 1 < n; ++x)
    for (int y = 0; y < 2; ++y) l.graph.add_edge(l.at(x, y), l.at(x + 1, y), 1);
  if (joined) l.graph.add_edge(l.at(0, 0), l.at(0, 1), 1);
  return l;
}

}  // namespace

TEST_CASE("Step 6: the not self-crossing pairing", "[step6]") {
  const std::vector<Point3> pts{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  // Same direction: e = 0→1, e1 = 3→2: sides 0-3 and 1-2.
  CHECK(quadrilateral_sides(pts, {0, 1}, {2, 3}) == std::pair<EdgeKey, EdgeKey>{{0, 3}, {1, 2}});
  const std::vector<Point3> q{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  CHECK(quadrilateral_sides(q, {0, 1}, {2, 3}) == std::pair<EdgeKey, EdgeKey>{{0, 2}, {1, 3}});
}

TEST_CASE("Step 6 scenario (Fig. 8): two parallel scan lines are joined into quadrilaterals", "[step6][scenario]") {
  const Ladder l = ladder(8, true);
  const Params params;
  const Features none;
  Clustering clustering;
  for (bool brute : {false, true}) {
    Trace trace(true);
    const Sdg sdg6 = step6_associated_edges({l.set, params, brute}, l.graph, none, clustering, trace);
    // Every rung x = 1..7 is inserted (x = 0 is already there).
    for (int x = 0; x < 8; ++x) CHECK(sdg6.has_edge(l.at(x, 0), l.at(x, 1)));
    CHECK(sdg6.edge_count() == l.graph.edge_count() + 7);
    for (int x = 1; x < 8; ++x) CHECK(sdg6.info(l.at(x, 0), l.at(x, 1)).step == 6);
    std::size_t inserted = 0;
    for (const Decision& d : trace.decisions()) inserted += d.rule == "step6_associated_edges" && d.accepted;
    CHECK(inserted == 7);
  }
  // The nearest partner of a rail edge is the opposite rail edge (Rule 7 excludes the edges ahead on its own line).
  const MidpointIndex index(l.set.points, l.graph.edges());
  const AssociatedEdgeSearch search(params);
  for (bool brute : {false, true})
    CHECK(nearest_associated_edge(l.set.points, index, edge_key(l.at(3, 0), l.at(4, 0)), search, brute) ==
          edge_key(l.at(3, 1), l.at(4, 1)));
}

TEST_CASE("Step 6: the note of an inserted side names the rules in force only", "[step6]") {
  const Ladder l = ladder(8, true);
  const Params params;
  const Features none;
  Clustering clustering;
  auto inserted_notes = [&](const RuleSet& rules) {
    Trace trace(true);
    step6_associated_edges(Context{l.set, params, false, rules}, l.graph, none, clustering, trace);
    std::set<std::string> endings;
    for (const Decision& d : trace.decisions())
      if (d.rule == "step6_associated_edges" && d.accepted) endings.insert(d.note.substr(d.note.rfind(": ")));
    return endings;
  };
  CHECK(inserted_notes(RuleSet()) == std::set<std::string>{": Rules 1, 2, 6 and 8 hold"});
  RuleSet without;
  without.disable("rule06");
  without.disable("rule08");
  CHECK(inserted_notes(without) == std::set<std::string>{": Rules 1 and 2 hold"});
  without.disable("rule02");
  CHECK(inserted_notes(without) == std::set<std::string>{": Rule 1 holds"});
  without.disable("rule01");
  CHECK(inserted_notes(without) == std::set<std::string>{": no rule in force"});
}

TEST_CASE("Step 6 scenario: an edge between two separated objects is refused by Rule 8", "[step6][scenario]") {
  const Ladder l = ladder(6, false);  // two components: the rails are separate objects
  const Params params;
  const Features none;
  Clustering clustering;
  Trace trace(true);
  const Sdg sdg6 = step6_associated_edges({l.set, params, false}, l.graph, none, clustering, trace);
  CHECK(sdg6.edges() == l.graph.edges());
  std::size_t refused = 0;
  for (const Decision& d : trace.decisions())
    if (d.rule == "rule08_object") {
      ++refused;
      CHECK(d.witness_kind == WitnessKind::kObjects);
      CHECK(d.witness == std::vector<std::size_t>{l.at(0, 0), l.at(0, 1)});
    }
  CHECK(refused == 10);  // every rail edge's quadrilateral
}

TEST_CASE("Step 6: Rule 6 refuses a side too close to an existing edge", "[step6]") {
  // Ladder of 3 with a diagonal at (1,0)-(2,1)... the side (2,0)-(2,1) would enclose
  // atan(1/1)... use a flat diagonal instead: (1,0) to (2, 1/10) is not a point; add point.
  std::vector<Point3> pts{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {Rational(11, 10), Rational(9, 10), 0}};
  const PointSet set = make_point_set(pts, "rule6");
  Sdg g(set.size());
  g.add_edge(0, 2, 1);  // (0,0)-(1,0)
  g.add_edge(1, 3, 1);  // (0,1)-(1,1)
  g.add_edge(0, 1, 1);  // join: one object
  g.add_edge(2, 4, 1);  // (1,0)-(1.1,0.9): 6.3° from the side (1,0)-(1,1)
  const Params params;
  Trace trace(true);
  Clustering clustering;
  const Sdg sdg6 = step6_associated_edges({set, params, false}, g, Features{}, clustering, trace);
  CHECK_FALSE(sdg6.has_edge(2, 3));
  bool rule6 = false;
  for (const Decision& d : trace.decisions())
    rule6 = rule6 || (d.rule == "rule06_quadrilateral" && d.candidate == std::vector<std::size_t>{2, 3} &&
                      d.witness == std::vector<std::size_t>{2, 4});
  CHECK(rule6);
}

TEST_CASE("Steps 4-6: brute and indexed agree on random inputs (sphere, plane, blobs)", "[step4][step5][step6]") {
  const auto start = std::chrono::steady_clock::now();
  std::size_t compared_edges = 0, inserted6 = 0;
  for (int shape = 0; shape < 3; ++shape) {
    testing::RandomPoints random(40 + shape);
    const auto pts = shape == 0 ? random.sphere(320) : shape == 1 ? random.plane(320) : random.blobs(320);
    const PointSet set = make_point_set(pts, "random");
    const Params params;
    const Upto6 indexed = run_upto6(set, params, false);
    const Upto6 brute = run_upto6(set, params, true);
    for (std::size_t k = 0; k < indexed.stages.size(); ++k) {
      INFO("shape " << shape << ", SDG(" << k + 3 << ")");
      CHECK(indexed.stages[k].edges() == brute.stages[k].edges());
      compared_edges += indexed.stages[k].edge_count();
    }
    inserted6 += indexed.stages[3].edge_count() - indexed.stages[2].edge_count();
  }
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  INFO("edges compared " << compared_edges << ", Step 6 insertions " << inserted6 << ", " << elapsed.count() << " s");
  CHECK(inserted6 > 0);
}

TEST_CASE("Step 6 check: on a regularly sampled open cylinder SDG(6) has no vertex of degree 1", "[step6][scenario]") {
  // 25 rings of 40 points, alternate rings rotated by half a step (a staggered scan).
  std::vector<Point3> pts;
  for (int k = 0; k < 25; ++k)
    for (int i = 0; i < 40; ++i) {
      const double t = 2 * kPi * (i + 0.5 * (k % 2)) / 40;
      pts.push_back(testing::RandomPoints::point(std::cos(t), std::sin(t), -1 + 2.0 * k / 24));
    }
  const PointSet set = make_point_set(pts, "cylinder");
  const Upto6 r = run_upto6(set, Params{}, false);
  std::size_t leaves3 = 0, leaves6 = 0;
  for (std::size_t v = 0; v < set.size(); ++v) {
    leaves3 += r.stages[0].degree(v) == 1;
    leaves6 += r.stages[3].degree(v) == 1;
  }
  INFO("degree-1 vertices: SDG(3) " << leaves3 << ", SDG(6) " << leaves6);
  CHECK(leaves3 > 0);
  CHECK(leaves6 == 0);
}

TEST_CASE("Step 6 on a randomly sampled open cylinder: every remaining leaf was refused by a rule", "[step6][scenario]") {
  // Known limit (docs/spec/step6.md): with uniform random sampling some leaf edges'
  // quadrilaterals are refused by Rules 1, 2 or 6, and the leaf stays; under the
  // paper's step6_partner reading (docs/spec/readings.md) a leaf edge whose nearest
  // edge in its search space is not almost parallel gets no quadrilateral (traced
  // as def4 on e), nor one without any edge in its search space (rule07_search_space).
  // Pin that each remaining leaf has a traced refusal, and that Step 6 removes most leaves.
  testing::RandomPoints random(3);
  std::vector<Point3> pts;
  for (int i = 0; i < 1000; ++i) {
    const double t = random.uniform(0, 2 * kPi);
    pts.push_back(testing::RandomPoints::point(std::cos(t), std::sin(t), random.uniform(-1, 1)));
  }
  const PointSet set = make_point_set(pts, "cylinder");
  const Params params;
  Trace trace(true);
  const Context context{set, params, false};
  Features features;
  Clustering clustering;
  const Sdg sdg3 = step3_features(context, step2_leaf_extension(context, step1_emst(context, trace), trace), features, trace);
  const Sdg sdg5 = step5_path_connection(context, step4_clustering(context, sdg3, features, clustering, trace), features, trace);
  const Sdg sdg6 = step6_associated_edges(context, sdg5, features, clustering, trace);
  std::size_t leaves5 = 0, leaves6 = 0, explained = 0;
  for (std::size_t v = 0; v < set.size(); ++v) {
    leaves5 += sdg5.degree(v) == 1;
    if (sdg6.degree(v) != 1) continue;
    ++leaves6;
    const EdgeKey e = edge_key(v, sdg6.neighbours(v).front());
    const std::string key = "e = [" + std::to_string(set.input_index[e.first]) + "," + std::to_string(set.input_index[e.second]) + "]";
    const std::vector<std::size_t> leaf_edge = {e.first, e.second};
    for (const Decision& d : trace.decisions())
      if (d.step == 6 && !d.accepted &&
          ((d.note.find(key) != std::string::npos &&
            (d.rule == "rule01_overlaying_edges" || d.rule == "rule02_thin_triangle" || d.rule == "rule06_quadrilateral")) ||
           (d.candidate == leaf_edge && (d.rule == "def4" || d.rule == "rule07_search_space")))) {
        ++explained;
        break;
      }
  }
  INFO("degree-1 vertices: SDG(5) " << leaves5 << ", SDG(6) " << leaves6);
  CHECK(explained == leaves6);
  CHECK(4 * leaves6 < 3 * leaves5);  // measured: 143 -> 75
}

TEST_CASE("Step 6: nearest-first and brute nearest associated edge agree, ties included", "[step6]") {
  // A lattice with every axis edge and some diagonals: many midpoints at exactly
  // equal distances, so the tie-break by the smaller edge decides often.
  std::vector<Point3> pts;
  const int n = 6;
  auto at = [&](int x, int y, int z) { return std::size_t((x * n + y) * 3 + z); };
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < 3; ++z) pts.push_back({x, y, Rational(z, 2)});
  std::vector<EdgeKey> edges;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < 3; ++z) {
        if (x + 1 < n) edges.push_back(edge_key(at(x, y, z), at(x + 1, y, z)));
        if (y + 1 < n) edges.push_back(edge_key(at(x, y, z), at(x, y + 1, z)));
        if (z + 1 < 3) edges.push_back(edge_key(at(x, y, z), at(x, y, z + 1)));
        if (x + 1 < n && y + 1 < n && (x + y) % 3 == 0) edges.push_back(edge_key(at(x, y, z), at(x + 1, y + 1, z)));
      }
  std::sort(edges.begin(), edges.end());
  const MidpointIndex index(pts, edges);
  const Params params;
  std::size_t visited_indexed = 0, visited_brute = 0, found = 0;
  for (bool search_space : {true, false}) {
    const AssociatedEdgeSearch search(params, search_space);
    for (const EdgeKey& e : edges) {
      const auto indexed = nearest_associated_edge(pts, index, e, search, false, &visited_indexed);
      const auto brute = nearest_associated_edge(pts, index, e, search, true, &visited_brute);
      INFO("e = " << e.first << "-" << e.second);
      CHECK(indexed == brute);
      found += indexed.has_value();
    }
  }
  INFO("visited: nearest first " << visited_indexed << ", brute " << visited_brute);
  CHECK(found > edges.size());
  CHECK(visited_brute == 2 * edges.size() * edges.size());
  CHECK(10 * visited_indexed < visited_brute);
}
