// `sdg reconstruct IN -o OUT [--upto K] [--stages-dir DIR] [--trace FILE]
//  [--param k=v]... [--params FILE] [--brute]`
#include "cli/commands.hpp"
#include "cli/param_options.hpp"

#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/pipeline.hpp"

#include <filesystem>
#include <iostream>

namespace sdg::cli {
namespace {

struct ReconstructOptions {
  std::string input, output, stages_dir, trace;
  int upto = kFinalStage;
  bool brute = false;
  ParamOptions params;
};

int run_reconstruct(const ReconstructOptions& o) {
  const Params params = o.params.resolve();
  const RawMesh raw = read_mesh_file(o.input);
  const PointSet points = make_point_set(raw.vertices, o.input);
  if (points.duplicates_merged > 0)
    std::cerr << "sdg: warning: " << points.duplicates_merged << " exact duplicate point(s) merged\n";
  Trace trace(!o.trace.empty());
  const Context context{points, params, o.brute};
  const PipelineResult result = run_pipeline(context, o.upto, trace);

  if (!o.stages_dir.empty()) {
    std::filesystem::create_directories(o.stages_dir);
    for (std::size_t k = 0; k < result.stages.size(); ++k)
      write_graph(o.stages_dir + "/sdg" + std::to_string(k + 1) + ".obj", points, result.stages[k]);
  }
  write_graph(o.output, points, result.stages.back());
  if (!o.trace.empty()) trace.write_json_lines(o.trace, points);

  std::cout << "points: " << points.input_size() << " read, " << points.size() << " distinct, "
            << points.duplicates_merged << " duplicates merged\n";
  for (std::size_t k = 0; k < result.stages.size(); ++k)
    std::cout << "SDG(" << k + 1 << "): " << result.stages[k].edge_count() << " edges, "
              << result.timings[k].seconds << " s\n";
  std::cout << "output: " << o.output << '\n';
  if (!o.stages_dir.empty()) std::cout << "stages: " << o.stages_dir << "/sdg1.obj ..\n";
  if (!o.trace.empty()) std::cout << "trace: " << o.trace << '\n';
  return 0;
}

}  // namespace

Runner add_reconstruct_command(CLI::App& app) {
  auto* sub = app.add_subcommand("reconstruct", "Run the algorithm on a point set");
  auto o = std::make_shared<ReconstructOptions>();
  sub->add_option("input", o->input, "Points: .xyz, .ply, .off or .obj")->required();
  sub->add_option("-o,--output", o->output, "Result: the last computed stage (.obj/.ply graph) or the mesh")
      ->required();
  sub->add_option("--upto", o->upto, "Stop after stage K (1..7)")->check(CLI::Range(1, kFinalStage));
  sub->add_option("--stages-dir", o->stages_dir, "Write DIR/sdg1.obj .. one file per computed stage");
  sub->add_option("--trace", o->trace, "Write every decision as JSON Lines");
  sub->add_flag("--brute", o->brute, "Use the literal brute-force form of every rule");
  o->params.add_to(*sub);
  return [o] { return run_reconstruct(*o); };
}

}  // namespace sdg::cli
