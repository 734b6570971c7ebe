// `sdg reconstruct IN -o OUT [--upto K] [--stages-dir DIR] [--trace FILE]
//  [--report FILE.json] [--format F] [--output-format F] [--quiet]
//  [--require-valid] [--param k=v]... [--params FILE] [--brute] [--threads N]
//  [--disable NAME]... [--enable NAME]...`
// With stage 7 computed, OUT is the mesh (.off/.ply/.obj/.stl), faces oriented
// consistently per orientable component (steps/step7_mesh_topology.hpp).
// Every output path is checked before the input is read; the mesh's defects
// are printed and written to the report, with a warning when they keep the
// mesh from certifying.
#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "cli/param_options.hpp"
#include "cli/reading_options.hpp"
#include "cli/progress.hpp"
#include "cli/rule_options.hpp"
#include "sdg/graph/clustering.hpp"
#include "sdg/io/atomic_file.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/point_extent.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/trace_writer.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"
#include "verify/certify.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <thread>
#include <utility>

namespace sdg::cli {
namespace {

struct ReconstructOptions {
  std::string input, output, stages_dir, trace, report, format, output_format;
  int upto = kFinalStage;
  bool brute = false, quiet = false, require_valid = false;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  ParamOptions params;
  RuleOptions rules;
  ReadingOptions readings;
};

// Fails, before anything is read or computed, on an output that cannot be written.
void check_outputs(const ReconstructOptions& o) {
  check_output_file(o.output, "-o");
  try {
    if (o.upto == kFinalStage)
      mesh_output_format(o.output, o.output_format);
    else
      graph_output_format(o.output, o.output_format);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(o.output == "-" || !o.output_format.empty() ? e.what() : std::string("-o ") + e.what());
  }
  if (!o.report.empty()) check_output_file(o.report, "--report");
  if (!o.trace.empty()) check_output_file(o.trace, "--trace");
  if (!o.stages_dir.empty()) check_output_folder(o.stages_dir, "--stages-dir");
  const std::vector<std::string> to_stdout = {o.output, o.report, o.trace};
  if (std::count(to_stdout.begin(), to_stdout.end(), "-") > 1)
    throw std::invalid_argument("only one of -o, --report and --trace can be '-' (standard output)");
}

// The mesh as `sdg verify` reads it back: the input points in input order
// (rebuilt from the canonical points, which are the same numbers), faces by
// input index.
RawMesh as_written(const PointSet& points, const std::vector<Face>& faces) {
  RawMesh mesh{{}, {}, ""};
  mesh.vertices.reserve(points.input_size());
  for (std::size_t c : points.canonical_of_input) mesh.vertices.push_back(points.points[c]);
  for (const Face& f : faces)
    mesh.faces.push_back({points.input_index[f[0]], points.input_index[f[1]], points.input_index[f[2]]});
  return mesh;
}

verify::CheckOptions check_options(const Params& params) {
  verify::CheckOptions options;  // the bounds the mesh was built with
  options.bounds.facepair_anglemin = params.facepair_anglemin;
  options.bounds.thin_triangle_anglemin = params.thin_triangle_anglemin;
  options.bounds.overlay_anglemin = params.overlay_anglemin;
  return options;
}

int run_reconstruct(const ReconstructOptions& o) {
  check_outputs(o);
  const Params params = o.params.resolve();
  const RuleSet rules = o.rules.resolve();
  const ReadingSet readings = o.readings.resolve();
  RawMesh raw = read_mesh_file(o.input, o.format);
  const std::string name = input_name(o.input);
  if (!raw.ignored.empty()) std::cerr << "sdg: note: " << name << ": " << raw.ignored << " ignored (only x y z are used)\n";
  if (!raw.faces.empty()) std::cerr << "sdg: note: " << name << ": its " << raw.faces.size() << " faces are ignored\n";
  // The input's own copy of the points is not kept beside the canonical one.
  const PointSet points = make_point_set(std::move(raw.vertices), name);
  if (points.duplicates_merged > 0)
    std::cerr << "sdg: warning: " << points.duplicates_merged << " exact duplicate point(s) merged\n";
  const bool mesh = o.upto == kFinalStage;
  if (mesh && all_on_one_line(points.points))
    throw InputError(name + ": no surface: all " + std::to_string(points.size()) +
                     " distinct points lie on one line, so no triangle is possible");
  Trace trace(!o.trace.empty());
  const Context context{points, params, o.brute, rules, o.threads, readings};
  ProgressDisplay display = pipeline_display(progress_style_for_stderr(o.quiet), o.upto);
  const PipelineResult result = run_pipeline(context, o.upto, trace, pipeline_progress(display),
                                             o.stages_dir.empty() ? KeepStages::kLast : KeepStages::kAll);
  display.close();
  if (mesh && result.faces.empty())
    throw InputError(name + ": no surface: Step 7 formed no triangle" +
                     (all_in_one_plane(points.points) ? std::string(" (all points lie in one plane)") : "") +
                     "; nothing written");

  const MeshTopology topology = mesh_topology(points.points, result.faces);
  if (!o.stages_dir.empty()) {
    std::filesystem::create_directories(o.stages_dir);
    for (std::size_t k = 0; k < result.stages.size(); ++k)
      write_graph(o.stages_dir + "/sdg" + std::to_string(k + 1) + ".obj", points, result.stages[k]);
    if (mesh) write_mesh(o.stages_dir + "/mesh.obj", points, topology.oriented);
  }
  if (mesh)
    write_mesh(o.output, points, topology.oriented, o.output_format);
  else
    write_graph(o.output, points, result.stages.back(), o.output_format);
  if (!o.trace.empty()) write_trace(o.trace, trace, points);

  // The summary goes to stdout, unless stdout carries an output.
  std::ostream& say = o.output == "-" || o.report == "-" || o.trace == "-" ? std::cerr : std::cout;
  nlohmann::json report;
  report["input"] = o.input;
  report["rules"] = {{"disabled", rules.disabled()}, {"user_rules", rules.user_rules()}, {"summary", rules.summary()}};
  report["readings"] = {{"profile", readings.profile_name()}, {"summary", readings.summary()}, {"values", nlohmann::json::object()}};
  for (const auto& [name, value] : readings.values()) report["readings"]["values"][name] = value;
  report["points"] = {{"read", points.input_size()}, {"distinct", points.size()},
                      {"duplicates_merged", points.duplicates_merged}};
  say << "points: " << points.input_size() << " read, " << points.size() << " distinct, "
      << points.duplicates_merged << " duplicates merged\n";
  double total = 0;
  for (const StageTiming& t : result.timings) {
    say << "SDG(" << t.step << "): " << t.edges << " edges, " << t.seconds << " s\n";
    report["stages"].push_back({{"step", t.step}, {"edges", t.edges}, {"seconds", t.seconds}});
    total += t.seconds;
  }
  if (o.upto >= 4) {  // Step 4's remark: the objects are the disjoint subgraphs
    const ObjectCount& objects = result.clustering.objects;
    say << "objects after Step 4: " << objects.objects() << " (" << objects.with_edges << " with edges, "
        << objects.isolated_points << " isolated point(s))\n";
    report["objects_after_step4"] = {{"with_edges", objects.with_edges}, {"isolated_points", objects.isolated_points}};
  }
  int status = 0;
  if (mesh) {
    say << "mesh: " << result.faces.size() << " faces, " << topology.components << " piece(s), "
        << topology.boundary_loops << " boundary loop(s), " << topology.bowtie_vertices << " bow-tie vertex(es), "
        << topology.vertices_without_face << " unused point(s), " << topology.non_orientable_components
        << " non-orientable piece(s)\n";
    say << "step 7: " << result.step7_pairs_considered << " edge pairs considered:";
    for (const auto& [verdict, count] : result.step7_verdicts) say << ' ' << verdict << ' ' << count;
    say << '\n';
    report["mesh"] = {{"faces", result.faces.size()},
                      {"objects", topology.components},
                      {"boundary_loops", topology.boundary_loops},
                      {"boundary_edges", topology.boundary_edges},
                      {"non_orientable_objects", topology.non_orientable_components},
                      {"non_manifold_edges", topology.non_manifold_edges},
                      {"points_in_no_face", topology.vertices_without_face}};
    report["defects"] = {{"pieces", topology.components},
                         {"boundary_loops", topology.boundary_loops},
                         {"bowtie_vertices", topology.bowtie_vertices},
                         {"unused_points", topology.vertices_without_face}};
    report["step7"] = {{"edge_pairs_considered", result.step7_pairs_considered},
                       {"verdicts", result.step7_verdicts}};
    // Bow-tie vertices, edges with more than two faces and unused points each keep
    // `sdg verify --points` from certifying; the full checker runs with --require-valid.
    if (topology.bowtie_vertices > 0 || topology.non_manifold_edges > 0 || topology.vertices_without_face > 0)
      std::cerr << "sdg: warning: the mesh would not certify: " << topology.bowtie_vertices << " bow-tie vertex(es), "
                << topology.non_manifold_edges << " edge(s) with more than two faces, "
                << topology.vertices_without_face << " unused point(s) (sdg verify MESH --points IN tells more)\n";
    if (o.require_valid) {
      const RawMesh written = as_written(points, topology.oriented);
      const verify::Certificate certificate = verify::certify(written, &written.vertices, check_options(params));
      report["certified"] = certificate.valid;
      say << "certificate: " << (certificate.valid ? "VALID" : "INVALID") << '\n';
      if (!certificate.valid) {
        std::cerr << "sdg: error: --require-valid: the mesh does not certify:";
        for (const verify::Violation& v : certificate.violations) std::cerr << ' ' << v.check << ' ' << v.count;
        std::cerr << '\n';
        status = 1;
      }
    }
  }
  report["seconds"] = total;
  report["output"] = o.output;
  say << "time: " << total << " s\n";
  if (!o.report.empty()) {
    if (o.report == "-")
      std::cout << report.dump(2) << '\n';
    else
      write_file_atomically(o.report, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  }
  say << "output: " << o.output << '\n';
  if (!o.stages_dir.empty()) say << "stages: " << o.stages_dir << "/sdg1.obj .." << (mesh ? " mesh.obj" : "") << '\n';
  if (!o.trace.empty()) say << "trace: " << o.trace << '\n';
  return status;
}

}  // namespace

Runner add_reconstruct_command(CLI::App& app) {
  auto* sub = app.add_subcommand("reconstruct", "Run the algorithm on a point set");
  sub->footer(
      "Every output path is checked before the input is read; existing files are replaced.\n"
      "Exit status: 0 success, 1 --require-valid and the mesh does not certify, 2 unreadable input,\n"
      "an output that cannot be written, no surface possible (all points on one line, or no triangle\n"
      "formed) or bad usage, 3 internal error.\n"
      "Example: sdg reconstruct kitten.xyz -o kitten.ply --report report.json");
  auto o = std::make_shared<ReconstructOptions>();
  sub->add_option("input", o->input, "Points: .xyz, .pwn, .ply, .off or .obj; '-' reads standard input")->required();
  sub->add_option("-o,--output", o->output,
                  "Result: the mesh (.off/.ply/.obj/.stl), or with --upto the last stage (.obj/.ply graph); "
                  "'-': standard output (with --output-format)")
      ->required();
  sub->add_option("--format", o->format, "Input format, overriding the extension: xyz, pwn, ply, off or obj");
  sub->add_option("--output-format", o->output_format, "Format of -o, overriding its extension");
  sub->add_option("--upto", o->upto, "Stop after stage K (1..7)")->check(CLI::Range(1, kFinalStage));
  sub->add_option("--stages-dir", o->stages_dir, "Write DIR/sdg1.obj .. one file per computed stage");
  sub->add_option("--trace", o->trace, "Write every decision as JSON Lines");
  sub->add_option("--report", o->report, "Write the summary as JSON ('-': standard output)");
  sub->add_flag("--quiet", o->quiet, "No progress display on stderr");
  sub->add_flag("--require-valid", o->require_valid,
                "Certify the mesh with the checker (as sdg verify --points IN, with the bounds of the "
                "parameters used) and exit 1 when it is invalid");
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
