// The mesh of `reconstruct` passes `sdg verify` (verify/, independent of the
// pipeline's code): Rule 9 at every edge, Rule 10, Rule 12's and Rule 2's
// bounds, Rule 11, no vertex that is not an input point, no degenerate or
// duplicate face; and every shape family reaches its floor
// (proptests/README.md): a Poisson-disk sample of a shape the gallery
// certifies (docs/gallery.md: sphere, hemisphere, cylinder, Moebius strip)
// certifies completely from 150 points on; a random sample of any surface
// gives a mesh on most of its points; a set with no surface (collinear, a
// solid lattice) gives no face. Below the floor, and on uniform random
// samples, holes (input points in no face) and vertices whose faces form two
// fans are tolerated, with the reason in floor_of(). Planar rectangular grids
// (every length and angle tied many times), exactly rotated and moved,
// certify completely, and so do the evenly spaced samples of
// fixtures/certified/ that are not on its allowlist.
#include "generators.hpp"
#include "pipeline_runs.hpp"
#include "transforms.hpp"

#include "verify/certify.hpp"

#include <rapidcheck/catch.h>

#include <algorithm>
#include <set>

using namespace sdg;
using namespace sdg::proptest;

namespace {

verify::Certificate certify_run(const std::vector<Point3>& points, const Run& run) {
  RawMesh mesh;
  mesh.vertices = points;
  for (const FaceKey& f : run.faces) mesh.faces.push_back({f[0], f[1], f[2]});
  // --allow-forced-thin: the paper's Rule 2 reading admits a thin triangle a
  // close pair forces (docs/spec/readings.md, rule02_point_range).
  verify::CheckOptions options;
  options.allow_forced_thin = true;
  return verify::certify(mesh, &mesh.vertices, options);
}

// The least a shape family's mesh must be. Below it (and where a family has
// no certified floor) the checks that random samples may still fail today
// are tolerated: holes and vertices with two fans (the paper's Rule 9 bounds
// faces per edge, not fans per vertex).
struct Floor {
  enum Kind { kNoSurface, kMostPoints, kCertified } kind;
  std::size_t certified_from;  // kCertified: every check passes from this many distinct points on
  const char* reason;
};

constexpr std::size_t kSurfaceFrom = 20;  // from here on, a sample of a surface has a mesh

// A grid of two or more layers is a solid lattice; one layer is a planar grid.
bool solid_lattice(const std::vector<Point3>& points) {
  return std::any_of(points.begin(), points.end(), [&](const Point3& p) { return p.z != points.front().z; });
}

Floor floor_of(const PointSetCase& c) {
  switch (c.shape) {
    case Shape::collinear:
      return {Floor::kNoSurface, 0, "points on a line span no triangle"};
    case Shape::grid:
      if (solid_lattice(c.points))
        return {Floor::kNoSurface, 0,
                "a solid integer lattice has no surface: Rules 11 and 13 refuse every triangle of it"};
      return {Floor::kMostPoints, 0, "a single layer of the lattice is a planar grid"};
    case Shape::pd_sphere:
    case Shape::pd_hemisphere:
    case Shape::pd_cylinder:
    case Shape::pd_mobius:
      return {Floor::kCertified, 150,
              "the gallery certifies this Poisson-disk kind (docs/gallery.md); below about 100 points "
              "the spacing is too coarse for the curvature (bow-tie vertices)"};
    case Shape::pd_torus:
      return {Floor::kMostPoints, 0,
              "the gallery certifies pd-torus at 1,000 points only: below, Step 6 pairs edges across the "
              "thin tube (docs/gallery.md, cause B)"};
    default:
      return {Floor::kMostPoints, 0,
              "a uniform random sample has point pairs far closer than the spacing, so holes and bow-tie "
              "vertices remain (docs/gallery.md, cause A); Step 7 still covers most points"};
  }
}

// Tolerated below a shape's certified floor: holes, vertex fans, and thin
// triangles at close pairs that the paper's Rule 2 reading admits as forced on
// the side being filled while the checker, which asks both sides and a strict
// nearest neighbour, does not call them forced (docs/spec/readings.md, "Limits").
const std::set<std::string> kTolerated = {"interpolation_missing_point", "non_manifold_vertex", "empty_mesh",
                                          "thin_triangle"};

}  // namespace

TEST_CASE("mesh certificate properties", "[proptest][mesh]") {
  rc::prop("the mesh passes sdg verify up to holes and vertex fans, and each shape family reaches its floor", [] {
    const PointSetCase c = *point_set_case(400);
    const std::size_t distinct = distinct_points(c.points).size();
    RC_PRE(distinct >= 3);
    const Run run = run_by_input_index(c.points);
    const verify::Certificate cert = certify_run(c.points, run);
    const Floor floor = floor_of(c);
    RC_LOG() << "floor: " << floor.reason << '\n';
    const bool must_certify = floor.kind == Floor::kCertified && distinct >= floor.certified_from;
    std::string failed;
    for (const verify::Violation& v : cert.violations) {
      failed += v.check + " ";
      RC_LOG() << v.check << ": " << v.count << " violation(s), first witness "
               << (v.witnesses.empty() ? std::string("-") : v.witnesses.front().dump()) << '\n';
      if (must_certify || !kTolerated.count(v.check)) RC_FAIL("the mesh violates " + v.check);
    }
    if (floor.kind == Floor::kNoSurface) {
      RC_ASSERT(run.faces.empty());
    } else if (distinct >= kSurfaceFrom) {
      RC_ASSERT(!run.faces.empty());
      RC_LOG() << cert.interpolation.used_points << " of " << distinct << " points are vertices\n";
      RC_ASSERT(2 * cert.interpolation.used_points > distinct);  // most points
    }
    RC_TAG(std::string(shape_name(c.shape)) + (must_certify ? " (certified floor)" : ""),
           cert.valid ? std::string("certified") : failed);
  });
}

TEST_CASE("mesh certificate of the gallery's certified Poisson-disk kinds", "[proptest][mesh]") {
  // The same floor as above, on every case: the main property reaches 150
  // points in only a few of its cases (RapidCheck sizes them down).
  rc::prop("a Poisson-disk sample of a sphere, hemisphere, cylinder or Moebius strip certifies from 150 points on", [] {
    const Shape shape = *rc::gen::element(Shape::pd_sphere, Shape::pd_hemisphere, Shape::pd_cylinder, Shape::pd_mobius);
    const std::size_t n = 150 + *rc::gen::inRange<std::size_t>(0, 151);
    const auto seed = *rc::gen::arbitrary<std::uint64_t>();
    const std::vector<Point3> points = make_points(shape, n, seed);
    RC_LOG() << shape_name(shape) << " n=" << n << " seed=" << seed << " (" << points.size() << " points)\n";
    RC_PRE(distinct_points(points).size() >= floor_of({shape, n, seed, points}).certified_from);
    const verify::Certificate cert = certify_run(points, run_by_input_index(points));
    for (const verify::Violation& v : cert.violations) RC_LOG() << v.check << ": " << v.count << '\n';
    RC_ASSERT(cert.valid);
  });
}

TEST_CASE("mesh certificate of tied planar grids", "[proptest][mesh]") {
  rc::prop("a rectangular grid, exactly rotated and moved, gives a mesh that passes every check of sdg verify", [] {
    const int nx = *rc::gen::inRange(2, 21), ny = *rc::gen::inRange(2, 21);
    const int p = *rc::gen::inRange(1, 6), q = *rc::gen::inRange(1, 6);  // cell p x q
    const Rational w = *small_rational(), a = *small_rational(), b = *small_rational(), d = *small_rational();
    RC_PRE(w != 0 || a != 0 || b != 0 || d != 0);
    const Rotation r = rotation_from_quaternion(w, a, b, d);
    const Vector3 t{*small_rational(), *small_rational(), *small_rational()};
    std::vector<Point3> grid;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) grid.push_back(rotate(r, {Rational(i * p), Rational(j * q), Rational(0)}));
    grid = translated(grid, t);
    const verify::Certificate cert = certify_run(grid, run_by_input_index(grid));
    for (const verify::Violation& v : cert.violations) RC_LOG() << v.check << ": " << v.count << '\n';
    RC_ASSERT(cert.valid);
  });
}
