// Two methods for one question, "do two faces meet other than in what they
// share?": the checker's (verify/intersection_check.cpp: every edge of each
// triangle against the other, on its own orientation determinants) and the
// pipeline's Rule 10 (src/sdg/rules/rule10_triangle_intersection.cpp: CGAL's
// triangle and segment predicates, split by the number of shared corners).
// On random pairs of triangles sharing 0, 1 or 2 corners, with corners on a
// small lattice of decimals (many coplanar, collinear, touching and coincident
// cases, and 0.1-steps that no double represents), they must decide alike.
#include "sdg/rules/rule10_triangle_intersection.hpp"
#include "verify/certify.hpp"

#include <rapidcheck/catch.h>

#include <algorithm>

using namespace sdg;

namespace {

Rational lattice(int k) { return Rational(k, 10); }

// Point i of a pair: x, y on a 5 × 5 lattice; z = 0 for all six points in
// half of the cases (one plane), else on 3 levels.
std::vector<Point3> random_points(bool planar) {
  std::vector<Point3> p;
  for (int i = 0; i < 6; ++i)
    p.push_back({lattice(*rc::gen::inRange(0, 5)), lattice(*rc::gen::inRange(0, 5)),
                 planar ? Rational(0) : lattice(*rc::gen::inRange(0, 3))});
  return p;
}

bool degenerate(const std::vector<Point3>& p, const Face& f) {
  return is_zero(cross(p[f[1]] - p[f[0]], p[f[2]] - p[f[0]]));
}

}  // namespace

TEST_CASE("verify's face intersection agrees with Rule 10", "[proptest][verify]") {
  rc::prop("both methods decide every pair alike", [] {
    std::size_t met = 0;
    for (int pair = 0; pair < 50; ++pair) {
      const std::vector<Point3> points = random_points(*rc::gen::arbitrary<bool>());
      const int shared = *rc::gen::inRange(0, 3);
      const Face f{0, 1, 2};
      Face g = shared == 0 ? Face{3, 4, 5} : shared == 1 ? Face{0, 3, 4} : Face{0, 1, 3};
      std::rotate(g.begin(), g.begin() + *rc::gen::inRange(0, 3), g.end());
      if (*rc::gen::arbitrary<bool>()) std::swap(g[0], g[1]);
      if (degenerate(points, f) || degenerate(points, g)) continue;
      RawMesh mesh;
      mesh.vertices = points;
      mesh.faces = {{f[0], f[1], f[2]}, {g[0], g[1], g[2]}};
      const verify::Certificate c = verify::certify(mesh, nullptr, verify::CheckOptions{});
      const bool checker = verify::find_violation(c, "face_intersection") != nullptr;
      const bool rule10 = TriangleIntersection(points).intersect(f, g);
      RC_ASSERT(checker == rule10);
      met += rule10 ? 1 : 0;
    }
    RC_TAG(met > 0 ? "some pair meets" : "no pair meets");
  });
}
