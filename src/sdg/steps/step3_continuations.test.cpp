#include "sdg/steps/step3_continuations.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace sdg;

// The components must be the classes of mutual reachability, whatever
// algorithm computes them: checked against the transitive closure.
TEST_CASE("Step 3: the continuation components are the mutual reachability classes", "[step3]") {
  std::mt19937 random(5);
  for (int round = 0; round < 40; ++round) {
    const std::size_t n = 3 + random() % 12;
    Sdg g(n);
    for (std::size_t k = 0, m = random() % (3 * n); k < m; ++k) {
      const std::size_t a = random() % n, b = random() % n;
      if (a != b) g.add_edge(a, b, 1);
    }
    const unsigned salt = random();
    const Continuations c(g, [&](std::size_t u, std::size_t v, std::size_t w) {
      return (u * 31 + v * 17 + w * 7 + salt) % 3 != 0;
    });
    const ContinuationComponents components(c);
    const std::size_t nodes = components.first.back();
    // reach[x][y]: y reachable from x in zero or more arcs.
    std::vector<std::vector<char>> reach(nodes, std::vector<char>(nodes, 0));
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t k = 0; k < c.nb[v].size(); ++k) {
        const std::size_t x = components.node(c, c.nb[v][k], v);
        reach[x][x] = 1;
        for (std::size_t w : c.next[v][k]) reach[x][components.node(c, v, w)] = 1;
      }
    for (std::size_t m = 0; m < nodes; ++m)
      for (std::size_t x = 0; x < nodes; ++x)
        if (reach[x][m])
          for (std::size_t y = 0; y < nodes; ++y)
            if (reach[m][y]) reach[x][y] = 1;
    std::vector<std::size_t> size(components.size.size(), 0);
    for (std::size_t x = 0; x < nodes; ++x) {
      ++size[components.component[x]];
      for (std::size_t y = 0; y < nodes; ++y)
        CHECK((components.component[x] == components.component[y]) == (reach[x][y] && reach[y][x]));
    }
    CHECK(size == components.size);
    // A single-cycle component: each node has one successor inside, its head.
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t k = 0; k < c.nb[v].size(); ++k) {
        const std::size_t x = components.node(c, c.nb[v][k], v);
        if (!components.single_cycle[components.component[x]]) continue;
        std::size_t inside = 0, head = 0;
        for (std::size_t w : c.next[v][k]) {
          const std::size_t y = components.node(c, v, w);
          if (components.component[y] == components.component[x]) ++inside, head = y;
        }
        CHECK(inside == 1);
        CHECK(components.head[x] == head);
      }
  }
}
