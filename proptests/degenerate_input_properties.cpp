// Degenerate input never crashes: duplicates, collinear and coplanar sets, and
// 1–3 points give the documented error (InputError: fewer than 3 distinct
// points) or a valid EMST (docs/spec/input.md), and through all seven steps the
// documented error or a mesh that `sdg verify --points` accepts (no faces at
// all for a collinear set): Rule 11 against every input point and the
// interpolation checks included, holes and vertex fans tolerated (small random
// lattice subsets are as irregular as random samples, mesh_properties.cpp).
#include "generators.hpp"
#include "pipeline_runs.hpp"

#include "verify/certify.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/steps/step1_emst.hpp"

#include <rapidcheck/catch.h>

using namespace sdg;
using namespace sdg::proptest;

namespace {

// 1..max_count small integer points, any (kind 0), collinear (1) or coplanar
// (2), then 0..3 exact duplicates of the first.
std::vector<Point3> degenerate_points(std::size_t max_count, int kind) {
  const auto count = *rc::gen::inRange<std::size_t>(1, max_count + 1);
  std::vector<Point3> points;
  for (std::size_t i = 0; i < count; ++i) {
    const Rational t = *rc::gen::inRange(-3, 4), u = *rc::gen::inRange(-3, 4), v = *rc::gen::inRange(-3, 4);
    if (kind == 1) points.push_back({t, 2 * t, -t});
    else if (kind == 2) points.push_back({t, u, t + u});
    else points.push_back({t, u, v});
  }
  const auto copies = *rc::gen::inRange<std::size_t>(0, 4);  // exact duplicates of the first point
  for (std::size_t i = 0; i < copies; ++i) points.push_back(points.front());
  return points;
}

}  // namespace

TEST_CASE("degenerate input properties", "[proptest][degenerate]") {
  rc::prop("few points, duplicates, collinear or coplanar: a valid tree or the documented error", [] {
    const std::vector<Point3> points = degenerate_points(11, *rc::gen::inRange(0, 3));
    std::vector<Point3> unique = points;
    std::sort(unique.begin(), unique.end(), lexicographically_less);
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    try {
      const PointSet set = make_point_set(points, "property");
      RC_ASSERT(unique.size() >= 3);
      RC_ASSERT(set.duplicates_merged == points.size() - unique.size());
      const Params params;
      Trace trace;
      const Sdg tree = step1_emst({set, params, false}, trace);
      RC_ASSERT(tree.edge_count() + 1 == set.size());
    } catch (const InputError& e) {
      RC_ASSERT(unique.size() < 3);
      RC_ASSERT(std::string(e.what()).find("at least 3 are needed") != std::string::npos);
    }
  });

  rc::prop("through all seven steps: the documented error, or a mesh sdg verify --points accepts (no face when collinear)", [] {
    const int kind = *rc::gen::inRange(0, 3);
    const std::vector<Point3> points = degenerate_points(30, kind);
    for (const Point3& p : points) RC_LOG() << p.x << " " << p.y << " " << p.z << "\n";
    // Both the legacy reading set and the default (paper) one. Under the paper's
    // Rule 2 reading a close pair may force a thin triangle: the checker's
    // --allow-forced-thin accepts those it also calls forced (three points
    // whose only triangle is thin), and a thin face it does not call forced
    // (it asks both sides of the pair and a strict nearest neighbour, which
    // ties on these integer points break) is tolerated under paper only
    // (docs/spec/readings.md, "Limits"). The legacy set stays strict.
    for (const char* profile : {"legacy", "paper"}) {
      RC_LOG() << "profile " << profile << '\n';
      try {
        const Run run = run_by_input_index(points, false, {}, ReadingSet::profile(profile));
        RC_ASSERT(distinct_points(points).size() >= 3);
        if (kind == 1) RC_ASSERT(run.faces.empty());
        RawMesh mesh;
        mesh.vertices = points;
        for (const FaceKey& f : run.faces) mesh.faces.push_back({f[0], f[1], f[2]});
        // With the points: Rule 11 (no face over another input point) and the
        // interpolation checks (every face vertex an input point, every input
        // point a vertex) run too.
        verify::CheckOptions options;
        options.allow_forced_thin = true;
        const verify::Certificate cert = verify::certify(mesh, &mesh.vertices, options);
        RC_ASSERT(cert.interpolation.checked);
        RC_ASSERT(cert.interpolation.input_points == distinct_points(points).size());
        if (kind == 1) RC_ASSERT(cert.interpolation.used_points == 0u);
        const bool paper = std::string(profile) == "paper";
        for (const verify::Violation& v : cert.violations) {
          RC_LOG() << v.check << '\n';
          // Holes and vertex fans are not yet guaranteed (mesh_properties.cpp); a
          // set without a surface has no face. Anything else, overlaying_face
          // (Rule 11) and interpolation_extra_vertex included, is a failure.
          RC_ASSERT(v.check == "non_manifold_vertex" || v.check == "empty_mesh" ||
                    v.check == "interpolation_missing_point" || (paper && v.check == "thin_triangle"));
        }
      } catch (const InputError& e) {
        RC_ASSERT(distinct_points(points).size() < 3);
        RC_ASSERT(std::string(e.what()).find("at least 3 are needed") != std::string::npos);
      }
    }
  });
}
