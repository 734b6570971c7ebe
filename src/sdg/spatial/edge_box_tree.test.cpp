// EdgeBoxTree: query() returns exactly the inserted edges whose boxes meet the
// query box (compared with a scan of all boxes), sorted, each edge once.
#include "sdg/spatial/edge_box_tree.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

namespace sdg {
namespace {

Box random_box(std::mt19937& random, double extent) {
  std::uniform_real_distribution<double> position(-1, 1), size(0, extent);
  Box b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = position(random);
    b.hi[k] = b.lo[k] + size(random);
  }
  return b;
}

TEST_CASE("EdgeBoxTree query equals a scan of every box", "[spatial]") {
  std::mt19937 random(7);
  EdgeBoxTree tree;
  std::vector<std::pair<EdgeKey, Box>> inserted;
  for (std::size_t i = 0; i < 2000; ++i) {
    // Boxes of very different sizes (as short and long edges give).
    const Box box = random_box(random, i % 100 == 0 ? 1.0 : 0.02);
    const EdgeKey edge{i / 2, i};  // some edges are inserted twice below
    tree.insert(edge, box);
    inserted.push_back({edge, box});
    if (i % 7 == 0) {
      const Box again = random_box(random, 0.05);
      tree.insert(edge, again);
      inserted.push_back({edge, again});
    }
  }
  for (int q = 0; q < 300; ++q) {
    const Box query = random_box(random, q % 10 == 0 ? 0.5 : 0.05);
    std::vector<EdgeKey> expected;
    for (const auto& [edge, box] : inserted)
      if (boxes_intersect(box, query)) expected.push_back(edge);
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    std::vector<EdgeKey> found{{999999, 999999}};  // query() appends
    tree.query(query, found);
    found.erase(found.begin());
    REQUIRE(found == expected);
  }
}

TEST_CASE("EdgeBoxTree built at once answers as one built by insertion", "[spatial]") {
  std::mt19937 random(11);
  std::vector<std::pair<EdgeKey, Box>> entries;
  EdgeBoxTree inserted;
  for (std::size_t i = 0; i < 1500; ++i) {
    entries.push_back({{i, i + 1}, random_box(random, i % 50 == 0 ? 0.8 : 0.03)});
    inserted.insert(entries.back().first, entries.back().second);
  }
  EdgeBoxTree bulk(entries);
  bulk.insert({5000, 5001}, Box{{0, 0, 0}, {0.1, 0.1, 0.1}});  // and it grows as the other
  inserted.insert({5000, 5001}, Box{{0, 0, 0}, {0.1, 0.1, 0.1}});
  for (int q = 0; q < 200; ++q) {
    const Box query = random_box(random, 0.1);
    std::vector<EdgeKey> a, b;
    bulk.query(query, a);
    inserted.query(query, b);
    REQUIRE(a == b);
  }
}

TEST_CASE("EdgeBoxTree counts touching boxes as meeting", "[spatial]") {
  EdgeBoxTree tree;
  tree.insert({0, 1}, Box{{0, 0, 0}, {1, 1, 1}});
  std::vector<EdgeKey> found;
  tree.query(Box{{1, 1, 1}, {2, 2, 2}}, found);  // one common corner
  REQUIRE(found == std::vector<EdgeKey>{{0, 1}});
  found.clear();
  tree.query(Box{{1.0000001, 0, 0}, {2, 1, 1}}, found);
  REQUIRE(found.empty());
}

TEST_CASE("EdgeBoxTree answers exactly for flat boxes", "[spatial]") {
  // Boxes of faces in the planes z = 0 and x = 0 (no volume): the tree sorts
  // them by thickened copies, but a box only near one is not reported.
  std::mt19937 random(13);
  std::uniform_real_distribution<double> position(-1, 1), size(0, 0.02);
  EdgeBoxTree tree(FlatBoxes::kThicken);
  std::vector<std::pair<EdgeKey, Box>> inserted;
  for (std::size_t i = 0; i < 3000; ++i) {
    Box b;
    for (int k = 0; k < 3; ++k) {
      b.lo[k] = position(random);
      b.hi[k] = b.lo[k] + size(random);
    }
    const int flat = i % 2 == 0 ? 2 : 0;
    b.lo[flat] = b.hi[flat] = 0;
    tree.insert({i, i}, b);
    inserted.push_back({{i, i}, b});
  }
  std::vector<EdgeKey> found;
  tree.query(Box{{-1, -1, 1e-3}, {1, 1, 2e-3}}, found);  // meets only the x = 0 boxes
  for (const EdgeKey& e : found) REQUIRE(e.first % 2 == 1);
  for (int q = 0; q < 300; ++q) {
    Box query;
    for (int k = 0; k < 3; ++k) {
      query.lo[k] = position(random) / 20;
      query.hi[k] = query.lo[k] + size(random);
    }
    std::vector<EdgeKey> expected;
    for (const auto& [edge, box] : inserted)
      if (boxes_intersect(box, query)) expected.push_back(edge);
    found.clear();
    tree.query(query, found);
    REQUIRE(found == expected);
  }
}

}  // namespace
}  // namespace sdg
