#include "sdg/graph/face_orientation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <queue>
#include <random>
#include <set>
#include <vector>

using namespace sdg;

namespace {

bool runs(const Face& f, std::size_t u, std::size_t v) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == u && f[(k + 1) % 3] == v) return true;
  return false;
}

// The search as Step 7's mesh topology wrote it by hand before it moved to
// Boost.Graph (a queue, the edges of each face in its turned corner order):
// the reference the result must not leave.
FaceOrientation hand_written(const std::vector<Face>& faces) {
  FaceOrientation t;
  t.oriented = faces;
  FacesAtEdges at_edge = faces_at_edges(faces);
  std::vector<bool> seen(faces.size(), false);
  t.component_of_face.assign(faces.size(), 0);
  for (std::size_t start = 0; start < faces.size(); ++start) {
    if (seen[start]) continue;
    const std::size_t component = t.components++;
    bool orientable = true;
    std::queue<std::size_t> queue;
    queue.push(start);
    seen[start] = true;
    while (!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop();
      t.component_of_face[f] = component;
      for (int k = 0; k < 3; ++k) {
        const std::size_t u = t.oriented[f][k], v = t.oriented[f][(k + 1) % 3];
        const auto& ids = at_edge[edge_key(u, v)];
        for (std::size_t g : ids) {
          if (g == f) continue;
          if (ids.size() != 2) {
            if (!seen[g]) seen[g] = true, queue.push(g);
            continue;
          }
          if (!seen[g]) {
            if (runs(t.oriented[g], u, v)) std::swap(t.oriented[g][0], t.oriented[g][1]);
            seen[g] = true;
            queue.push(g);
          } else if (runs(t.oriented[g], u, v)) {
            orientable = false;
          }
        }
      }
    }
    t.orientable.push_back(orientable);
  }
  return t;
}

FaceOrientation orient(const std::vector<Face>& faces) { return orient_faces(faces, faces_at_edges(faces)); }

// A strip of n quadrilaterals (2n triangles) closed with a half twist (Möbius) or without (annulus).
std::vector<Face> strip(std::size_t n, bool twist) {
  std::vector<Face> faces;
  auto top = [&](std::size_t i) { return i % n; };
  auto bottom = [&](std::size_t i) { return n + i % n; };
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t a = top(i), b = bottom(i), c = top(i + 1), d = bottom(i + 1);
    if (twist && i + 1 == n) std::swap(c, d);
    Face f1{a, b, c}, f2{b, d, c};
    std::sort(f1.begin(), f1.end());
    std::sort(f2.begin(), f2.end());
    faces.push_back(f1);
    faces.push_back(f2);
  }
  return faces;
}

}  // namespace

TEST_CASE("orient_faces: an annulus is orientable, a Möbius strip has a fold", "[graph][orientation]") {
  const FaceOrientation annulus = orient(strip(8, false));
  CHECK(annulus.components == 1);
  CHECK(annulus.orientable == std::vector<bool>{true});
  CHECK(annulus.folds.empty());
  const FaceOrientation mobius = orient(strip(8, true));
  CHECK(mobius.components == 1);
  CHECK(mobius.orientable == std::vector<bool>{false});
  CHECK(mobius.folds.size() == 1);
  // Consistent everywhere but at the fold: every other edge with two faces is run both ways.
  for (const auto& [e, ids] : faces_at_edges(mobius.oriented)) {
    if (ids.size() != 2 || std::binary_search(mobius.folds.begin(), mobius.folds.end(), e)) continue;
    CHECK(runs(mobius.oriented[ids[0]], e.first, e.second) != runs(mobius.oriented[ids[1]], e.first, e.second));
  }
}

TEST_CASE("orient_faces: the same orientation, components and orientability as the hand-written search",
          "[graph][orientation]") {
  std::mt19937 random(7);
  std::vector<std::vector<Face>> cases = {strip(5, true), strip(12, true), strip(12, false)};
  for (int k = 0; k < 300; ++k) {  // random triangles on few points: folds, edges with three faces, several pieces
    std::uniform_int_distribution<std::size_t> point(0, 5 + std::size_t(k % 6));
    std::set<Face> faces;
    const std::size_t want = 4 + std::size_t(k % 15);
    while (faces.size() < want) {
      Face f{point(random), point(random), point(random)};
      std::sort(f.begin(), f.end());
      if (f[0] != f[1] && f[1] != f[2]) faces.insert(f);
    }
    std::vector<Face> list(faces.begin(), faces.end());
    std::shuffle(list.begin(), list.end(), random);
    cases.push_back(list);
  }
  std::size_t non_orientable = 0;
  for (const std::vector<Face>& faces : cases) {
    const FaceOrientation expected = hand_written(faces), got = orient(faces);
    CHECK(got.oriented == expected.oriented);
    CHECK(got.component_of_face == expected.component_of_face);
    CHECK(got.components == expected.components);
    CHECK(got.orientable == expected.orientable);
    non_orientable += std::count(got.orientable.begin(), got.orientable.end(), false);
  }
  CHECK(non_orientable > 50);  // the cases exercise the folds
}
