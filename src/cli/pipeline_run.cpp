#include "cli/pipeline_run.hpp"

#include "sdg/io/raw_mesh.hpp"

#include <iostream>

namespace sdg::cli {

PipelineRun run_on_input(const std::string& input, const AlgorithmOptions& options, bool with_trace) {
  const Params params = options.params.resolve();
  const RuleSet rules = options.rules.resolve();
  const RawMesh raw = read_mesh_file(input);
  PipelineRun run{make_point_set(raw.vertices, input), Trace(with_trace), {}};
  if (run.points.duplicates_merged > 0)
    std::cerr << "sdg: warning: " << run.points.duplicates_merged << " exact duplicate point(s) merged\n";
  const Context context{run.points, params, options.brute, rules, options.threads, options.readings.resolve()};
  run.result = run_pipeline(context, kFinalStage, run.trace);
  return run;
}

bool is_trace_file(const std::string& path) {
  return path.size() > 6 && path.compare(path.size() - 6, 6, ".jsonl") == 0;
}

}  // namespace sdg::cli
