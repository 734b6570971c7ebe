// `sdg reconstruct IN -o OUT [--upto K] [--stages-dir DIR] [--trace FILE]
//  [--report FILE.json] [--param k=v]... [--params FILE] [--brute] [--threads N]
//  [--disable NAME]... [--enable NAME]...`
// With stage 7 computed, OUT is the mesh (.off/.ply/.obj), faces oriented
// consistently per orientable component (steps/step7_mesh_topology.hpp).
#include "cli/commands.hpp"
#include "cli/param_options.hpp"
#include "cli/reading_options.hpp"
#include "cli/rule_options.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/steps/step4_clustering.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

namespace sdg::cli {
namespace {

struct ReconstructOptions {
  std::string input, output, stages_dir, trace, report;
  int upto = kFinalStage;
  bool brute = false;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  ParamOptions params;
  RuleOptions rules;
  ReadingOptions readings;
};

int run_reconstruct(const ReconstructOptions& o) {
  const Params params = o.params.resolve();
  const RuleSet rules = o.rules.resolve();
  const ReadingSet readings = o.readings.resolve();
  const RawMesh raw = read_mesh_file(o.input);
  const PointSet points = make_point_set(raw.vertices, o.input);
  if (points.duplicates_merged > 0)
    std::cerr << "sdg: warning: " << points.duplicates_merged << " exact duplicate point(s) merged\n";
  Trace trace(!o.trace.empty());
  const Context context{points, params, o.brute, rules, o.threads, readings};
  // A progress line on stderr (stage and percentage), only when stderr is a terminal.
  Progress progress;
  if (isatty(STDERR_FILENO))
    progress = [](int step, double fraction) {
      std::fprintf(stderr, "\rsdg: step %d/7 %3.0f%%", step, 100 * fraction);
      if (step == kFinalStage && fraction >= 1) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    };
  const PipelineResult result =
      run_pipeline(context, o.upto, trace, progress, o.stages_dir.empty() ? KeepStages::kLast : KeepStages::kAll);
  if (progress && o.upto < kFinalStage) std::fprintf(stderr, "\n");

  const bool mesh = o.upto == kFinalStage;
  const MeshTopology topology = mesh_topology(points.points, result.faces);
  if (!o.stages_dir.empty()) {
    std::filesystem::create_directories(o.stages_dir);
    for (std::size_t k = 0; k < result.stages.size(); ++k)
      write_graph(o.stages_dir + "/sdg" + std::to_string(k + 1) + ".obj", points, result.stages[k]);
    if (mesh) write_mesh(o.stages_dir + "/mesh.obj", points, topology.oriented);
  }
  if (mesh)
    write_mesh(o.output, points, topology.oriented);
  else
    write_graph(o.output, points, result.stages.back());
  if (!o.trace.empty()) trace.write_json_lines(o.trace, points);

  nlohmann::json report;
  report["input"] = o.input;
  report["rules"] = {{"disabled", rules.disabled()}, {"user_rules", rules.user_rules()}, {"summary", rules.summary()}};
  report["readings"] = {{"profile", readings.profile_name()}, {"summary", readings.summary()}, {"values", nlohmann::json::object()}};
  for (const auto& [name, value] : readings.values()) report["readings"]["values"][name] = value;
  report["points"] = {{"read", points.input_size()}, {"distinct", points.size()},
                      {"duplicates_merged", points.duplicates_merged}};
  std::cout << "points: " << points.input_size() << " read, " << points.size() << " distinct, "
            << points.duplicates_merged << " duplicates merged\n";
  double total = 0;
  for (const StageTiming& t : result.timings) {
    std::cout << "SDG(" << t.step << "): " << t.edges << " edges, " << t.seconds << " s\n";
    report["stages"].push_back({{"step", t.step}, {"edges", t.edges}, {"seconds", t.seconds}});
    total += t.seconds;
  }
  if (o.upto >= 4) {  // Step 4's remark: the objects are the disjoint subgraphs
    const ObjectCount& objects = result.clustering.objects;
    std::cout << "objects after Step 4: " << objects.objects() << " (" << objects.with_edges << " with edges, "
              << objects.isolated_points << " isolated point(s))\n";
    report["objects_after_step4"] = {{"with_edges", objects.with_edges}, {"isolated_points", objects.isolated_points}};
  }
  if (mesh) {
    std::cout << "mesh: " << result.faces.size() << " faces, " << topology.components << " object(s), "
              << topology.boundary_loops << " boundary loop(s), " << topology.non_orientable_components
              << " non-orientable object(s), " << topology.vertices_without_face << " point(s) in no face\n";
    std::cout << "step 7: " << result.step7_pairs_considered << " edge pairs considered:";
    for (const auto& [verdict, count] : result.step7_verdicts) std::cout << ' ' << verdict << ' ' << count;
    std::cout << '\n';
    report["mesh"] = {{"faces", result.faces.size()},
                      {"objects", topology.components},
                      {"boundary_loops", topology.boundary_loops},
                      {"boundary_edges", topology.boundary_edges},
                      {"non_orientable_objects", topology.non_orientable_components},
                      {"non_manifold_edges", topology.non_manifold_edges},
                      {"points_in_no_face", topology.vertices_without_face}};
    report["step7"] = {{"edge_pairs_considered", result.step7_pairs_considered},
                       {"verdicts", result.step7_verdicts}};
  }
  report["seconds"] = total;
  report["output"] = o.output;
  std::cout << "time: " << total << " s\n";
  if (!o.report.empty())
    write_file_atomically(o.report, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  std::cout << "output: " << o.output << '\n';
  if (!o.stages_dir.empty()) std::cout << "stages: " << o.stages_dir << "/sdg1.obj .." << (mesh ? " mesh.obj" : "") << '\n';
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
  sub->add_option("--report", o->report, "Write the summary as JSON");
  sub->add_flag("--brute", o->brute, "Use the literal brute-force form of every rule");
  sub->add_option("--threads", o->threads,
                  "Threads for the parallel candidate evaluations (default: the hardware's concurrency); "
                  "the output is identical for every value")
      ->check(CLI::Range(1u, 1024u));
  o->params.add_to(*sub);
  o->rules.add_to(*sub);
  o->readings.add_to(*sub);
  return [o] { return run_reconstruct(*o); };
}

}  // namespace sdg::cli
