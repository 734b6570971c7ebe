#include "sdg/defs/def5_optimal_triangulation.hpp"

#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>
#include <mpfr.h>

#include <array>
#include <cmath>
#include <map>

using namespace sdg;

namespace {

const double kPi = 3.14159265358979323846;

// Every admissible completion by plain subset enumeration, independent of the
// search: subsets of the non-degenerate triangles p x y (not kept), valid when
// every edge px has at most two triangles and no two triangles intersect.
// Returns the optimal angles and, per pair, whether an optimal subset contains it.
struct Enumerated {
  std::vector<ExactAngle> storage;
  std::vector<const ExactAngle*> best;
  std::vector<std::pair<std::size_t, std::size_t>> in_optimum;
};

Enumerated enumerate_subsets(const std::vector<Point3>& pts, std::size_t p, const std::vector<std::size_t>& n,
                             const std::vector<EdgeKey>& kept) {
  const TriangleIntersection test(pts);
  std::vector<EdgeKey> all = kept, free;
  for (std::size_t i = 0; i < n.size(); ++i)
    for (std::size_t j = i + 1; j < n.size(); ++j) {
      const EdgeKey e{n[i], n[j]};
      if (std::find(kept.begin(), kept.end(), e) != kept.end()) continue;
      if (is_zero(cross(pts[n[i]] - pts[p], pts[n[j]] - pts[p]))) continue;
      free.push_back(e);
    }
  REQUIRE(free.size() <= 20);
  Enumerated out;
  std::vector<std::vector<const ExactAngle*>> values;
  std::vector<std::vector<EdgeKey>> sets;
  out.storage.reserve(std::size_t(1) << 22);
  for (std::uint64_t mask = 0; mask < (std::uint64_t(1) << free.size()); ++mask) {
    std::vector<EdgeKey> tri = kept;
    for (std::size_t k = 0; k < free.size(); ++k)
      if (mask >> k & 1) tri.push_back(free[k]);
    std::map<std::size_t, std::vector<std::size_t>> link;
    bool ok = true;
    for (const auto& [x, y] : tri) {
      link[x].push_back(y), link[y].push_back(x);
      if (link[x].size() > 2 || link[y].size() > 2) ok = false;
    }
    for (std::size_t i = 0; ok && i < tri.size(); ++i)
      for (std::size_t j = i + 1; ok && j < tri.size(); ++j)
        if (test.intersect(canonical_face(p, tri[i].first, tri[i].second), canonical_face(p, tri[j].first, tri[j].second)))
          ok = false;
    if (!ok) continue;
    std::vector<const ExactAngle*> value;
    for (const auto& [x, ys] : link)
      if (ys.size() == 2) {
        const Vector3 px = pts[x] - pts[p];
        out.storage.push_back(make_exact_angle(cross(px, pts[ys[0]] - pts[p]), cross(px, pts[ys[1]] - pts[p])));
        value.push_back(&out.storage.back());
      }
    values.push_back(value);
    sets.push_back(tri);
  }
  std::size_t best = 0;
  for (std::size_t k = 1; k < values.size(); ++k)
    if (compare_angle_sums(values[k], values[best]) == CGAL::LARGER) best = k;
  out.best = values[best];
  for (std::size_t k = 0; k < values.size(); ++k)
    if (compare_angle_sums(values[k], out.best) == CGAL::EQUAL)
      for (const EdgeKey& e : sets[k])
        if (std::find(kept.begin(), kept.end(), e) == kept.end()) out.in_optimum.push_back(e);
  std::sort(out.in_optimum.begin(), out.in_optimum.end());
  out.in_optimum.erase(std::unique(out.in_optimum.begin(), out.in_optimum.end()), out.in_optimum.end());
  return out;
}

// p = point 0 and d neighbours around it: a bumpy fan (surface-like) or a random cloud.
std::vector<Point3> neighbourhood(testing::RandomPoints& random, std::size_t d, bool cloud) {
  std::vector<Point3> pts{{0, 0, 0}};
  for (std::size_t i = 0; i < d; ++i) {
    if (cloud) {
      pts.push_back(random.point(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)));
    } else {
      const double t = (double(i) + random.uniform(0.1, 0.9)) * 2 * kPi / double(d);
      pts.push_back(random.point(std::cos(t), std::sin(t), random.uniform(-0.3, 0.3)));
    }
  }
  return pts;
}

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> r;
  for (std::size_t i = from; i < to; ++i) r.push_back(i);
  return r;
}

}  // namespace

TEST_CASE("Definition 5: the paper's Fig. 12 (a, b, c collinear, a sharp edge)", "[def5]") {
  // a = 0 with b, c on the x axis (the sharp edge b a c), d in the plane z = 0, e in y = 0.
  const std::vector<Point3> pts = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TriangleIntersection test(pts);
  const EnclosedPoints enclosed(pts);
  TriangulationAroundPoint fan(enclosed, 0, {1, 2, 3, 4}, test);
  // The optimal triangulation: abd, acd (flat at ad), abe, ace (flat at ae), 90° at ab and ac.
  for (const auto& [x, y] : {EdgeKey{1, 3}, EdgeKey{2, 3}, EdgeKey{1, 4}, EdgeKey{2, 4}}) {
    CHECK(fan.in_optimal_triangulation(x, y));
    CHECK(fan.in_optimal_triangulation_exhaustive(x, y));
  }
  CHECK_FALSE(fan.in_optimal_triangulation(3, 4));  // dae, the triangle across the sharp edge
  CHECK_FALSE(fan.in_optimal_triangulation_exhaustive(3, 4));
  CHECK_FALSE(fan.in_optimal_triangulation(1, 2));  // abc is degenerate
  double lo, hi;
  enclose_angle_sum(fan.optimum(), lo, hi);
  CHECK(lo <= 3 * kPi);  // 180 + 180 + 90 + 90 = 540°
  CHECK(3 * kPi <= hi + 1e-15);
  CHECK(hi - lo < 1e-12);
  // With abe kept, the rest of the optimum is still reachable; with dae kept, abd is not optimal any more.
  fan.set_kept({{1, 4}});
  CHECK(fan.in_optimal_triangulation(1, 3));
  CHECK_FALSE(fan.in_optimal_triangulation(3, 4));
}

TEST_CASE("Definition 5: excluded triangles are no way to complete (reading def5_completion)", "[def5][readings]") {
  // Fig. 12 again. Without abe, ace and acd, the best completion is abd, ade
  // (90° at ad) and dae, across the sharp edge, becomes optimal.
  const std::vector<Point3> pts = {{0, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TriangleIntersection test(pts);
  const EnclosedPoints enclosed(pts);
  TriangulationAroundPoint fan(enclosed, 0, {1, 2, 3, 4}, test);
  fan.set_excluded({{1, 4}, {2, 4}, {2, 3}});
  CHECK(fan.in_optimal_triangulation(3, 4));
  CHECK(fan.in_optimal_triangulation_exhaustive(3, 4));
  CHECK_FALSE(fan.in_optimal_triangulation(1, 4));  // excluded: not admissible
  CHECK_FALSE(fan.in_optimal_triangulation_exhaustive(1, 4));
  // Without abe and ace only, abd and acd (flat at ad, 180°) still beat abd, ade (90°).
  fan.set_excluded({{1, 4}, {2, 4}});
  CHECK_FALSE(fan.in_optimal_triangulation(3, 4));
  CHECK_FALSE(fan.in_optimal_triangulation_exhaustive(3, 4));
  // The exclusions survive a new kept set, and an empty set restores the paper's Fig. 12.
  fan.set_kept({{1, 3}});
  CHECK_FALSE(fan.in_optimal_triangulation(1, 4));
  fan.set_excluded({});
  CHECK(fan.in_optimal_triangulation(1, 4));
  CHECK_FALSE(fan.in_optimal_triangulation(3, 4));
}

TEST_CASE("Definition 5: a flat fan ties exactly, every closing triangle is optimal", "[def5]") {
  // A square fan in z = 0: p = 0 and its four neighbours; the optimum closes the fan (4 × 180°).
  const std::vector<Point3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  const TriangleIntersection test(pts);
  const EnclosedPoints enclosed(pts);
  TriangulationAroundPoint fan(enclosed, 0, {1, 2, 3, 4}, test);
  CHECK(fan.in_optimal_triangulation(1, 2));
  CHECK(fan.in_optimal_triangulation(2, 3));
  CHECK(fan.in_optimal_triangulation(1, 4));
  CHECK_FALSE(fan.in_optimal_triangulation(1, 3));  // degenerate
  double lo, hi;
  enclose_angle_sum(fan.optimum(), lo, hi);
  CHECK(lo <= 4 * kPi);
  CHECK(4 * kPi <= hi + 1e-15);
}

TEST_CASE("Definition 5: the lazy admitted search answers as the exhaustive one, degrees 3 to 8", "[def5][readings]") {
  // def5_completion = admitted_triangles: the indexed form asks only about the
  // triangles of the completions it finds, the exhaustive form about all;
  // with refusals that follow no geometry, they must agree on every pair.
  testing::RandomPoints random(1217);
  std::size_t refused_somewhere = 0;
  for (std::size_t d = 3; d <= 8; ++d)
    for (int round = 0; round < 4; ++round) {
      const std::vector<Point3> pts = neighbourhood(random, d, round % 2 == 1);
      const TriangleIntersection test(pts);
      const EnclosedPoints enclosed(pts);
      for (int modulus : {2, 3, 5}) {
        const auto admits = [&](std::size_t x, std::size_t y) { return (x * 7 + y * 13 + std::size_t(round)) % std::size_t(modulus) != 0; };
        for (std::size_t x = 1; x <= d; ++x)
          for (std::size_t y = x + 1; y <= d; ++y) {
            TriangulationAroundPoint lazy(enclosed, 0, range(1, d + 1), test), all(enclosed, 0, range(1, d + 1), test);
            if (round >= 2) lazy.set_kept({{1, 2}}), all.set_kept({{1, 2}});
            INFO("degree " << d << " round " << round << " modulus " << modulus << " pair " << x << " " << y);
            CHECK(lazy.in_optimal_admitted_triangulation(x, y, admits) ==
                  all.in_optimal_admitted_triangulation_exhaustive(x, y, admits));
            for (const EdgeKey& e : lazy.excluded()) CHECK_FALSE(admits(e.first, e.second));
            refused_somewhere += lazy.excluded().empty() ? 0 : 1;
          }
      }
    }
  CHECK(refused_somewhere > 0);  // the lazy search did leave triangles out
}

TEST_CASE("Definition 5: branch and bound equals exhaustive enumeration, degrees 3 to 10", "[def5]") {
  testing::RandomPoints random(2026);
  for (std::size_t d = 3; d <= 10; ++d) {
    for (int round = 0; round < (d <= 6 ? 6 : 3); ++round) {
      const bool cloud = d <= 6 && round % 2 == 1;
      const std::vector<Point3> pts = neighbourhood(random, d, cloud);
      const TriangleIntersection test(pts);
      const EnclosedPoints enclosed(pts);
      TriangulationAroundPoint fan(enclosed, 0, range(1, d + 1), test);
      std::vector<EdgeKey> kept;
      if (round >= 2) kept.push_back({1, 2});  // an inserted triangle to preserve
      fan.set_kept(kept);
      INFO("degree " << d << " round " << round << (cloud ? " cloud" : " fan"));
      const auto bb = fan.optimum();
      const std::size_t bb_nodes = fan.nodes_visited();
      const auto ex = fan.optimum_exhaustive();
      CHECK(bb_nodes <= fan.nodes_visited());
      CHECK(compare_angle_sums(bb, ex) == CGAL::EQUAL);
      const std::vector<EdgeKey> optimal_bb = fan.optimal_triangles();
      CHECK(optimal_bb == fan.optimal_triangles_exhaustive());
      if (d <= 7)  // Rule 14's brute form, triangle by triangle
        for (std::size_t x = 1; x <= d; ++x)
          for (std::size_t y = x + 1; y <= d; ++y)
            CHECK(fan.in_optimal_triangulation_exhaustive(x, y) ==
                  std::binary_search(optimal_bb.begin(), optimal_bb.end(), EdgeKey{x, y}));
      CHECK_FALSE(optimal_bb.empty());
      if (d <= 6) {  // against plain subset enumeration, sharing no search code
        const Enumerated plain = enumerate_subsets(pts, 0, range(1, d + 1), kept);
        CHECK(compare_angle_sums(bb, plain.best) == CGAL::EQUAL);
        CHECK(optimal_bb == plain.in_optimum);
      }
    }
  }
}

TEST_CASE("Definition 5: sums of angles compare exactly, ties included", "[def5]") {
  auto angle = [](Vector3 u, Vector3 v) { return make_exact_angle(u, v); };
  const ExactAngle a90 = angle({1, 0, 0}, {0, 1, 0}), a180 = angle({1, 0, 0}, {-1, 0, 0});
  const ExactAngle a45 = angle({1, 0, 0}, {1, 1, 0}), a0 = angle({1, 0, 0}, {2, 0, 0});
  const ExactAngle half = angle({1, 0, 0}, {2, 1, 0}), third = angle({1, 0, 0}, {3, 1, 0});  // atan 1/2, atan 1/3
  const ExactAngle a45_plus = angle({1, 0, 0}, {1, Rational(1000000000001, 1000000000000), 0});
  AngleSumStats stats;
  CHECK(compare_angle_sums({&a90, &a90}, {&a180}, &stats) == CGAL::EQUAL);
  CHECK(compare_angle_sums({&a45, &a45}, {&a90, &a0}, &stats) == CGAL::EQUAL);
  CHECK(compare_angle_sums({&half, &third}, {&a45}, &stats) == CGAL::EQUAL);  // atan ½ + atan ⅓ = 45°
  CHECK(stats.exact == 3);
  CHECK(compare_angle_sums({&half, &third, &a90}, {&a90, &a45}, &stats) == CGAL::EQUAL);  // 90° cancels
  CHECK(stats.cancelled == 0);
  CHECK(compare_angle_sums({&a180, &a90}, {&a90, &a180}, &stats) == CGAL::EQUAL);
  CHECK(stats.cancelled == 1);
  CHECK(compare_angle_sums({&half, &third}, {&a45_plus}) == CGAL::SMALLER);
  CHECK(compare_angle_sums({&a45_plus}, {&half, &third}) == CGAL::LARGER);
  CHECK(compare_angle_sums({&a90}, {&a45}) == CGAL::LARGER);
  CHECK(compare_angle_sums({}, {}) == CGAL::EQUAL);
}

namespace {

// The angle a.lo .. a.hi must contain: acos(sign(d)·sqrt(d²/N)) at 256 bits, from the exact form.
void check_encloses(const ExactAngle& a) {
  mpfr_t c, t;
  mpfr_inits2(256, c, t, static_cast<mpfr_ptr>(nullptr));
  mpfr_set_q(c, Rational(a.dot() * a.dot() / a.norms()).get_mpq_t(), MPFR_RNDN);
  mpfr_sqrt(c, c, MPFR_RNDN);
  if (sgn(a.dot()) < 0) mpfr_neg(c, c, MPFR_RNDN);
  mpfr_acos(t, c, MPFR_RNDN);
  CHECK(a.lo <= a.hi);
  CHECK(mpfr_cmp_d(t, a.lo) >= 0);
  CHECK(mpfr_cmp_d(t, a.hi) <= 0);
  CHECK(a.hi - a.lo < 1e-6);
  mpfr_clears(c, t, static_cast<mpfr_ptr>(nullptr));
}

}  // namespace

TEST_CASE("Definition 5: the double enclosure of an angle contains it (MPFR at 256 bits)", "[def5]") {
  // Angles near 0, near 180° (flat fans), right and generic, with large and small vectors.
  const std::vector<std::pair<Vector3, Vector3>> cases = {
      {{1, 0, 0}, {1, Rational(1, 1000000000), 0}},  {{1, 0, 0}, {-1, Rational(1, 1000000000), 0}},
      {{1, 0, 0}, {-1, Rational(1, 1000), 0}},       {{1, 0, 0}, {0, 1, 0}},
      {{1, 0, 0}, {-1, 0, 0}},                       {{1, 0, 0}, {3, 0, 0}},
      {{3, 1, 2}, {-1, 5, Rational(1, 3)}},           {{Rational(7, 10), 2, 9}, {1000000, -3, 2}},
      {{1, 2, 3}, {-1, -2, Rational(-2999999, 1000000)}}};
  for (const auto& [u, v] : cases) check_encloses(make_exact_angle(u, v));
}

TEST_CASE("Definition 5: a dihedral angle from its points is exact only on demand", "[def5]") {
  // The edge p x along z: the dihedral angle between p x a and p x b is the plane angle between a and b.
  const std::vector<Point3> pts = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                   {2, 1, 0}, {3, 1, 0}, {0, 0, 2}, {-1, 1, 0}, {-5, 0, 0}};
  auto dihedral = [&](std::size_t x, std::size_t a, std::size_t b) { return ExactAngle(pts[0], pts[x], pts[a], pts[b]); };
  const ExactAngle a90 = dihedral(1, 2, 3), a45 = dihedral(1, 2, 4), half = dihedral(1, 2, 5), third = dihedral(1, 2, 6);
  const ExactAngle a90_again = dihedral(7, 4, 8), a45_again = dihedral(7, 3, 4), a180 = dihedral(1, 2, 9);
  for (const ExactAngle* a : {&a90, &a45, &half, &third, &a90_again, &a45_again}) CHECK_FALSE(a->has_exact());
  AngleSumStats stats;
  // Decided by the interval sums: nothing is made exact.
  CHECK(compare_angle_sums({&a90}, {&a45}, &stats) == CGAL::LARGER);
  CHECK(compare_angle_sums({&half, &third, &a45}, {&a90_again, &a45_again, &a45}, &stats) == CGAL::SMALLER);
  CHECK(stats.doubles == 2);
  // The same angle objects on both sides cancel as they are.
  CHECK(compare_angle_sums({&half, &third, &a90}, {&a90, &third, &half}, &stats) == CGAL::EQUAL);
  CHECK(stats.cancelled == 1);
  for (const ExactAngle* a : {&a90, &a45, &half, &third, &a90_again, &a45_again}) CHECK_FALSE(a->has_exact());
  // Equal angles at other points: the enclosures cannot separate them, the exact keys cancel them.
  CHECK(compare_angle_sums({&a90, &a45}, {&a45_again, &a90_again}, &stats) == CGAL::EQUAL);
  CHECK(stats.cancelled == 2);
  CHECK((a90.has_exact() && a45.has_exact() && a90_again.has_exact() && a45_again.has_exact()));
  CHECK_FALSE(half.has_exact());
  // atan ½ + atan ⅓ = 45°: no key cancels, MPFR cannot decide, the exact step says EQUAL.
  CHECK(compare_angle_sums({&half, &third}, {&a45}, &stats) == CGAL::EQUAL);
  CHECK(stats.exact == 1);
  // 90° + 90° = 180° (flat: the enclosure of a180 comes from the exact form at construction).
  CHECK(a180.has_exact());
  CHECK(compare_angle_sums({&a90, &a90_again}, {&a180}, &stats) == CGAL::EQUAL);
  CHECK(stats.exact == 2);
}

TEST_CASE("Definition 5: the enclosure of a dihedral angle from its points contains it (MPFR at 256 bits)", "[def5]") {
  // Folded nearly shut, nearly flat, exactly flat, right, generic; small, large and offset coordinates.
  const Rational tiny(1, 1000000000), big("1000000000000");
  const std::vector<std::array<Point3, 4>> cases = {
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {1, tiny, 0}}},
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {-1, tiny, 0}}},
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {-1, Rational(1, 1000), 0}}},
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {-3, 0, 0}}},
      {{{0, 0, 0}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}},
      {{{1, 2, 3}, {Rational(7, 10), 2, 9}, {-1, 5, Rational(1, 3)}, {3, -4, Rational(22, 7)}}},
      {{{big, big, big}, {big + 1, big, big}, {big, big + 1, big}, {big, big + 2, big + 1}}},
      {{{tiny, 0, 0}, {2 * tiny, tiny, 0}, {0, tiny, tiny}, {tiny, -tiny, Rational(3, 1000000000)}}},
      {{{Rational(12345, 1000), Rational(-6789, 1000), Rational(1, 3)},
        {Rational(12355, 1000), Rational(-6788, 1000), Rational(1, 3)},
        {Rational(12346, 1000), Rational(-6779, 1000), Rational(2, 3)},
        {Rational(12347, 1000), Rational(-6780, 1000), Rational(-1, 3)}}}};
  for (const auto& [p, x, a, b] : cases) {
    const ExactAngle angle(p, x, a, b);
    check_encloses(angle);
  }
}
