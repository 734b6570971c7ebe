#include "sdg/spatial/delaunay_edges.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/testing/random_points.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

namespace {

void check_routes_agree(const std::vector<Point3>& points) {
  CHECK(delaunay_edges(points) == delaunay_edges(points, DelaunayRoute::lazy_exact));
}

}  // namespace

TEST_CASE("the scaled-integer, double and lazy-exact Delaunay routes give the same edges", "[delaunay]") {
  testing::RandomPoints random(9);
  check_routes_agree(random.sphere(500));                       // six decimals: scaled integers
  check_routes_agree(testing::RandomPoints::grid(6, 6, 6));     // cospherical everywhere: symbolic perturbation
  std::vector<Point3> doubles;                                  // binary doubles of mixed exponents
  for (const Point3& p : random.sphere(300))
    doubles.push_back({Rational(p.x.get_d() * 1e-3), Rational(p.y.get_d() * 7.0), Rational(p.z.get_d() / 3)});
  check_routes_agree(doubles);
  std::vector<Point3> thirds;                                   // not doubles at all: lazy exact only
  for (const Point3& p : random.sphere(200)) thirds.push_back({p.x / 3, p.y / 7, p.z});
  check_routes_agree(thirds);
  check_routes_agree(random.collinear(50));
}

TEST_CASE("points that differ beyond double precision stay distinct and exact", "[delaunay]") {
  // Coordinates 1 + k·1e-20 round to the same double; scaling by 1e20 overflows 2^53.
  std::vector<Point3> points;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      points.push_back({1 + Rational(k, 1) * *parse_decimal("1e-20"), Rational(j), Rational((k * j) % 3)});
  const auto edges = delaunay_edges(points);
  CHECK(edges == delaunay_edges(points, DelaunayRoute::lazy_exact));
  CHECK(edges.size() >= points.size() - 1);
}
