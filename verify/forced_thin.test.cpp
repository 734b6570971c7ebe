// Forced thin triangles (close_pairs.hpp, thin_triangle_check.cpp): planted
// meshes with a close pair (forced), with a point that makes a fair triangle
// on the short edge or with nearer neighbours on both ends (unforced),
// and a mix; --allow-forced-thin certifies only the first; and the indexed
// close-pair search agrees with the definition evaluated over all points.
#include "certify.hpp"
#include "close_pairs.hpp"
#include "test_meshes.hpp"

#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

using namespace sdg::verify;
using sdg::verify::test::off;
using nlohmann::json;

namespace {

// A diamond in z = 0 around the close pair a = 0, b = 1 (|ab| = 0.1, c and d
// 2 away, so ∠acb = ∠adb ≈ 2.9°): faces 0 = abc and 1 = bad are thin at c, d.
const std::string kDiamond = "0 0 0\n0.1 0 0\n0.05 2 0\n0.05 -2 0\n";
const std::string kDiamondFaces = "3 0 1 2\n3 1 0 3\n";

Certificate certify_off(const std::string& text, bool allow_forced_thin, const std::vector<sdg::Point3>* points = nullptr) {
  CheckOptions options;
  options.allow_forced_thin = allow_forced_thin;
  const Certificate c = certify(off(text), points, options);
  INFO(to_json(c).dump(2));
  return c;
}

std::vector<json> thin_faces(const Certificate& c, const std::string& check, bool allowed = false) {
  const std::vector<Violation>& list = allowed ? c.allowed : c.violations;
  for (const Violation& v : list)
    if (v.check == check) return v.witnesses;
  return {};
}

}  // namespace

TEST_CASE("a close pair forces its thin faces and --allow-forced-thin certifies them") {
  const std::string mesh = "OFF\n4 2 0\n" + kDiamond + kDiamondFaces;
  const Certificate strict = certify_off(mesh, false);
  CHECK_FALSE(strict.valid);
  REQUIRE(strict.violations.size() == 1);
  CHECK(strict.violations[0].check == "thin_triangle_forced");
  const std::vector<json> forced = thin_faces(strict, "thin_triangle_forced");
  REQUIRE(forced.size() == 2);
  CHECK(forced[0]["face"] == 0);
  CHECK(forced[0]["vertex"] == 2);
  CHECK(forced[0]["pair"] == json({0, 1}));
  CHECK(forced[1]["face"] == 1);
  CHECK(forced[1]["vertex"] == 3);
  CHECK(forced[1]["pair"] == json({0, 1}));
  const Certificate allowed = certify_off(mesh, true);
  CHECK(allowed.valid);
  CHECK(allowed.violations.empty());
  CHECK(thin_faces(allowed, "thin_triangle_forced", true) == forced);
  CHECK(to_json(allowed)["allow_forced_thin"] == true);
  // The same with the points given: the point set is then the input.
  std::vector<sdg::Point3> points = off(mesh).vertices;
  CHECK(certify_off(mesh, true, &points).valid);
}

TEST_CASE("a point that makes a fair triangle on the short edge makes the thin faces unforced") {
  // Vertex 4 (unreferenced, so only in the point set) sees ab at 2·atan(0.05/0.3) ≈ 18.9°,
  // and abx has 80.5° at a and b: no angle below 10°.
  const std::string mesh = "OFF\n5 2 0\n" + kDiamond + "0.05 0.3 0\n" + kDiamondFaces;
  for (bool allow : {false, true}) {
    const Certificate c = certify_off(mesh, allow);
    CHECK_FALSE(c.valid);
    CHECK(thin_faces(c, "thin_triangle").size() == 2);
    CHECK(thin_faces(c, "thin_triangle_forced").empty());
    CHECK(c.allowed.empty());
  }
  // ∠axb = 10° at the height 0.05 / tan 5° = 0.5715...: just beyond it abx is thin at x, just inside it is fair.
  CHECK(certify_off("OFF\n5 2 0\n" + kDiamond + "0.05 0.5716 0\n" + kDiamondFaces, true).valid);
  CHECK_FALSE(certify_off("OFF\n5 2 0\n" + kDiamond + "0.05 0.5714 0\n" + kDiamondFaces, true).valid);
}

TEST_CASE("a pair with a nearer point at each end is no close pair") {
  // x = (−0.05, 0, 0) is nearer to a than b is, y = (0.15, 0, 0) nearer to b; both see ab at 0°.
  const std::string both = "OFF\n6 2 0\n" + kDiamond + "-0.05 0 0\n0.15 0 0\n" + kDiamondFaces;
  CHECK(thin_faces(certify_off(both, true), "thin_triangle").size() == 2);
  // With only x, a is still the strict nearest neighbour of b.
  const std::string one = "OFF\n5 2 0\n" + kDiamond + "-0.05 0 0\n" + kDiamondFaces;
  CHECK(certify_off(one, true).valid);
}

TEST_CASE("forced and unforced thin faces in one mesh are reported apart") {
  // The diamond, a flat cap p q r thin at p and q, and s (unreferenced) that sees qr at 45°.
  const std::string mesh = "OFF\n8 3 0\n" + kDiamond + "5 0 0\n7 0 0\n6 0.1 0\n6 1 0\n" + kDiamondFaces + "3 4 5 6\n";
  const Certificate c = certify_off(mesh, true);
  CHECK_FALSE(c.valid);
  REQUIRE(c.violations.size() == 1);
  CHECK(c.violations[0].check == "thin_triangle");
  CHECK(c.violations[0].witnesses == std::vector<json>{{{"face", 2}, {"vertex", 4}, {"degrees_approx", c.violations[0].witnesses[0]["degrees_approx"]}}});
  REQUIRE(c.allowed.size() == 1);
  CHECK(c.allowed[0].count == 2);
  // s makes the fair triangles q r s and p r s (45° at s, 95.7° at r, 39.3° at the third).
  // Without s the cap's long sides are close pairs too (three nearly collinear points alone).
  const std::string alone = "OFF\n7 3 0\n" + kDiamond + "5 0 0\n7 0 0\n6 0.1 0\n" + kDiamondFaces + "3 4 5 6\n";
  CHECK(certify_off(alone, true).valid);
}

TEST_CASE("a point that sees the short edge at more than the bound unforces it only with a fair triangle") {
  // x = (0.15, 0.05, 0): abx has 18.4° at a, 135° at b, 26.6° at x: no angle below 10°, unforced.
  CHECK_FALSE(certify_off("OFF\n5 2 0\n" + kDiamond + "0.15 0.05 0\n" + kDiamondFaces, true).valid);
  // x = (0.12, 0.01, 0) sees ab at 21.8°, but abx has 4.8° at a: thin; b is still a's strict
  // nearest neighbour, so the pair stays close and the faces forced.
  CHECK(certify_off("OFF\n5 2 0\n" + kDiamond + "0.12 0.01 0\n" + kDiamondFaces, true).valid);
}

TEST_CASE("the indexed close-pair search decides as the definition over all points") {
  rc::prop("close_pairs = the definition evaluated over every point", [] {
    const int degrees = *rc::gen::element(5, 10, 30, 60, 90, 120, 170);
    const AngleThreshold theta{Rational(degrees)};
    auto coordinate = [] { return ratio(*rc::gen::inRange(0, 200), 100); };
    std::vector<ExactPoint> points;
    const int n = *rc::gen::inRange(3, 30);
    for (int i = 0; i < n; ++i) points.push_back({coordinate(), coordinate(), coordinate()});
    // A few planted near neighbours.
    for (int i = 0; i < 3; ++i) {
      const ExactPoint& p = points[*rc::gen::inRange(0, n)];
      points.push_back({p.x + ratio(*rc::gen::inRange(-3, 4), 100), p.y + ratio(1, 100), p.z});
    }
    std::vector<std::pair<ExactPoint, ExactPoint>> pairs;
    for (std::size_t i = 0; i < points.size(); ++i)
      for (std::size_t j = i + 1; j < points.size(); ++j) pairs.push_back({points[i], points[j]});
    const std::vector<bool> found = close_pairs(points, pairs, theta);
    std::size_t close = 0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto& [a, b] = pairs[k];
      bool expected = a != b, a_nearer = false, b_nearer = false;
      for (const ExactPoint& x : points) {
        if (!expected || x == a || x == b) continue;
        if (squared_length(x - a) <= squared_length(b - a)) a_nearer = true;
        if (squared_length(x - b) <= squared_length(b - a)) b_nearer = true;
        if (theta.compare(a - x, b - x) >= 0 && theta.compare(b - a, x - a) >= 0 && theta.compare(a - b, x - b) >= 0)
          expected = false;  // the triangle abx has no angle below θ
      }
      expected = expected && !(a_nearer && b_nearer);
      RC_ASSERT(found[k] == expected);
      close += expected ? 1 : 0;
    }
    RC_TAG(close > 0 ? "some close pair" : "no close pair");
  });
}
