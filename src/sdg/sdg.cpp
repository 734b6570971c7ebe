#include "sdg/sdg.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"

namespace sdg {

Result reconstruct(const std::vector<Point3>& points, const Params& params, const Options& options) {
  Result result{make_point_set(points, "sdg::reconstruct"), {}, {}, Trace(options.trace), {}};
  const Context context{result.points, params, options.brute, options.rules, 1, options.readings};
  PipelineResult run = run_pipeline(context, kFinalStage, result.trace);
  const MeshTopology topology = mesh_topology(result.points.points, run.faces);
  for (const Face& f : topology.oriented)
    result.mesh.push_back({result.points.input_index[f[0]], result.points.input_index[f[1]],
                           result.points.input_index[f[2]]});
  Report& r = result.report;
  r.points_read = result.points.input_size();
  r.points_distinct = result.points.size();
  r.duplicates_merged = result.points.duplicates_merged;
  for (const StageTiming& t : run.timings) r.stages.push_back({t.step, t.edges, t.seconds});
  r.faces = run.faces.size();
  r.objects = topology.components;
  r.boundary_loops = topology.boundary_loops;
  r.non_orientable_objects = topology.non_orientable_components;
  r.points_in_no_face = topology.vertices_without_face;
  r.edge_pairs_considered = run.step7_pairs_considered;
  r.step7_verdicts = run.step7_verdicts;
  result.stages = std::move(run.stages);
  return result;
}

}  // namespace sdg
