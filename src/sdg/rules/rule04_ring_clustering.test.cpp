#include "sdg/rules/rule04_ring_clustering.hpp"

#include "sdg/spatial/segment_distance.hpp"
#include "sdg/testing/test_sets.hpp"

#include <catch2/catch.hpp>

using namespace sdg;
using testing::make_ring;

namespace {

// An axis-aligned square "ring" of half side h around c, in the plane normal to axis (0 x, 1 y, 2 z).
std::vector<std::size_t> add_square(std::vector<Point3>& pts, const Point3& c, const Rational& h, int axis) {
  const Rational d[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
  std::vector<std::size_t> out;
  for (const auto& uv : d) {
    Point3 p = c;
    if (axis == 0) p.y += uv[0], p.z += uv[1];
    if (axis == 1) p.x += uv[0], p.z += uv[1];
    if (axis == 2) p.x += uv[0], p.y += uv[1];
    out.push_back(pts.size());
    pts.push_back(p);
  }
  return out;
}

}  // namespace

TEST_CASE("Exact squared distance between segments", "[rule04]") {
  CHECK(segment_squared_distance({0, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, 3, 0}) == 1);      // T shape
  CHECK(segment_squared_distance({0, 0, 0}, {2, 0, 0}, {0, 1, 1}, {2, 1, -1}) == 1);     // skew, crossing
  CHECK(segment_squared_distance({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}) == 4);      // collinear apart
  CHECK(segment_squared_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}) == 1);      // parallel
  CHECK(segment_squared_distance({0, 0, 0}, {1, 0, 0}, {Rational(1, 2), 0, 0}, {3, 0, 0}) == 0);  // overlapping
  CHECK(segment_squared_distance({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {2, 1, 0}) == 2);      // point segment
  CHECK(segment_squared_distance({0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0, 1, 0}) == Rational(1, 6));
}

TEST_CASE("Rule 4: rings side by side in one tangent plane are separated", "[rule04]") {
  // Two squares in the plane y = 0 (normals along y), centres 3 apart along x:
  // the centroid connection (3,0,0) is perpendicular to both normals and longer
  // than the gap (2) between the rings.
  std::vector<Point3> pts;
  const auto r1 = add_square(pts, {0, 0, 0}, Rational(1, 2), 1);
  const auto r2 = add_square(pts, {3, 0, 0}, Rational(1, 2), 1);
  Features f;
  f.rings = {make_ring(pts, r1), make_ring(pts, r2)};
  const FeatureIndex index(f, pts.size());
  const Params params;
  const Rule04 rule(params);
  CHECK(smallest_squared_ring_distance(pts, f.rings[0], f.rings[1]) == 4);
  const EdgeKey bridge = edge_key(r1[1], r2[0]);  // (1/2, 0, −1/2) to (5/2, 0, −1/2)
  const Verdict v = rule04_ring_clustering(pts, index, bridge, rule);
  CHECK_FALSE(v.accepted);
  CHECK(v.witness_kind == WitnessKind::kRings);
  CHECK(v.witness.size() == 8);
  // An edge along ring 1 connects nothing.
  CHECK(rule04_ring_clustering(pts, index, edge_key(r1[0], r1[1]), rule).accepted);
}

TEST_CASE("Rule 4: stacked rings of a tube stay connected (condition 1 fails)", "[rule04]") {
  // Two squares normal to z, stacked 1 apart along z: the centroid connection is
  // parallel to the normals.
  std::vector<Point3> pts;
  const auto r1 = add_square(pts, {0, 0, 0}, 1, 2);
  const auto r2 = add_square(pts, {0, 0, 1}, 1, 2);
  Features f;
  f.rings = {make_ring(pts, r1), make_ring(pts, r2)};
  const FeatureIndex index(f, pts.size());
  const Params params;
  CHECK(rule04_ring_clustering(pts, index, edge_key(r1[0], r2[0]), Rule04(params)).accepted);
  // Side by side in one plane and overlapping: the ring distance is 0 < |v| = √2 and v is
  // at 90° to the normals: separated.
  std::vector<Point3> q;
  const auto s1 = add_square(q, {0, 0, 0}, 1, 2);
  const auto s2 = add_square(q, {1, 1, 0}, 1, 2);
  f.rings = {make_ring(q, s1), make_ring(q, s2)};
  const FeatureIndex index2(f, q.size());
  CHECK_FALSE(rule04_ring_clustering(q, index2, edge_key(s1[0], s2[2]), Rule04(params)).accepted);
}

TEST_CASE("Rule 4 condition 2: a ring inside another in the same plane stays connected (cup)", "[rule04]") {
  // Cup: rim ring (square of half side 4) and an inner ring (half side 1), both in z = 0,
  // inner centre shifted by (1/2, 0, 0). Connection (1/2,0,0) is perpendicular to both
  // normals (condition 1 holds), but the rings are 2.5 apart > 1/2: condition 2 fails.
  std::vector<Point3> pts;
  const auto rim = add_square(pts, {0, 0, 0}, 4, 2);
  const auto inner = add_square(pts, {Rational(1, 2), 0, 0}, 1, 2);
  Features f;
  f.rings = {make_ring(pts, rim), make_ring(pts, inner)};
  const FeatureIndex index(f, pts.size());
  const Params params;
  const Rule04 rule(params);
  CHECK(almost_perpendicular(f.rings[1].centroid - f.rings[0].centroid, f.rings[0].normal, rule.def3));
  CHECK(smallest_squared_ring_distance(pts, f.rings[0], f.rings[1]) == Rational(25, 4));
  CHECK(rule04_ring_clustering(pts, index, edge_key(rim[1], inner[1]), rule).accepted);
  // Equality of |v| and the ring distance keeps the edge ("exceeds" is strict).
  std::vector<Point3> q;
  const auto a = add_square(q, {0, 0, 0}, 1, 1);
  const auto b = add_square(q, {3, 0, 0}, 1, 1);  // gap 1 along x, |v| = 3 > 1: separated
  f.rings = {make_ring(q, a), make_ring(q, b)};
  CHECK_FALSE(rule04_ring_clustering(q, FeatureIndex(f, q.size()), edge_key(a[1], b[0]), rule).accepted);
  Ring shifted = f.rings[1];  // centroid moved so that |v| equals the gap 1 (fictitious, tests the bound)
  shifted.centroid = {1, 0, 0};
  f.rings[1] = shifted;
  CHECK(rule04_ring_clustering(q, FeatureIndex(f, q.size()), edge_key(a[1], b[0]), rule).accepted);
}
