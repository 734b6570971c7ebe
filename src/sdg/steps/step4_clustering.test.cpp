#include "sdg/steps/step4_clustering.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"
#include "sdg/rules/rule04_ring_clustering.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/steps/step2_leaf_extension.hpp"
#include "sdg/steps/step3_features.hpp"
#include "sdg/testing/random_points.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

using namespace sdg;
using testing::make_ring;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Area-uniform torus sample, major radius R around the axis `axis` (2: z, 1: y), centre c.
std::vector<Point3> torus(testing::RandomPoints& random, std::size_t n, double R, double r, int axis, double cx) {
  std::vector<Point3> out;
  while (out.size() < n) {
    const double u = random.uniform(0, 2 * kPi), v = random.uniform(0, 2 * kPi);
    if (random.uniform() * (R + r) > R + r * std::cos(v)) continue;
    const double w = R + r * std::cos(v);
    const double a = w * std::cos(u), b = w * std::sin(u), h = r * std::sin(v);
    out.push_back(axis == 2 ? testing::RandomPoints::point(cx + a, b, h) : testing::RandomPoints::point(cx + a, h, b));
  }
  return out;
}

struct Upto3 {
  PointSet set;
  Params params;
  Features features;
  Sdg sdg3;
};

Upto3 run_upto3(const std::vector<Point3>& pts, bool brute = false) {
  Upto3 r{make_point_set(pts, "test"), Params{}, {}, Sdg(0)};
  Trace trace;
  const Context context{r.set, r.params, brute};
  r.sdg3 = step3_features(context, step2_leaf_extension(context, step1_emst(context, trace), trace), r.features, trace);
  return r;
}

std::size_t longest_edge_between(const PointSet& set, const Sdg& g, const std::vector<std::size_t>& side,
                                 EdgeKey& found) {
  std::size_t count = 0;
  Rational best = -1;
  for (const EdgeKey& e : g.edges())
    if (side[e.first] != side[e.second]) {
      ++count;
      const Rational l = squared_distance(set.points[e.first], set.points[e.second]);
      if (l > best) best = l, found = e;
    }
  return count;
}

}  // namespace

TEST_CASE("Step 4 scenario (Fig. 6, tori): two tori apart, the EMST bridge between them is deleted", "[step4][scenario]") {
  testing::RandomPoints random(11);
  auto pts = torus(random, 300, 1, 0.35, 2, 0);
  const auto second = torus(random, 300, 1, 0.35, 2, 3.5);  // 0.8 between the tubes
  pts.insert(pts.end(), second.begin(), second.end());
  Upto3 r = run_upto3(pts);
  std::vector<std::size_t> side(r.set.size());
  for (std::size_t i = 0; i < side.size(); ++i) side[i] = r.set.points[i].x > Rational(7, 4) ? 1 : 0;
  EdgeKey bridge;
  REQUIRE(longest_edge_between(r.set, r.sdg3, side, bridge) >= 1);
  Trace trace(true);
  Clustering clustering;
  const Sdg sdg4 = step4_clustering({r.set, r.params, false}, r.sdg3, r.features, clustering, trace);
  EdgeKey none;
  CHECK(longest_edge_between(r.set, sdg4, side, none) == 0);
  CHECK_FALSE(sdg4.has_edge(bridge.first, bridge.second));
  bool traced = false;
  for (const Decision& d : trace.decisions())
    traced = traced || (d.rule == "rule03_graph_clustering" && d.candidate == std::vector<std::size_t>{bridge.first, bridge.second} &&
                        !d.accepted && d.witness_kind == WitnessKind::kPoint);
  CHECK(traced);
  CHECK(clustering.objects.with_edges == 2);
  CHECK(trace.decisions().back().rule == "objects");
}

TEST_CASE("Step 4 check: two linked tori of 1,000 points each give exactly two components with edges", "[step4][scenario]") {
  testing::RandomPoints random(5);
  auto pts = torus(random, 1000, 1, 0.25, 2, 0);      // in the xy plane around the origin
  const auto link = torus(random, 1000, 1, 0.25, 1, 1);  // in the xz plane, through the first one's hole
  pts.insert(pts.end(), link.begin(), link.end());
  Upto3 r = run_upto3(pts);
  Trace trace;
  Clustering clustering;
  const Sdg sdg4 = step4_clustering({r.set, r.params, false}, r.sdg3, r.features, clustering, trace);
  CHECK(clustering.objects.with_edges == 2);
  INFO("isolated points: " << clustering.objects.isolated_points);
}

TEST_CASE("Step 4 scenario (Fig. 6, spiral with inner torus): ring-to-ring bridges deleted by Rule 4", "[step4][scenario]") {
  // 16 meridian rings (octagons) of an inner torus tube (radius 1/4 around the circle of
  // radius 1) and 16 rings of an outer tube (radius 3/20 around the circle of radius 9/5),
  // each torus ring joined to its spiral ring by one radial edge; consecutive rings of a
  // tube joined by one edge. Features are given as Step 3 would report them.
  const int kRings = 16, kSides = 8;
  std::vector<Point3> pts;
  std::vector<std::vector<std::size_t>> torus_rings, spiral_rings;
  auto add_ring = [&](double u, double centre, double radius) {
    std::vector<std::size_t> ring;
    for (int s = 0; s < kSides; ++s) {
      const double t = 2 * kPi * s / kSides, w = centre + radius * std::cos(t);
      ring.push_back(pts.size());
      pts.push_back(testing::RandomPoints::point(w * std::cos(u), w * std::sin(u), radius * std::sin(t)));
    }
    return ring;
  };
  for (int k = 0; k < kRings; ++k) {
    const double u = 2 * kPi * k / kRings;
    torus_rings.push_back(add_ring(u, 1, 0.25));
    spiral_rings.push_back(add_ring(u, 1.8, 0.15));
  }
  const PointSet set = make_point_set(pts, "spiral");
  auto c = [&](std::size_t input) { return set.canonical_of_input[input]; };
  Sdg g(set.size());
  Features f;
  std::vector<EdgeKey> bridges;
  for (auto* rings : {&torus_rings, &spiral_rings})
    for (int k = 0; k < kRings; ++k) {
      std::vector<std::size_t> cycle;
      for (std::size_t v : (*rings)[k]) cycle.push_back(c(v));
      for (int s = 0; s < kSides; ++s) g.add_edge(cycle[s], cycle[(s + 1) % kSides], 2);
      g.add_edge(c((*rings)[k][0]), c((*rings)[(k + 1) % kRings][0]), 1);  // along the tube
      f.rings.push_back(make_ring(set.points, cycle));
    }
  for (int k = 0; k < kRings; ++k) {
    bridges.push_back(edge_key(c(torus_rings[k][0]), c(spiral_rings[k][4])));  // outermost to innermost
    g.add_edge(bridges.back().first, bridges.back().second, 1);
  }
  const Params params;
  for (bool brute : {false, true}) {
    Trace trace(true);
    Clustering clustering;
    const Sdg sdg4 = step4_clustering({set, params, brute}, g, f, clustering, trace);
    for (const EdgeKey& b : bridges) CHECK_FALSE(sdg4.has_edge(b.first, b.second));
    CHECK(sdg4.edge_count() == g.edge_count() - bridges.size());
    CHECK(clustering.objects.with_edges == 2);
    CHECK(clustering.separated_rings.size() == bridges.size());
    std::size_t rule04 = 0;
    for (const Decision& d : trace.decisions()) rule04 += d.rule == "rule04_ring_clustering" && d.witness_kind == WitnessKind::kRings;
    CHECK(rule04 == bridges.size());
  }
}

TEST_CASE("Step 4 scenario (Fig. 6, spiral with inner torus) through Steps 1-3: Rule 4 separates the tubes",
          "[step4][scenario]") {
  // 24 meridian rings of 12 points on an inner torus tube (radius 1/4 around the unit circle)
  // and 24 rings on an outer tube (radius 1/5 around the circle of radius 1.9), each outer ring
  // turned by 0.05 rad. Steps 1-3 run for real: Step 2 closes every ring, Step 3 recognises them.
  std::vector<Point3> pts;
  for (int k = 0; k < 24; ++k) {
    const double u = 2 * kPi * k / 24;
    for (const auto& [centre, radius, turn] : {std::tuple{1.0, 0.25, 0.0}, std::tuple{1.9, 0.2, 0.05}})
      for (int s = 0; s < 12; ++s) {
        const double t = 2 * kPi * s / 12, w = centre + radius * std::cos(t);
        pts.push_back(testing::RandomPoints::point(w * std::cos(u + turn), w * std::sin(u + turn), radius * std::sin(t)));
      }
  }
  for (bool brute : {false, true}) {
    Upto3 r = run_upto3(pts, brute);
    CHECK(r.features.rings.size() == 48);
    std::vector<std::size_t> outer(r.set.size());
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Point3& p = r.set.points[i];
      outer[i] = p.x * p.x + p.y * p.y > Rational(9, 4) ? 1 : 0;
    }
    EdgeKey bridge;
    REQUIRE(longest_edge_between(r.set, r.sdg3, outer, bridge) >= 1);
    Trace trace(true);
    Clustering clustering;
    const Sdg sdg4 = step4_clustering({r.set, r.params, brute}, r.sdg3, r.features, clustering, trace);
    EdgeKey none;
    CHECK(longest_edge_between(r.set, sdg4, outer, none) == 0);
    CHECK(clustering.objects.with_edges == 2);
    for (const Decision& d : trace.decisions()) {
      if (d.rule == "objects") continue;
      CHECK(d.rule == "rule04_ring_clustering");  // every deletion is a torus-to-spiral bridge of Rule 4
      CHECK(outer[d.candidate[0]] != outer[d.candidate[1]]);
    }
    CHECK_FALSE(clustering.separated_rings.empty());
  }
}

TEST_CASE("Step 4 scenario (Fig. 5, cup): rim ring and inner ring in one plane stay connected", "[step4][scenario]") {
  // Rim: 16-gon of radius 2 in z = 0; inner ring: 12-gon of radius 1 around (1/10, 0, 0), same
  // plane; one edge joins them. Rule 4 condition 1 holds, condition 2 fails: kept. (Rule 3 does
  // not apply: the edge connects two rings.)
  std::vector<Point3> pts;
  std::vector<std::size_t> rim, inner;
  for (int s = 0; s < 16; ++s)
    rim.push_back(pts.size()), pts.push_back(testing::RandomPoints::point(2 * std::cos(2 * kPi * s / 16), 2 * std::sin(2 * kPi * s / 16), 0));
  for (int s = 0; s < 12; ++s)
    inner.push_back(pts.size()), pts.push_back(testing::RandomPoints::point(0.1 + std::cos(2 * kPi * s / 12), std::sin(2 * kPi * s / 12), 0));
  const PointSet set = make_point_set(pts, "cup");
  auto c = [&](std::size_t input) { return set.canonical_of_input[input]; };
  Sdg g(set.size());
  Features f;
  for (auto* ring : {&rim, &inner}) {
    std::vector<std::size_t> cycle;
    for (std::size_t v : *ring) cycle.push_back(c(v));
    for (std::size_t s = 0; s < cycle.size(); ++s) g.add_edge(cycle[s], cycle[(s + 1) % cycle.size()], 2);
    f.rings.push_back(make_ring(set.points, cycle));
  }
  const EdgeKey joint = edge_key(c(rim[0]), c(inner[0]));
  g.add_edge(joint.first, joint.second, 1);
  const Params params;
  const Rule04 rule04(params);
  REQUIRE(almost_perpendicular(f.rings[1].centroid - f.rings[0].centroid, f.rings[0].normal, rule04.def3));
  Trace trace(true);
  Clustering clustering;
  const Sdg sdg4 = step4_clustering({set, params, false}, g, f, clustering, trace);
  CHECK(sdg4.has_edge(joint.first, joint.second));
  CHECK(sdg4.edge_count() == g.edge_count());
  CHECK(clustering.objects.objects() == 1);
}

TEST_CASE("Step 4: every rule sees SDG(3), brute equals indexed, result independent of order", "[step4]") {
  for (int shape = 0; shape < 3; ++shape) {
    testing::RandomPoints random(100 + shape);
    const auto pts = shape == 0 ? random.sphere(350) : shape == 1 ? random.plane(350) : random.blobs(350);
    Upto3 r = run_upto3(pts);
    Trace t1, t2;
    Clustering c1, c2;
    const Sdg indexed = step4_clustering({r.set, r.params, false}, r.sdg3, r.features, c1, t1);
    const Sdg brute = step4_clustering({r.set, r.params, true}, r.sdg3, r.features, c2, t2);
    CHECK(indexed.edges() == brute.edges());
    CHECK(c1.separated_rings == c2.separated_rings);
    // The definition: an edge survives iff Rules 3 and 4 accept it in SDG(3).
    const FeatureIndex index(r.features, r.set.size());
    const Rule03 rule03(r.params);
    const Rule04 rule04(r.params);
    std::size_t deleted = 0;
    for (const EdgeKey& e : r.sdg3.edges()) {
      const bool keep = rule03_graph_clustering({r.set, r.params, true}, r.sdg3, index, e, rule03, nullptr).accepted &&
                        rule04_ring_clustering(r.set.points, index, e, rule04).accepted;
      CHECK(indexed.has_edge(e.first, e.second) == keep);
      deleted += !keep;
    }
    INFO("shape " << shape << ": deleted " << deleted);
    // Input order does not matter: reversed input gives the same canonical graph.
    std::vector<Point3> reversed(pts.rbegin(), pts.rend());
    Upto3 r2 = run_upto3(reversed);
    Trace t3;
    Clustering c3;
    CHECK(step4_clustering({r2.set, r2.params, false}, r2.sdg3, r2.features, c3, t3).edges() == indexed.edges());
  }
}
