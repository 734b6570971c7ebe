#include "sdg/steps/step1_emst.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/testing/random_points.hpp"
#include "sdg/testing/unsorted_point_set.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <random>

using namespace sdg;

namespace {

Sdg emst(const PointSet& set, bool brute) {
  const Params params;
  Trace trace;
  return step1_emst({set, params, brute}, trace);
}

bool is_spanning_tree(const Sdg& g) {
  const std::size_t n = g.vertex_count();
  if (g.edge_count() + 1 != n) return false;
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto find = [&](std::size_t v) { while (parent[v] != v) v = parent[v] = parent[parent[v]]; return v; };
  for (const auto& [a, b] : g.edges()) {
    const std::size_t ra = find(a), rb = find(b);
    if (ra == rb) return false;  // a cycle
    parent[ra] = rb;
  }
  return true;
}

Rational total_squared_length(const PointSet& set, const Sdg& g) {
  Rational sum = 0;
  for (const auto& [a, b] : g.edges()) sum += squared_distance(set.points[a], set.points[b]);
  return sum;
}

void check_indexed_equals_brute(const std::vector<Point3>& points) {
  const PointSet set = make_point_set(points, "test");
  const Sdg indexed = emst(set, false), brute = emst(set, true);
  CHECK(is_spanning_tree(indexed));
  CHECK(indexed.edges() == brute.edges());
}

}  // namespace

TEST_CASE("Step 1: Delaunay+Kruskal equals brute-force Prim on random sets", "[step1]") {
  testing::RandomPoints random(42);
  check_indexed_equals_brute(random.sphere(400));
  check_indexed_equals_brute(random.plane(300));
  check_indexed_equals_brute(random.blobs(300));
}

TEST_CASE("Step 1: grids with many equal lengths agree edge for edge", "[step1]") {
  check_indexed_equals_brute(testing::RandomPoints::grid(7, 7, 1));
  check_indexed_equals_brute(testing::RandomPoints::grid(5, 5, 5));
  check_indexed_equals_brute(testing::RandomPoints::grid(30, 1, 1));
}

TEST_CASE("Step 1: collinear and coplanar input", "[step1]") {
  testing::RandomPoints random(7);
  check_indexed_equals_brute(random.collinear(200));
  check_indexed_equals_brute({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  check_indexed_equals_brute({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});  // cocircular: ties by index
}

TEST_CASE("Step 1: the tree is a spanning tree of minimal total length", "[step1]") {
  testing::RandomPoints random(3);
  const PointSet set = make_point_set(random.sphere(60), "test");
  const Sdg tree = emst(set, false);
  REQUIRE(is_spanning_tree(tree));
  // Exchange argument: replacing any tree edge by any non-tree edge that
  // reconnects the two parts never gives a strictly smaller total (squared
  // lengths are monotone in length, so the pair comparison suffices).
  const auto edges = tree.edges();
  for (const auto& removed : edges) {
    Sdg cut = tree;
    cut.remove_edge(removed.first, removed.second);
    std::vector<int> side(set.size(), -1);
    std::vector<std::size_t> stack = {removed.first};
    side[removed.first] = 0;
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (std::size_t w : cut.neighbours(v))
        if (side[w] < 0) side[w] = 0, stack.push_back(w);
    }
    const Rational removed_length = squared_distance(set.points[removed.first], set.points[removed.second]);
    for (std::size_t a = 0; a < set.size(); ++a)
      for (std::size_t b = 0; b < set.size(); ++b)
        if (side[a] == 0 && side[b] < 0) REQUIRE(squared_distance(set.points[a], set.points[b]) >= removed_length);
  }
  CHECK(total_squared_length(set, tree) > 0);
}

TEST_CASE("Step 1: the EMST does not depend on the order of the points", "[step1]") {
  testing::RandomPoints random(11);
  const PointSet sorted = make_point_set(random.sphere(300), "sorted");
  // Step 1 fed the same points unsorted (another index for each point): the
  // same tree, edge for edge, once indices are mapped back.
  std::vector<std::size_t> order(sorted.size());  // unsorted index i holds sorted point order[i]
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 shuffler(5);
  std::shuffle(order.begin(), order.end(), shuffler);
  std::vector<Point3> shuffled;
  for (std::size_t i : order) shuffled.push_back(sorted.points[i]);
  const PointSet unsorted = testing::unsorted_point_set(shuffled);
  for (bool brute : {false, true}) {
    std::vector<EdgeKey> mapped_back;
    for (const auto& [a, b] : emst(unsorted, brute).edges()) mapped_back.push_back(edge_key(order[a], order[b]));
    std::sort(mapped_back.begin(), mapped_back.end());
    CHECK(mapped_back == emst(sorted, false).edges());
  }
}

TEST_CASE("Step 1: the trace records every Kruskal decision", "[step1]") {
  const PointSet set = make_point_set(testing::RandomPoints::grid(3, 3, 1), "grid");
  const Params params;
  Trace trace(true);
  const Sdg tree = step1_emst({set, params, false}, trace);
  std::size_t accepted = 0;
  for (const Decision& d : trace.decisions()) accepted += d.accepted;
  CHECK(accepted == tree.edge_count());
  CHECK(trace.decisions().front().rule == "emst");
}
