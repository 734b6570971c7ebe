#include "sdg/steps/step7_fill_triangles.hpp"

#include "sdg/core/face_set.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/steps/step2_leaf_extension.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <array>
#include <map>
#include <string>

using namespace sdg;

namespace {

// Step 7 on the graph with the given edges (input indices) over the given points,
// in the requested form, checked against the other form.
struct Run {
  PointSet set;
  Params params;
  Step7Result result;
  MeshTopology topology;
  Trace trace{true};

  Run(const std::vector<Point3>& pts, const std::vector<EdgeKey>& input_edges, const Params& p = Params(),
      bool brute = false, const ReadingSet& readings = {})
      : set(make_point_set(pts, "test")), params(p), result{Sdg(0), {}, 0, {}} {
    Sdg graph(set.size());
    for (const auto& [a, b] : input_edges) graph.add_edge(idx(a), idx(b), 6);
    result = step7_fill_triangles({set, params, brute, {}, 1, readings}, graph, trace);
    topology = mesh_topology(set.size(), result.faces);
    // Every scenario also runs in the other form and must give the same mesh and graph.
    Trace other_trace;
    const Step7Result other = step7_fill_triangles({set, params, !brute, {}, 1, readings}, graph, other_trace);
    CHECK(other.faces == result.faces);
    CHECK(other.graph.edges() == result.graph.edges());
  }
  std::size_t idx(std::size_t input) const { return set.canonical_of_input[input]; }
  Face face(std::size_t a, std::size_t b, std::size_t c) const { return canonical_face(idx(a), idx(b), idx(c)); }
  bool has_face(std::size_t a, std::size_t b, std::size_t c) const {
    return std::find(result.faces.begin(), result.faces.end(), face(a, b, c)) != result.faces.end();
  }
  const Decision* decision_for(std::size_t p, std::size_t a, std::size_t b) const {
    std::vector<std::size_t> c = {idx(p), std::min(idx(a), idx(b)), std::max(idx(a), idx(b))};
    for (const Decision& d : trace.decisions())
      if (d.candidate == c) return &d;
    return nullptr;
  }
};

std::vector<EdgeKey> grid_edges(int n, std::vector<Point3>& pts) {
  std::vector<EdgeKey> edges;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      pts.push_back({i, j, 0});
      const std::size_t v = std::size_t(i * n + j);
      if (i + 1 < n) edges.push_back({v, v + std::size_t(n)});
      if (j + 1 < n) edges.push_back({v, v + 1});
    }
  return edges;
}

}  // namespace

TEST_CASE("Step 7: a regular tetrahedron's four points give the closed tetrahedron", "[step7]") {
  const std::vector<Point3> pts = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  for (bool brute : {false, true}) {
    const Run run(pts, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, Params(), brute);
    CHECK(run.result.faces.size() == 4);
    CHECK(run.topology.boundary_edges == 0);
    CHECK(run.topology.components == 1);
    CHECK(run.topology.non_orientable_components == 0);
  }
  // Oriented outward: each face's normal points away from the opposite corner.
  const Run run(pts, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  const MeshTopology outward = mesh_topology(run.set.points, run.result.faces);
  for (const Face& f : outward.oriented) {
    const std::size_t opposite = 6 - f[0] - f[1] - f[2];
    const auto& P = run.set.points;
    CHECK(sgn(dot(cross(P[f[1]] - P[f[0]], P[f[2]] - P[f[0]]), P[opposite] - P[f[0]])) < 0);
  }
  // From the EMST alone (a path of three edges) the closing edges are found too.
  const Run from_path(pts, {{0, 1}, {1, 2}, {2, 3}});
  CHECK(from_path.result.faces.size() == 4);
  CHECK(from_path.result.graph.edge_count() == 6);
}

TEST_CASE("Step 7: a planar square grid gives a flat patch with one border loop", "[step7]") {
  std::vector<Point3> pts;
  const std::vector<EdgeKey> edges = grid_edges(5, pts);
  const Run run(pts, edges);
  CHECK(run.result.faces.size() == 32);
  CHECK(run.topology.boundary_loops == 1);
  CHECK(run.topology.boundary_edges == 16);
  CHECK(run.topology.vertices_without_face == 0);
  CHECK(run.topology.components == 1);
  CHECK(run.topology.non_orientable_components == 0);
  const Run brute(pts, edges, Params(), true);
  CHECK(brute.result.faces == run.result.faces);
}

TEST_CASE("Step 7: the paper's Fig. 12 gives the optimal triangulation at the sharp edge", "[step7]") {
  // a = 0, b = 1, c = 2 collinear (the sharp edge), d = 3 in z = 0, e = 4 in y = 0.
  const std::vector<Point3> pts = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Run run(pts, {{0, 1}, {0, 2}, {0, 3}, {0, 4}});
  CHECK(run.result.faces.size() == 4);
  CHECK(run.has_face(0, 1, 3));
  CHECK(run.has_face(0, 2, 3));
  CHECK(run.has_face(0, 1, 4));
  CHECK(run.has_face(0, 2, 4));
  const Decision* dae = run.decision_for(0, 3, 4);
  REQUIRE(dae != nullptr);
  CHECK_FALSE(dae->accepted);
  CHECK(dae->rule == "rule14");
}

TEST_CASE("Step 7: a point just above a candidate face makes Rule 11 refuse it", "[step7]") {
  const std::vector<Point3> pts = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, Rational(1, 10)}};
  const Run run(pts, {{0, 1}, {0, 2}});
  CHECK(run.result.faces.empty());
  const Decision* d = run.decision_for(0, 1, 2);
  REQUIRE(d != nullptr);
  CHECK(d->rule == "rule11");
  CHECK(d->witness == std::vector<std::size_t>{run.idx(3)});
  // Higher above (all angles > 45°) the face is inserted.
  const Run high({{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 1, 3}}, {{0, 1}, {0, 2}});
  CHECK(high.result.faces.size() == 1);
}

TEST_CASE("Step 7: a fold-over is refused by Rule 12", "[step7]") {
  // 0 1 3 (from the pair at 1, 61°) is inserted first; 0 1 2 (the pair at 0, 63°) would
  // meet it at 01 with a dihedral angle of atan(3/2) ≈ 56° < 60°: a fold-over. Rule 11 does
  // not see it (every angle there is > 45°).
  const std::vector<Point3> pts = {{0, 0, 0}, {2, 0, 0}, {1, 2, 0}, {1, 1, Rational(3, 2)}};
  const Run run(pts, {{0, 1}, {0, 2}, {1, 3}});
  CHECK(run.has_face(0, 1, 3));
  CHECK_FALSE(run.has_face(0, 1, 2));
  const Decision* d = run.decision_for(0, 1, 2);
  REQUIRE(d != nullptr);
  CHECK(d->rule == "rule12");
  CHECK(d->witness_kind == WitnessKind::kFace);
  const Face f = run.face(0, 1, 3);
  CHECK(d->witness == std::vector<std::size_t>(f.begin(), f.end()));
  Params permissive;
  permissive.facepair_anglemin = 45;
  CHECK(Run(pts, {{0, 1}, {0, 2}, {1, 3}}, permissive).has_face(0, 1, 2));
}

TEST_CASE("Step 7: a hole in a plane is kept with 120°, closed with 180°", "[step7]") {
  // Two concentric octagons (radius 1 and 2, approximately regular with rational corners),
  // their rings and spokes; the inner octagon is the hole, its corners enclose ~135°.
  const Rational c(7, 10);
  const std::vector<std::pair<Rational, Rational>> dirs = {{1, 0}, {c, c}, {0, 1}, {-c, c},
                                                           {-1, 0}, {-c, -c}, {0, -1}, {c, -c}};
  std::vector<Point3> pts;
  std::vector<EdgeKey> edges;
  for (std::size_t i = 0; i < 8; ++i) pts.push_back({dirs[i].first, dirs[i].second, 0});
  for (std::size_t i = 0; i < 8; ++i) pts.push_back({2 * dirs[i].first, 2 * dirs[i].second, 0});
  for (std::size_t i = 0; i < 8; ++i) {
    edges.push_back({i, (i + 1) % 8});
    edges.push_back({8 + i, 8 + (i + 1) % 8});
    edges.push_back({i, 8 + i});
  }
  const Run border(pts, edges);
  CHECK(border.result.faces.size() == 16);
  CHECK(border.topology.boundary_loops == 2);
  Params closed;
  closed.edgepair_anglemax = 180;
  const Run filled(pts, edges, closed);
  CHECK(filled.result.faces.size() == 16 + 6);
  CHECK(filled.topology.boundary_loops == 1);
  CHECK(filled.topology.boundary_edges == 8);
}

TEST_CASE("Step 7: brute and indexed forms give the same mesh on SDG(2) of sphere points", "[step7]") {
  testing::RandomPoints random(5);
  const PointSet set = make_point_set(random.sphere(150), "sphere");
  const Params params;
  Trace trace;
  const Context indexed{set, params, false}, brute{set, params, true};
  const Sdg sdg2 = step2_leaf_extension(indexed, step1_emst(indexed, trace), trace);
  const Step7Result a = step7_fill_triangles(indexed, sdg2, trace);
  const Step7Result b = step7_fill_triangles(brute, sdg2, trace);
  CHECK(a.faces == b.faces);
  CHECK(a.graph.edges() == b.graph.edges());
  const MeshTopology t = mesh_topology(set.size(), a.faces);
  CHECK(t.non_manifold_edges == 0);
  CHECK(a.faces.size() > set.size());
}

TEST_CASE("Step 7: a pair refused by Rule 14 is considered again when a face is added at its point", "[step7]") {
  // docs/spec/rule14.md. 33 points of a Poisson-disk sample of a sphere
  // (sdg-sample pd-two-spheres 1000 --seed 1, the points within 0.5 of point
  // 817, in nano units) with the SDG(6) edges among them. Of the
  // quadrilateral 6-26-31-22 only the split by the diagonal 6-31 passes Rules
  // 2 and 13. (26; 6, 31) is first refused by Rule 14: the optimum at 26 then
  // holds a triangle that Rule 1 refuses later; after the next face at 26 the
  // pair is in an optimal triangulation and accepted, and (6; 22, 31) closes
  // the quadrilateral. Considered once only, the hole stayed open. Under
  // def5_completion = admitted_triangles the optimum at 26 leaves out the
  // triangle Rule 1 refuses, and the pair is accepted at once.
  const std::vector<std::array<long, 3>> nano = {
      {3445845635, 514816883, -732246712}, {2776409024, 72958174, -971948651}, {3165147383, 432139824, -886555985},
      {2726067822, 514071619, -812829338}, {3080321385, 785366487, -613797977}, {2902445063, 397197858, -912533230},
      {3076092351, 48513040, -995919896}, {3311005843, 216183683, -925494452}, {3118787830, 693195539, -710893379},
      {2796171056, 261802796, -943352033}, {3215201363, 776264058, -592539015}, {3284374661, 451162526, -845921644},
      {2740425412, 726513945, -636237787}, {2573242283, 277636336, -860695019}, {2960664082, 711850871, -701228224},
      {2970281443, 599428844, -799876158}, {2682025244, 610250721, -725593627}, {3295493313, 622710563, -724510356},
      {2847517538, 636942571, -755680660}, {2711253825, 393126156, -872970488}, {3429281248, 408949226, -805281404},
      {2570946446, 523698273, -735970900}, {3160340164, 182401153, -970062292}, {3240776479, 19811208, -970378381},
      {3174113501, 557258944, -811878660}, {2963492483, 274219835, -960973820}, {3037917451, 446517525, -893971122},
      {2861425648, 760726689, -634107288}, {2584632986, 418956514, -807431534}, {2889407958, 508215676, -854099658},
      {2906233058, 77547757, -992569446}, {3101245498, 327455311, -939426617}, {3246878997, 326202227, -912492667},
  };
  const std::vector<EdgeKey> edges = {
      {2, 32}, {4, 8}, {7, 32}, {8, 24}, {16, 21}, {0, 20}, {1, 30}, {2, 11},
      {2, 24}, {2, 26}, {2, 31}, {3, 16}, {3, 19}, {4, 10}, {5, 25}, {5, 26},
      {5, 29}, {6, 22}, {6, 23}, {9, 25}, {11, 20}, {12, 27}, {13, 28}, {14, 18},
      {14, 27}, {15, 18}, {15, 29}, {21, 28}, {22, 31}, {9, 19}, {17, 24}, {0, 17},
      {1, 9}, {2, 23}, {3, 21}, {3, 28}, {3, 29}, {5, 9}, {5, 19}, {6, 26},
      {7, 11}, {11, 17}, {12, 18}, {13, 19}, {14, 15}, {18, 27}, {18, 29}, {19, 28},
      {25, 26}, {25, 30},
  };
  std::vector<Point3> pts;
  for (const auto& c : nano)
    pts.push_back({ratio(c[0], 1000000000), ratio(c[1], 1000000000), ratio(c[2], 1000000000)});
  for (const char* completion : {"every_triangle", "admitted_triangles"}) {
    ReadingSet readings;
    readings.set("def5_completion", completion);
    const Run run(pts, edges, Params(), false, readings);
    CHECK(run.has_face(26, 6, 31));
    CHECK(run.has_face(6, 22, 31));
    std::vector<std::string> verdicts;
    const std::vector<std::size_t> pair = {run.idx(26), std::min(run.idx(6), run.idx(31)),
                                           std::max(run.idx(6), run.idx(31))};
    for (const Decision& d : run.trace.decisions())
      if (d.candidate == pair) verdicts.push_back(d.accepted ? "accepted" : d.rule);
    if (readings.is("def5_completion", "every_triangle"))
      CHECK(verdicts == std::vector<std::string>{"rule14", "accepted"});
    else
      CHECK(verdicts == std::vector<std::string>{"accepted"});
  }
}

TEST_CASE("Step 7 under step7_pair_revisit = until_no_insertion: revisiting refused pairs inserts no further face on uniform samples",
          "[step7][readings]") {
  // Measured (docs/spec/readings.md#step7_pair_revisit): the refusals that a
  // later face could lift are Rule 14's, and `once` already reconsiders those;
  // every other refusal stands once made. Pin that the two readings give the
  // same faces, in the same order, on uniform random samples with holes.
  for (const std::uint64_t seed : {1u, 6u}) {
    testing::RandomPoints random(seed);
    const PointSet set = make_point_set(random.sphere(300), "sphere");
    const Params params;
    ReadingSet once = ReadingSet::profile("paper"), revisit = once;
    revisit.set("step7_pair_revisit", "until_no_insertion");
    Trace trace_once(false), trace_revisit(false);
    const PipelineResult a = run_pipeline({set, params, false, {}, 1, once}, kFinalStage, trace_once);
    const PipelineResult b = run_pipeline({set, params, false, {}, 1, revisit}, kFinalStage, trace_revisit);
    CAPTURE(seed);
    REQUIRE(!a.faces.empty());
    CHECK(a.faces == b.faces);
  }
}
