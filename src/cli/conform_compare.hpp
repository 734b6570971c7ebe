// Comparing another implementation's output folder with sdg's run on the same
// input, stage by stage (docs/spec/conformance.md): for every stage file and
// mesh the other implementation wrote, "identical" or the first differing
// element in sdg's decision order, with sdg's own account of that element from
// its trace (which rule added or refused it, the witness, an exact tie).
#pragma once

#include "cli/explain_story.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/core/params.hpp"
#include "sdg/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sdg::cli {

// sdg's side of one comparison: the points, the stages and faces of a run up
// to `upto`, and its trace by input indices.
struct SdgRun {
  const PointSet& points;
  const Params& params;
  const PipelineResult& result;
  const TraceIndex& trace;
  int upto = kFinalStage;
};

// The stages (1..7) and mesh that `dir` holds in a documented form: sdgK.obj or
// sdgK.edges, mesh.obj, mesh.faces, mesh.off or mesh.ply. The highest stage
// sdg must compute to compare them (7 when a mesh is present); 0 when none.
int highest_stage_written(const std::string& dir);

// One entry per stage written (and "mesh"), in stage order:
//   {"stage": "SDG(2)", "file": "sdg2.obj", "verdict": "identical" | "different" | "unreadable",
//    "sdg_elements": n, "their_elements": m, "only_sdg": a, "only_theirs": b,
//    "after_earlier_difference": bool,
//    "first": {"edge" | "face": [...], "sdg": "...", "theirs": "...", "explanation": "...",
//              "decisions": ["[trace line 12] Step 1, emst: added edge 3–4", ...],
//              "decisions_at_end_points": [...], "tie": "...", "leaf_geometry": "..."}}
nlohmann::json compare_stages(const SdgRun& sdg, const std::string& dir);

}  // namespace sdg::cli
