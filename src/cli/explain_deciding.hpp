// The number that decided a refusal, recomputed by `sdg explain` from the
// points and the refusal's candidate and witness (the trace itself is not
// changed): the quantity the rule compares, named for what it is, its value,
// the threshold under the parameter's own name, and whether the exact
// comparison (sdg/exact/angle_predicates.hpp) puts the quantity beyond the
// threshold. The value in degrees is display only; the comparison is exact.
// The quantities (docs/spec/explain.md, "Deciding numbers"):
//   Rule 1  overlay_plane_angle  the angle between the planes of the
//           tetrahedron abcd's two faces at ab (or at cd), 180° minus the
//           interior dihedral angle, < edge_overlay_anglemin
//   Rule 2  thin_angle           the angle at a or b in the triangle abp, < thin_triangle_anglemin
//   Rule 5  path_angle           Definition 2 at a path end x: the angle at x between
//           the connection xz and the path's end edge xy (the witness), < path_classifier_anglemin
//   Rule 6  quadri_edge_angle    the angle at x between the new edge xy and the
//           witness edge xw, < quadri_edge_anglemin
//   Def. 4  line_angle           the smaller angle between the lines of e and of
//           the nearest edge e1 of its search space, >= almost_parallel_classifier_anglemax
//   Rule 11 overlay_dihedral     the interior dihedral angle at an edge xy of the
//           triangle between it and x y q (q the witness point over it; the
//           smallest of the three), <= overlay_anglemin ("exceed" fails)
//   Rule 12 fold_dihedral        the interior dihedral angle between the
//           candidate and the witness face at their common edge, < facepair_anglemin
//   Rule 13 edge_pair_angle      the angle of the edge pair at p, > edgepair_anglemax
// Thresholds are the parameters given to explain (--param/--params; the
// defaults otherwise): a trace made with other parameters shows "not beyond".
#pragma once

#include "cli/explain_deciding_replay.hpp"
#include "cli/explain_story.hpp"
#include "cli/trace_events.hpp"

#include "sdg/core/params.hpp"
#include "sdg/exact/rational.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sdg::cli {

// {"quantity", "value" (degrees), "at" (input indices), "relation" ("<", "<=", ">"),
//  "threshold" (the parameter's name), "threshold_value", "decides" (exact)};
// nullopt for an event without a deciding number here (an acceptance, another
// rule, or an index outside the points).
std::optional<nlohmann::json> deciding_number(const TraceEvent& e, const std::vector<Point3>& points,
                                              const Params& params);

// "thin_angle = 9.43° at 206 < 10° (thin_triangle_anglemin)".
std::string deciding_text(const nlohmann::json& deciding);

// Every event object of a story (an object with "line" and "sentence") whose
// event has a deciding number (here, or cli/explain_deciding_replay.hpp when it
// needs the run's state) gains "deciding" and the text after its sentence.
// Prepared once for many stories; `index` and `points` must outlive it.
class DecidingNumbers {
 public:
  DecidingNumbers(const TraceIndex& index, const std::vector<Point3>& points, Params params);
  void add_to(nlohmann::json& story) const;
  std::optional<nlohmann::json> of(const TraceEvent& e) const;

 private:
  void add_to_events(nlohmann::json& j) const;
  RunReplay replay_;
  std::map<std::size_t, const TraceEvent*> by_line_;
  const std::vector<Point3>& points_;
  Params params_;
};

}  // namespace sdg::cli
