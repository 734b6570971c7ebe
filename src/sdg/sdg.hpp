// sdg — Mencl & Müller's graph-based surface reconstruction, exact.
// The one public header for programs that embed the library:
//
//   #include <sdg/sdg.hpp>
//   std::vector<sdg::Point3> points = ...;          // exact rationals
//   sdg::Result r = sdg::reconstruct(points, sdg::Params());
//   for (const sdg::Face& f : r.mesh) ...           // indices into `points`
//
// Rules can be switched off by name and user-defined rules added through
// Options::rules (sdg/rules/rule_set.hpp, docs/spec/rules.md).
// Everything is exact (GMP rationals, certified predicates); the result does
// not depend on the order of the input points (docs/spec/input.md). Exact
// duplicates are merged: their first occurrence is the mesh vertex.
#pragma once

#include "sdg/core/face.hpp"
#include "sdg/core/params.hpp"
#include "sdg/core/readings.hpp"
#include "sdg/core/point_set.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/core/verdict.hpp"
#include "sdg/exact/rational.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/graph/trace.hpp"
#include "sdg/rules/registry.hpp"
#include "sdg/rules/rule_set.hpp"

#include <map>
#include <string>
#include <vector>

namespace sdg {

struct Options {
  bool brute = false;   // the literal brute-force form of every rule (slow; same result)
  bool trace = false;   // collect every decision in Result::trace
  RuleSet rules;        // rules disabled and user-defined rules added (sdg/rules/rule_set.hpp)
  ReadingSet readings;  // the reading of every ambiguous sentence (sdg/core/readings.hpp)
};

struct StageReport {
  int step;
  std::size_t edges;
  double seconds;
};

struct Report {
  std::size_t points_read = 0, points_distinct = 0, duplicates_merged = 0;
  std::vector<StageReport> stages;             // Steps 1..7
  std::size_t faces = 0;
  std::size_t objects = 0;                     // connected through shared edges
  std::size_t boundary_loops = 0;
  std::size_t non_orientable_objects = 0;
  std::size_t points_in_no_face = 0;
  std::size_t edge_pairs_considered = 0;       // Step 7
  std::map<std::string, std::size_t> step7_verdicts;
};

struct Result {
  PointSet points;            // canonical order; input_index / canonical_of_input map both ways
  std::vector<Face> mesh;     // INPUT point indices, oriented per orientable object
  std::vector<Sdg> stages;    // SDG(1) .. SDG(7) over canonical indices (points.points)
  Trace trace;                // when Options::trace; candidates in canonical indices
  Report report;
};

// The complete algorithm (Steps 1–7). Throws InputError for fewer than three
// distinct points, std::invalid_argument for invalid parameters or a rule set
// that fails RuleSet::check().
Result reconstruct(const std::vector<Point3>& points, const Params& params = Params(),
                   const Options& options = Options());

}  // namespace sdg
