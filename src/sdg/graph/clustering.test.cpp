#include "sdg/graph/clustering.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace sdg;

namespace {

// The reference: breadth-first search from each unlabelled vertex in
// increasing order, every vertex labelled with the start of its search.
std::vector<std::size_t> labels_by_search(const Sdg& g) {
  const std::size_t n = g.vertex_count();
  std::vector<std::size_t> label(n, n), queue;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] != n) continue;
    label[s] = s;
    queue.assign(1, s);
    for (std::size_t i = 0; i < queue.size(); ++i)
      for (std::size_t w : g.neighbours(queue[i]))
        if (label[w] == n) label[w] = s, queue.push_back(w);
  }
  return label;
}

}  // namespace

TEST_CASE("component_labels and count_objects", "[graph]") {
  Sdg g(6);
  g.add_edge(0, 2, 1);
  g.add_edge(2, 4, 1);
  g.add_edge(1, 3, 1);
  const auto label = component_labels(g);
  CHECK(label == std::vector<std::size_t>{0, 1, 0, 1, 0, 5});
  const ObjectCount c = count_objects(g);
  CHECK(c.with_edges == 2);
  CHECK(c.isolated_points == 1);
  CHECK(c.objects() == 3);
}

TEST_CASE("component_labels: the smallest vertex of each component, as a search from every vertex finds them",
          "[graph]") {
  std::mt19937 random(7);
  for (int round = 0; round < 50; ++round) {
    const std::size_t n = 1 + random() % 60;
    Sdg g(n);
    const std::size_t edges = random() % (n + 10);
    for (std::size_t k = 0; k < edges; ++k) {
      const std::size_t a = random() % n, b = random() % n;
      if (a != b) g.add_edge(a, b, 1);
    }
    const std::vector<std::size_t> label = component_labels(g);
    CHECK(label == labels_by_search(g));
    ObjectCount expected;
    for (std::size_t v = 0; v < n; ++v)
      if (label[v] == v) ++(g.degree(v) == 0 ? expected.isolated_points : expected.with_edges);
    CHECK(count_objects(g).with_edges == expected.with_edges);
    CHECK(count_objects(g).isolated_points == expected.isolated_points);
  }
}
