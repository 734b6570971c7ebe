#include "sdg/core/edge_face_table.hpp"

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <utility>
#include <vector>

namespace {

std::vector<std::size_t> as_vector(sdg::FaceIdRange r) { return {r.begin(), r.end()}; }

}  // namespace

TEST_CASE("EdgeFaceTable: ids per edge in order of addition, either orientation") {
  sdg::EdgeFaceTable t;
  CHECK(t.ids(0, 1).empty());
  t.add(3, 7, 0);
  t.add(7, 3, 4);
  t.add(1, 2, 5);
  CHECK(as_vector(t.ids(3, 7)) == std::vector<std::size_t>{0, 4});
  CHECK(as_vector(t.ids(7, 3)) == std::vector<std::size_t>{0, 4});
  CHECK(t.ids(3, 7).front() == 0);
  CHECK(t.ids(3, 7)[1] == 4);
  CHECK(as_vector(t.ids(2, 1)) == std::vector<std::size_t>{5});
  CHECK(t.ids(3, 1).empty());
}

TEST_CASE("EdgeFaceTable: more than two faces at an edge, and undoing them") {
  sdg::EdgeFaceTable t;
  for (std::size_t id = 0; id < 5; ++id) t.add(2, 9, id);
  CHECK(as_vector(t.ids(2, 9)) == std::vector<std::size_t>{0, 1, 2, 3, 4});
  t.remove_last(9, 2);
  t.remove_last(2, 9);
  CHECK(as_vector(t.ids(2, 9)) == std::vector<std::size_t>{0, 1, 2});
  t.remove_last(2, 9);
  CHECK(as_vector(t.ids(2, 9)) == std::vector<std::size_t>{0, 1});
  t.add(2, 9, 7);  // a side list again (reused)
  CHECK(as_vector(t.ids(2, 9)) == std::vector<std::size_t>{0, 1, 7});
  t.remove_last(2, 9);
  t.remove_last(2, 9);
  t.remove_last(2, 9);
  CHECK(t.ids(2, 9).empty());
}

TEST_CASE("EdgeFaceTable: agrees with a map under random adds and LIFO removals across growth") {
  std::mt19937 random(7);
  sdg::EdgeFaceTable t;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> model;
  std::vector<std::pair<std::size_t, std::size_t>> added;
  std::size_t next_id = 0;
  for (int round = 0; round < 20000; ++round) {
    if (added.empty() || random() % 3 != 0) {
      std::size_t a = random() % 60, b = random() % 60;  // few points: many collisions, some edges with > 2 faces
      if (a == b) continue;
      t.add(a, b, next_id);
      model[{std::min(a, b), std::max(a, b)}].push_back(next_id);
      added.push_back({a, b});
      ++next_id;
    } else {
      const auto [a, b] = added.back();
      added.pop_back();
      t.remove_last(b, a);
      auto& ids = model[{std::min(a, b), std::max(a, b)}];
      ids.pop_back();
    }
  }
  for (std::size_t a = 0; a < 60; ++a)
    for (std::size_t b = a + 1; b < 60; ++b) {
      const auto it = model.find({a, b});
      const std::vector<std::size_t> expected = it == model.end() ? std::vector<std::size_t>{} : it->second;
      REQUIRE(as_vector(t.ids(a, b)) == expected);
    }
}
