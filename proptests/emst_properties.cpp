// Step 1 properties: the indexed EMST equals the brute-force EMST, is a
// spanning tree of minimal total length, and does not depend on the input
// order, exact translations, scalings or rotations (up to the relabelling).
#include "generators.hpp"
#include "transforms.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/steps/step1_emst.hpp"
#include "sdg/testing/unsorted_point_set.hpp"

#include <rapidcheck/catch.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace sdg;
using namespace sdg::proptest;

namespace {

Sdg emst(const PointSet& set, bool brute) {
  const Params params;
  Trace trace;
  return step1_emst({set, params, brute}, trace);
}

// The EMST as pairs of input indices (relabelling-free), sorted.
std::vector<EdgeKey> emst_by_input_index(const std::vector<Point3>& points) {
  const PointSet set = make_point_set(points, "property");
  std::vector<EdgeKey> out;
  for (const auto& [a, b] : emst(set, false).edges()) out.push_back(edge_key(set.input_index[a], set.input_index[b]));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Rational> sorted_squared_lengths(const std::vector<Point3>& points, const std::vector<EdgeKey>& edges) {
  std::vector<Rational> out;
  for (const auto& [a, b] : edges) out.push_back(squared_distance(points[a], points[b]));
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Point3> distinct(std::vector<Point3> points) {
  std::sort(points.begin(), points.end(), lexicographically_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace

TEST_CASE("Step 1 properties", "[proptest][step1]") {
  rc::prop("the indexed EMST equals the brute-force EMST", [] {
    const PointSetCase c = *point_set_case();
    RC_PRE(distinct(c.points).size() >= 3);
    const PointSet set = make_point_set(c.points, "property");
    RC_ASSERT(emst(set, false).edges() == emst(set, true).edges());
  });

  rc::prop("the EMST is a spanning tree whose every non-tree pair is no shorter than the tree path's longest edge",
           [] {
             const PointSetCase c = *point_set_case(120);
             RC_PRE(distinct(c.points).size() >= 3);
             const PointSet set = make_point_set(c.points, "property");
             const Sdg tree = emst(set, false);
             RC_ASSERT(tree.edge_count() + 1 == set.size());
             // Cycle property, checked for every pair: the longest edge on the tree path
             // between p and q is no longer than pq (this characterises minimum spanning trees).
             const std::size_t n = set.size();
             for (std::size_t p = 0; p < n; ++p) {
               std::vector<Rational> longest(n, Rational(-1));  // longest edge on the path p..v
               std::vector<bool> seen(n, false);
               std::vector<std::size_t> stack = {p};
               seen[p] = true;
               longest[p] = 0;
               while (!stack.empty()) {
                 const std::size_t v = stack.back();
                 stack.pop_back();
                 for (std::size_t w : tree.neighbours(v)) {
                   if (seen[w]) continue;
                   seen[w] = true;
                   longest[w] = std::max(longest[v], squared_distance(set.points[v], set.points[w]));
                   stack.push_back(w);
                 }
               }
               for (std::size_t q = 0; q < n; ++q) {
                 RC_ASSERT(seen[q]);  // connected
                 RC_ASSERT(longest[q] <= squared_distance(set.points[p], set.points[q]));
               }
             }
           });

  rc::prop("permuting the input gives the same EMST up to the relabelling", [] {
    const PointSetCase c = *point_set_case();
    RC_PRE(distinct(c.points).size() >= 3 && distinct(c.points).size() == c.points.size());
    const auto permutation = *rc::gen::arbitrary<std::uint64_t>();
    std::vector<std::size_t> order(c.points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::mt19937_64 engine(permutation);
    std::shuffle(order.begin(), order.end(), engine);
    std::vector<Point3> shuffled;
    for (std::size_t i : order) shuffled.push_back(c.points[i]);
    std::vector<EdgeKey> relabelled;
    for (const auto& [a, b] : emst_by_input_index(shuffled)) relabelled.push_back(edge_key(order[a], order[b]));
    std::sort(relabelled.begin(), relabelled.end());
    RC_ASSERT(relabelled == emst_by_input_index(c.points));
  });

  // make_point_set sorts, so the property above sees identical data; here
  // Step 1 gets the points unsorted (indices = shuffled input positions).
  rc::prop("Step 1 fed unsorted points: the same tree without length ties, the same lengths always", [] {
    const PointSetCase c = *point_set_case(250);
    const std::vector<Point3> points = distinct(c.points);
    RC_PRE(points.size() >= 3);
    std::vector<std::size_t> order(points.size());  // shuffled[i] = points[order[i]]
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::mt19937_64 engine(*rc::gen::arbitrary<std::uint64_t>());
    std::shuffle(order.begin(), order.end(), engine);
    std::vector<Point3> shuffled;
    for (std::size_t i : order) shuffled.push_back(points[i]);
    const PointSet sorted = make_point_set(points, "sorted");  // points are sorted: indices unchanged
    const std::vector<EdgeKey> base = emst(sorted, false).edges();
    std::vector<EdgeKey> mapped_back;
    for (const auto& [a, b] : emst(testing::unsorted_point_set(shuffled), false).edges())
      mapped_back.push_back(edge_key(order[a], order[b]));
    std::sort(mapped_back.begin(), mapped_back.end());
    RC_ASSERT(sorted_squared_lengths(points, mapped_back) == sorted_squared_lengths(points, base));
    if (all_pair_lengths_distinct(points)) RC_ASSERT(mapped_back == base);
  });

  rc::prop("exact translations and positive scalings give the same EMST (ties included)", [] {
    const PointSetCase c = *point_set_case();
    RC_PRE(distinct(c.points).size() >= 3);
    const Vector3 t{*small_rational(), *small_rational(), *small_rational()};
    Rational s = *small_rational();
    RC_PRE(s != 0);
    s = abs(s);
    const auto base = emst_by_input_index(c.points);
    RC_ASSERT(emst_by_input_index(translated(c.points, t)) == base);
    RC_ASSERT(emst_by_input_index(scaled(c.points, s)) == base);
  });

  rc::prop("exact rotations give the same EMST when lengths have no ties, the same lengths always", [] {
    const PointSetCase c = *point_set_case(150);
    RC_PRE(distinct(c.points).size() >= 3 && distinct(c.points).size() == c.points.size());
    const Rational w = *small_rational(), a = *small_rational(), b = *small_rational(), d = *small_rational();
    RC_PRE(w != 0 || a != 0 || b != 0 || d != 0);
    const std::vector<Point3> turned = rotated(c.points, rotation_from_quaternion(w, a, b, d));
    const auto base = emst_by_input_index(c.points), moved = emst_by_input_index(turned);
    // Every minimum spanning tree has the same multiset of edge lengths.
    RC_ASSERT(sorted_squared_lengths(turned, moved) == sorted_squared_lengths(c.points, base));
    // The canonical tie-break (lexicographic order) is not rotation-invariant; without ties it is not needed.
    if (all_pair_lengths_distinct(c.points)) RC_ASSERT(moved == base);
  });
}
