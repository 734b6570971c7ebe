#include "sdg/rules/rule10_triangle_intersection.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 10: intersections not counting common vertices and edges", "[rule10]") {
  const std::vector<Point3> pts = {
      {0, 0, 0},  {2, 0, 0},  {0, 2, 0},    // 0 1 2: a triangle in z = 0
      {0, 0, 1},  {Rational(1, 2), Rational(1, 2), -1}, {Rational(1, 2), Rational(1, 2), 1},  // 3 4 5
      {-2, 0, 0}, {0, -2, 0}, {1, 0, 0},    // 6 7 8
      {-1, -1, -1}, {Rational(1, 2), Rational(1, 2), 0}, {5, 5, 5}};  // 9 10 11
  const TriangleIntersection test(pts);
  SECTION("disjoint / piercing, no common vertex") {
    CHECK(test.intersect({0, 1, 2}, {3, 4, 5}));                 // 45 pierces the triangle
    CHECK_FALSE(test.intersect({0, 1, 2}, {3, 5, 11}));          // above it
  }
  SECTION("one common vertex") {
    CHECK_FALSE(test.intersect({0, 1, 2}, {0, 6, 7}));           // coplanar, opposite quadrant
    CHECK_FALSE(test.intersect({0, 1, 2}, {0, 3, 9}));           // only the corner in common
    CHECK(test.intersect({0, 1, 2}, {0, 4, 5}));                 // 45 passes through 012
    CHECK(test.intersect({0, 1, 2}, {0, 8, 9}));                 // 08 lies on the edge 01
  }
  SECTION("one common edge") {
    CHECK_FALSE(test.intersect({0, 1, 2}, {0, 1, 3}));           // a hinge at 90°
    CHECK_FALSE(test.intersect({0, 1, 2}, {0, 1, 7}));           // flat, other side
    CHECK(test.intersect({0, 1, 2}, {0, 1, 10}));                // flat, same side: folded
  }
  SECTION("brute and indexed agree and name the first face") {
    FaceSet faces(pts.size());
    FaceBoxTree tree;
    for (const Face& f : {Face{0, 6, 7}, Face{3, 4, 5}, Face{0, 1, 3}}) tree.insert(faces.add(f), triangle_box(pts, f));
    const Verdict brute = rule10_triangle_intersection_brute(faces, {0, 1, 2}, test);
    const EnclosedPoints enclosed(pts);
    const Verdict indexed = rule10_triangle_intersection_indexed(enclosed, faces, {0, 1, 2}, test, tree);
    CHECK_FALSE(brute.accepted);
    CHECK(brute.witness == std::vector<std::size_t>{3, 4, 5});
    CHECK(indexed.witness == brute.witness);
    CHECK(rule10_triangle_intersection_indexed(enclosed, faces, {2, 10, 11}, test, tree).accepted ==
          rule10_triangle_intersection_brute(faces, {2, 10, 11}, test).accepted);
  }
}

TEST_CASE("Rule 10: indexed equals brute on random triangles", "[rule10]") {
  testing::RandomPoints random(7);
  std::vector<Point3> pts;
  for (int i = 0; i < 60; ++i) pts.push_back(random.point(random.uniform(0, 3), random.uniform(0, 3), random.uniform(0, 3)));
  const TriangleIntersection test(pts);
  FaceSet faces(pts.size());
  FaceBoxTree tree;
  for (std::size_t i = 0; i + 2 < 30; i += 3) tree.insert(faces.add(canonical_face(i, i + 1, i + 2)), triangle_box(pts, canonical_face(i, i + 1, i + 2)));
  const EnclosedPoints enclosed(pts);
  int refused = 0;
  for (std::size_t i = 30; i + 2 < pts.size(); ++i) {
    const Face f = canonical_face(i, i + 1, i + 2);
    const Verdict b = rule10_triangle_intersection_brute(faces, f, test);
    const Verdict x = rule10_triangle_intersection_indexed(enclosed, faces, f, test, tree);
    CHECK(b.accepted == x.accepted);
    CHECK(b.witness == x.witness);
    refused += b.accepted ? 0 : 1;
  }
  CHECK(refused > 0);
}

TEST_CASE("Rule 10: the exact double route decides as the rational route", "[rule10]") {
  // Decimal coordinates (exact double images after scaling by 1000), most of
  // them on two planes, so that coplanar and touching pairs are common.
  std::vector<Point3> decimal;
  testing::RandomPoints random(5);
  for (int i = 0; i < 60; ++i)
    decimal.push_back({ratio(random.integer(-20, 20), 1000), ratio(random.integer(-20, 20), 1000),
                       i % 3 == 0 ? ratio(random.integer(-5, 5), 1000) : Rational(0)});
  std::sort(decimal.begin(), decimal.end(), lexicographically_less);
  decimal.erase(std::unique(decimal.begin(), decimal.end()), decimal.end());
  std::vector<Point3> with_huge_denominator = decimal;
  mpz_class three_41;
  mpz_ui_pow_ui(three_41.get_mpz_t(), 3, 41);
  with_huge_denominator.push_back({ratio(1, three_41), 0, 0});  // a denominator beyond 64 bits: no exact double image
  const TriangleIntersection fast(decimal), exact(decimal, TriangleIntersection::Route::lazy_exact);
  REQUIRE(fast.on_double_images());
  REQUIRE_FALSE(exact.on_double_images());
  REQUIRE_FALSE(TriangleIntersection(with_huge_denominator).on_double_images());
  const std::size_t n = decimal.size();
  std::size_t intersecting = 0;
  for (int k = 0; k < 20000; ++k) {
    std::size_t v[6];
    for (std::size_t& x : v) x = std::size_t(random.integer(0, int(n) - 1));
    // Share 0, 1 or 2 vertices now and then.
    if (k % 3 == 1) v[3] = v[0];
    if (k % 3 == 2) v[3] = v[0], v[4] = v[1];
    const Face f = canonical_face(v[0], v[1], v[2]), g = canonical_face(v[3], v[4], v[5]);
    if (f[0] == f[1] || f[1] == f[2] || g[0] == g[1] || g[1] == g[2] || f == g) continue;
    if (is_zero(cross(decimal[f[1]] - decimal[f[0]], decimal[f[2]] - decimal[f[0]])) ||
        is_zero(cross(decimal[g[1]] - decimal[g[0]], decimal[g[2]] - decimal[g[0]])))
      continue;  // the precondition: non-degenerate triangles
    const bool a = fast.intersect(f, g);
    REQUIRE(a == exact.intersect(f, g));
    intersecting += a;
  }
  CHECK(intersecting > 100);  // the sample exercises both answers
}
