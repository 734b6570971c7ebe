// Deciding numbers of refusals whose quantity depends on the state of the run
// at the decision, recomputed by `sdg explain` from the points and the stage
// graphs and faces replayed from the trace (TraceIndex); the trace is not
// changed. Shape and text as cli/explain_deciding.hpp. The quantities
// (docs/spec/explain.md, "Deciding numbers"):
//   Rule 5  connection_length  |xz| of the connection of the path ends x, z
//           against path_conn_factormax × the longer end edge (the path ends
//           of SDG(4)'s surviving path runs, as Step 5 finds them); with a
//           Definition 2 refusal it is the other condition, which held
//   Rule 7  search_space_arc   the smallest angle between the line of e and
//           the midpoint connection v to the nearest edge e1 that the reading
//           would otherwise have taken (no common point; under
//           step6_partner = nearest_associated also almost parallel), in
//           SDG(5); < search_space_anglemin; its midpoint distance beside it
//   Rule 14 def5_sum_with_candidate  the largest Definition 5 value of the
//           completions around the witness point w that contain the
//           candidate, the faces at w inserted before the refusal kept,
//           against def5_optimal_sum, the largest value of all completions
//           (compared exactly, def5_angle_sum.hpp); a candidate that no
//           completion can contain gets the reason instead
#pragma once

#include "cli/explain_story.hpp"

#include "sdg/core/params.hpp"
#include "sdg/exact/rational.hpp"
#include "sdg/exact/triangle_intersection.hpp"
#include "sdg/rules/rule05_path_connection.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <vector>

namespace sdg::cli {

// The replay for one trace and its points: what several refusals need (the
// path ends of Step 5, SDG(6)'s adjacency and the intersection test of Rule
// 14) is computed once, on first use. `index` and `points`
// must outlive it.
class RunReplay {
 public:
  RunReplay(const TraceIndex& index, const std::vector<Point3>& points, Params params);
  // nullopt for an event without such a number (another rule, an acceptance,
  // or a state the replay cannot rebuild).
  std::optional<nlohmann::json> deciding_number(const TraceEvent& e) const;

 private:
  const std::vector<PathEnd>& path_ends() const;
  const TraceIndex& index_;
  const std::vector<Point3>& points_;
  Params params_;
  mutable std::optional<std::vector<PathEnd>> path_ends_;
  mutable std::optional<std::vector<std::vector<std::size_t>>> sdg6_;  // SDG(6)'s neighbours, for Rule 14
  mutable std::unique_ptr<TriangleIntersection> intersection_;           // Definition 5's test, for Rule 14
};

}  // namespace sdg::cli
