// Degenerate input never crashes: duplicates, collinear and coplanar sets, and
// 1–3 points give the documented error (InputError: fewer than 3 distinct
// points) or a valid EMST (docs/spec/input.md).
#include "generators.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/steps/step1_emst.hpp"

#include <rapidcheck/catch.h>

using namespace sdg;
using namespace sdg::proptest;

TEST_CASE("degenerate input properties", "[proptest][degenerate]") {
  rc::prop("few points, duplicates, collinear or coplanar: a valid tree or the documented error", [] {
    const auto count = *rc::gen::inRange<std::size_t>(1, 12);
    const auto kind = *rc::gen::inRange(0, 3);  // 0 any, 1 collinear, 2 coplanar
    std::vector<Point3> points;
    for (std::size_t i = 0; i < count; ++i) {
      const Rational t = *rc::gen::inRange(-3, 4), u = *rc::gen::inRange(-3, 4), v = *rc::gen::inRange(-3, 4);
      if (kind == 1) points.push_back({t, 2 * t, -t});
      else if (kind == 2) points.push_back({t, u, t + u});
      else points.push_back({t, u, v});
    }
    const auto copies = *rc::gen::inRange<std::size_t>(0, 4);  // exact duplicates of the first point
    for (std::size_t i = 0; i < copies; ++i) points.push_back(points.front());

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
}
