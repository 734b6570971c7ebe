#include "sdg/rules/rule05_path_connection.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 5: path definition at both ends and the length bound", "[rule05]") {
  // Path 1 ends at 1 (end edge 0-1 along x, length 1); path 2 ends at 2 (end edge 3-2, length 1/2).
  std::vector<Point3> pts{{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {Rational(7, 2), 0, 0}};
  const Params params;
  const Rule05 rule(params);
  const PathEnd p{1, 0}, c{2, 3};
  // |pc| = 2 = path_conn_factormax (2) · max(1, 1/2): equality is valid ("does not exceed").
  CHECK(rule05_path_connection(pts, p, c, rule).accepted);
  pts[2].x = Rational(3) + Rational(1, 1000000);
  pts[3].x = pts[2].x + Rational(1, 2);
  const Verdict too_long = rule05_path_connection(pts, p, c, rule);
  CHECK_FALSE(too_long.accepted);
  CHECK(too_long.witness.empty());
  // A kink at c: the end edge 3-2 turns by more than 10°.
  pts = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {Rational(5, 2), Rational(1, 4), 0}};  // angle at 2 ≈ 153°
  const Verdict kink = rule05_path_connection(pts, p, c, rule);
  CHECK_FALSE(kink.accepted);
  CHECK(kink.witness_kind == WitnessKind::kEdge);
  CHECK(kink.witness == std::vector<std::size_t>{2, 3});
  // A kink at p instead: the new edge leaves 1 at an angle.
  pts = {{0, 0, 0}, {1, 0, 0}, {2, Rational(1, 2), 0}, {3, Rational(1, 2), 0}};
  const Verdict at_p = rule05_path_connection(pts, p, c, rule);
  CHECK_FALSE(at_p.accepted);
  CHECK(at_p.witness == std::vector<std::size_t>{1, 0});
  // At exactly 170° (not rational-constructible) the boundary is Definition 2's; a
  // straight continuation (180°) always passes.
  pts = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  CHECK(rule05_path_connection(pts, p, c, rule).accepted);
}
