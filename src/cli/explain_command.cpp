// `sdg explain TRACE_OR_INPUT (--edge I J | --face I J K | --point I) [--json]
//  [--points IN]`: the story of one element through the stages
// (cli/explain_story.hpp). A .jsonl argument is a trace of `sdg reconstruct
// --trace`; anything else is a point file, reconstructed here with the trace
// kept in memory (--param/--params/--brute as for reconstruct). With the
// points (the input, or --points with a trace) every refusal with a deciding
// number (cli/explain_deciding.hpp) states it against its threshold, the
// parameters being those given here; an edge of SDG(3) gets Rule 3's numbers
// at both end points recomputed (cli/explain_rule03.hpp), kept or deleted. Indices are those of the input file.
// Exit status 0, or 2 for bad usage or input.
#include "cli/commands.hpp"
#include "cli/explain_deciding.hpp"
#include "cli/explain_rule03.hpp"
#include "cli/explain_story.hpp"
#include "cli/pipeline_run.hpp"

#include "sdg/io/raw_mesh.hpp"

#include <iostream>
#include <memory>

namespace sdg::cli {
namespace {

struct ExplainOptions {
  std::string source, points;
  std::vector<std::size_t> edge, face;
  std::size_t point = 0;
  bool json = false;
  AlgorithmOptions algorithm;
};

std::vector<std::array<double, 3>> doubles_of(const std::vector<Point3>& points) {
  std::vector<std::array<double, 3>> out;
  for (const Point3& p : points) out.push_back({p.x.get_d(), p.y.get_d(), p.z.get_d()});
  return out;
}

int run_explain(const ExplainOptions& o, const CLI::App& sub) {
  std::vector<TraceEvent> events;
  std::vector<Point3> points;  // exact, input order (empty: a trace without --points)
  if (is_trace_file(o.source)) {
    events = read_trace_file(o.source);
    if (!o.points.empty()) points = read_mesh_file(o.points).vertices;
  } else {
    const PipelineRun run = run_on_input(o.source, o.algorithm, true);
    events = trace_events(run.trace, run.points);
    points = read_mesh_file(o.source).vertices;
  }
  const std::vector<std::array<double, 3>> coordinates = doubles_of(points);
  const TraceIndex index(std::move(events));
  const std::size_t n = coordinates.empty() ? index.point_count_hint() : coordinates.size();
  auto check = [&](std::size_t i) {
    if (i >= n) throw std::invalid_argument("point index " + std::to_string(i) + " out of range (" + std::to_string(n) + " points)");
  };
  nlohmann::json story;
  if (sub.count("--edge")) {
    for (std::size_t i : o.edge) check(i);
    story = edge_story(index, make_edge(o.edge[0], o.edge[1]));
  } else if (sub.count("--face")) {
    for (std::size_t i : o.face) check(i);
    story = face_story(index, make_triangle(o.face[0], o.face[1], o.face[2]));
  } else {
    check(o.point);
    story = point_story(index, o.point, coordinates.empty() ? nullptr : &coordinates);
  }
  const Params params = o.algorithm.params.resolve();
  if (!points.empty()) DecidingNumbers(index, points, params).add_to(story);
  if (!points.empty() && sub.count("--edge")) {
    const nlohmann::json rule03 = rule03_story(index, points, params, make_edge(o.edge[0], o.edge[1]));
    if (!rule03.is_null()) story["rule03"] = rule03;
  }
  if (o.json)
    std::cout << story.dump(2) << '\n';
  else
    std::cout << story_text(story) << (story.contains("rule03") ? rule03_text(story["rule03"]) : "");
  return 0;
}

}  // namespace

Runner add_explain_command(CLI::App& app) {
  auto* sub = app.add_subcommand("explain", "Tell the story of an edge, a face or a point through the stages");
  sub->footer("Exit status: 0 success, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg explain trace.jsonl --edge 233 750");
  auto o = std::make_shared<ExplainOptions>();
  sub->add_option("source", o->source, "A trace (.jsonl from reconstruct --trace) or a point file")->required();
  auto* edge = sub->add_option("--edge", o->edge, "The edge I J (input indices)")->expected(2);
  auto* face = sub->add_option("--face", o->face, "The face I J K (input indices)")->expected(3);
  auto* point = sub->add_option("--point", o->point, "The point I (input index)");
  edge->excludes(face)->excludes(point);
  face->excludes(point);
  sub->add_flag("--json", o->json, "Write the story as JSON");
  sub->add_option("--points", o->points, "With a trace: the input points (for the Definition 5 sum and the deciding numbers of refusals)");
  o->algorithm.add_to(*sub);
  sub->callback([sub] {
    if (!sub->count("--edge") && !sub->count("--face") && !sub->count("--point"))
      throw CLI::ValidationError("explain", "one of --edge, --face, --point is required");
  });
  return [o, sub] { return run_explain(*o, *sub); };
}

}  // namespace sdg::cli
