#include "sdg/exact/length_predicates.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

#include <utility>
#include <vector>

using namespace sdg;

TEST_CASE("ClosedBall::contains is dist(q, centre)² <= |ab|², boundary included", "[exact][length]") {
  testing::RandomPoints random(3);
  std::vector<Point3> points = random.blobs(60, 1);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 3)) points.push_back(p);  // exact ties on the sphere
  const Rational hair(1, 1000000000000);
  points.push_back({2 + hair, 0, 0});
  points.push_back({2 - hair, 0, 0});
  std::size_t inside = 0, outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto pick = [&] { return std::size_t(random.integer(0, long(points.size()) - 1)); };
    std::size_t c = pick(), a = pick(), b = pick(), q = pick();
    if (i % 4 == 0) c = 60, a = 60, b = 62, q = 60 + std::size_t(random.integer(0, 28));  // grid: |ab| = 2
    const ClosedBall ball(points[c], points[a], points[b]);
    const bool plain = squared_distance(points[q], points[c]) <= squared_distance(points[a], points[b]);
    CHECK(ball.contains(points[q]) == plain);
    (plain ? inside : outside)++;
  }
  CHECK(inside > 300);
  CHECK(outside > 300);
}

TEST_CASE("compare_scaled_length_sum agrees with rational lengths, ties included", "[exact][length]") {
  // Segments whose lengths are rational (multiples of (3,4,0), (2,3,6), (1,2,2)
  // and the axes), so that k·|ab| and f·Σ|e| can be compared in plain rationals.
  testing::RandomPoints random(11);
  const std::vector<std::pair<Vector3, Rational>> unit = {
      {{3, 4, 0}, 5}, {{2, 3, 6}, 7}, {{1, 2, 2}, 3}, {{0, 0, 1}, 1}, {{-4, 0, 3}, 5}};
  for (int i = 0; i < 300; ++i) {
    std::vector<Point3> points;
    std::vector<Rational> lengths;
    const int count = int(random.integer(1, 6));
    for (int k = 0; k < count + 1; ++k) {
      const auto& [v, length] = unit[std::size_t(random.integer(0, long(unit.size()) - 1))];
      const Rational s = ratio(random.integer(1, 50), random.integer(1, 7));
      const Point3 start{ratio(random.integer(-9, 9), 3), ratio(random.integer(-9, 9), 5), 0};
      points.push_back(start);
      points.push_back({start.x + s * v.x, start.y + s * v.y, start.z + s * v.z});
      lengths.push_back(s * length);
    }
    const std::pair<std::size_t, std::size_t> ab{0, 1};
    std::vector<std::pair<std::size_t, std::size_t>> segments;
    Rational sum = 0;
    for (int k = 1; k <= count; ++k) {
      segments.push_back({std::size_t(2 * k), std::size_t(2 * k + 1)});
      sum += lengths[std::size_t(k)];
    }
    const Rational k = count;
    const Rational tie = k * lengths[0] / sum;  // k·|ab| = tie·Σ|e| exactly
    const Rational hair(1, 1000000000000);
    CHECK(compare_scaled_length_sum(points, ab, k, segments, tie) == CGAL::EQUAL);
    CHECK(compare_scaled_length_sum(points, ab, k, segments, tie + hair) == CGAL::SMALLER);
    CHECK(compare_scaled_length_sum(points, ab, k, segments, tie - hair) == CGAL::LARGER);
    const Rational f = ratio(random.integer(1, 40), 10);
    const Rational lhs = k * lengths[0], rhs = f * sum;
    const Comparison plain = lhs < rhs ? CGAL::SMALLER : lhs > rhs ? CGAL::LARGER : CGAL::EQUAL;
    CHECK(compare_scaled_length_sum(points, ab, k, segments, f) == plain);
  }
}

TEST_CASE("compare_scaled_length_sum decides irrational sums (√2 + √8 = 3√2)", "[exact][length]") {
  const std::vector<Point3> points = {{0, 0, 0}, {3, 3, 0}, {0, 0, 0}, {1, 1, 0}, {5, 5, 5}, {7, 7, 5}};
  // 1·|ab| = 3√2 against f·(√2 + 2√2).
  CHECK(compare_scaled_length_sum(points, {0, 1}, 1, {{2, 3}, {4, 5}}, 1) == CGAL::EQUAL);
  CHECK(compare_scaled_length_sum(points, {0, 1}, 1, {{2, 3}, {4, 5}}, Rational(999999, 1000000)) == CGAL::LARGER);
  CHECK(compare_scaled_length_sum(points, {0, 1}, 2, {{2, 3}, {4, 5}}, 2) == CGAL::EQUAL);
  CHECK(compare_scaled_length_sum(points, {0, 1}, 0, {}, 1) == CGAL::EQUAL);  // an empty sum against k = 0
}

TEST_CASE("longer and within_scaled_longer decide as the exact squared lengths do, ties included",
          "[exact][length]") {
  testing::RandomPoints random(5);
  std::vector<Point3> points = random.blobs(40, 1);
  for (const Point3& p : testing::RandomPoints::grid(3, 3, 3)) points.push_back(p);  // exact ties
  const Rational hair(1, 1000000000000);
  points.push_back({2 + hair, 0, 0});
  const auto pick = [&] { return points[std::size_t(random.integer(0, long(points.size()) - 1))]; };
  std::size_t longer_count = 0, ties = 0, within = 0, beyond = 0;
  for (int i = 0; i < 3000; ++i) {
    Point3 u = pick(), v = pick(), x = pick(), y = pick(), e = pick(), f = pick();
    if (i % 3 == 0) u = points[40], v = points[42], x = points[40], y = points[58];  // grid: |uv| = |xy| = 2
    if (i % 5 == 0) v = points.back(), u = points[40], x = points[40], y = points[42];  // 2 + hair against 2
    const Rational uv = squared_distance(u, v), xy = squared_distance(x, y);
    CHECK(longer(u, v, x, y) == (uv > xy));
    longer_count += uv > xy;
    ties += uv == xy;
    const Rational factor = i % 2 ? Rational(1) : Rational(3, 2);
    const bool exact = uv <= factor * factor * std::max(xy, squared_distance(e, f));
    CHECK(within_scaled_longer(u, v, factor, x, y, e, f) == exact);
    (exact ? within : beyond)++;
  }
  CHECK(longer_count > 300);
  CHECK(ties > 300);
  CHECK(within > 300);
  CHECK(beyond > 300);
}
