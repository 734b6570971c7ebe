#include "sdg/steps/step4_spike_objects.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

// A chain of `n` points spaced 1 along x from x0, its edges added to g.
void chain(std::vector<Point3>& pts, Sdg& g, long x0, int n) {
  for (int k = 0; k < n; ++k) {
    pts.push_back({x0 + k, 0, 0});
    if (k > 0) g.add_edge(pts.size() - 2, pts.size() - 1, 1);
  }
}

}  // namespace

TEST_CASE("Step 4, step4_spike_objects: a part within reach of the cutting edge is a spike and keeps its edge", "[step4][readings]") {
  std::vector<Point3> pts;
  Sdg g(9);
  chain(pts, g, 0, 6);  // 0..5
  pts.push_back({9, 0, 0});                                       // 6, at 4 from 5
  pts.push_back({9, Rational(1, 100), 0});                        // 7
  pts.push_back({9, 0, Rational(1, 100)});                        // 8
  g.add_edge(5, 6, 1), g.add_edge(6, 7, 1), g.add_edge(6, 8, 1);
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, 6}}) == std::vector<bool>{true});
  // Only the spike end's part is judged: 0..5 reaches beyond |56| = 4 from 5.
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, 5}}) == std::vector<bool>{false});
  // No spike end (Rule 3 failing at both ends) and both parts of three points or more: deleted.
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, std::nullopt}}) == std::vector<bool>{false});
  // Rule 4's deletions are never judged.
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, false, 6}}) == std::vector<bool>{false});
}

TEST_CASE("Step 4, step4_spike_objects: a part of one or two points is no object and keeps its edge", "[step4][readings]") {
  std::vector<Point3> pts;
  Sdg g(8);
  chain(pts, g, 0, 6);       // 0..5
  pts.push_back({20, 0, 0});  // 6, far beyond 5: Rule 3 fails at both ends
  g.add_edge(5, 6, 1);
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, std::nullopt}}) == std::vector<bool>{true});
  pts.push_back({21, 0, 0});  // 7: a part of two points
  g.add_edge(6, 7, 1);
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, std::nullopt}}) == std::vector<bool>{true});
  // A third point makes a part that can hold a triangle: an object, deleted.
  pts.push_back({21, 1, 0});
  Sdg h(9);
  for (const EdgeKey& e : g.edges()) h.add_edge(e.first, e.second, 1);
  h.add_edge(7, 8, 1);
  CHECK(spike_edges_kept(pts, h, {{{5, 6}, true, std::nullopt}}) == std::vector<bool>{false});
}

TEST_CASE("Step 4, step4_spike_objects: two objects that reach beyond the gap stay apart", "[step4][readings]") {
  std::vector<Point3> pts;
  Sdg g(12);
  chain(pts, g, 0, 6);   // 0..5
  chain(pts, g, 9, 6);   // 6..11, at 4 from 5, reaching 9 beyond 6
  g.add_edge(5, 6, 1);
  CHECK(spike_edges_kept(pts, g, {{{5, 6}, true, 6}}) == std::vector<bool>{false});
  // The reach is closed: a part whose farthest point lies exactly |ab| from b is within it.
  // (The part at 0, 0 4 5, has three points: not too small to be an object.)
  std::vector<Point3> q = {{0, 0, 0}, {4, 0, 0}, {8, 0, 0}, {4, 4, 0}, {-5, 0, 0}, {-10, 0, 0}};
  Sdg h(6);
  h.add_edge(0, 1, 1), h.add_edge(1, 2, 1), h.add_edge(1, 3, 1), h.add_edge(0, 4, 1), h.add_edge(4, 5, 1);
  CHECK(spike_edges_kept(q, h, {{{0, 1}, true, 1}}) == std::vector<bool>{true});
  q[2] = {Rational(8001, 1000), 0, 0};  // now 4.001 from 1
  CHECK(spike_edges_kept(q, h, {{{0, 1}, true, 1}}) == std::vector<bool>{false});
}
