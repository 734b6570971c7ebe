// `sdg view IN_OR_STAGES -o viewer.html [--trace T] [--disable NAME]...`: one self-contained HTML
// file (works from file://, no network) that steps through the point set,
// SDG(1) .. SDG(6) and the triangle filling in insertion order, and explains
// a clicked point, edge or face with the texts of `sdg explain` (with the
// deciding numbers of refusals when IN is a point file; picked with
// depth among what is drawn), finds an index typed in and outlines Step 7's
// refused edge pairs by the rule that refused them. The page is
// tools/viewer/ assembled at build time with its pinned npm libraries
// (build/viewer/viewer_template.html; SDG_VIEWER_TEMPLATE overrides the path);
// this command fills in the data. IN_OR_STAGES: a point file (reconstructed
// here, with the trace) or a `--stages-dir` folder (with --trace for the
// explanations). The page names the rule set (--disable/--enable, recorded in
// the trace's first line; docs/spec/rules.md).
#include "cli/commands.hpp"
#include "cli/explain_deciding.hpp"
#include "cli/explain_story.hpp"
#include "cli/packed_text.hpp"
#include "cli/pipeline_run.hpp"
#include "cli/stage_scene.hpp"
#include "cli/picture_caption.hpp"
#include "cli/svg_picture.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace sdg::cli {
namespace {

struct ViewOptions {
  std::string source, output, trace;
  AlgorithmOptions algorithm;
};

std::string template_path() {
  if (const char* env = std::getenv("SDG_VIEWER_TEMPLATE")) return env;
  return SDG_VIEWER_TEMPLATE;
}

void replace_once(std::string& text, const std::string& marker, const std::string& by) {
  const auto at = text.find(marker);
  if (at == std::string::npos) throw std::runtime_error("viewer template without " + marker);
  text.replace(at, marker.size(), by);
}

nlohmann::json scene_data(const StageScene& scene) {
  nlohmann::json data;
  std::vector<double> points;
  for (const auto& p : scene.points) points.insert(points.end(), p.begin(), p.end());
  data["points"] = points;
  std::map<std::pair<std::size_t, std::size_t>, std::array<unsigned, 3>> edges;  // step, features, stage mask
  for (std::size_t k = 0; k < scene.stages.size(); ++k)
    for (const SceneEdge& e : scene.stages[k]) {
      auto [it, fresh] = edges.try_emplace({e.a, e.b}, std::array<unsigned, 3>{unsigned(e.step), 0u, 0u});
      it->second[1] |= e.features;
      it->second[2] |= 1u << k;
    }
  std::vector<std::size_t> flat;
  for (const auto& [e, info] : edges) flat.insert(flat.end(), {e.first, e.second, info[0], info[1], info[2]});
  data["edges"] = flat;
  std::vector<std::size_t> faces;
  for (const auto& f : scene.faces) faces.insert(faces.end(), f.begin(), f.end());
  data["faces"] = faces;
  data["stages"] = scene.stages.size();
  data["up"] = choose_up_axis(scene.points);
  data["has_mesh"] = scene.has_mesh;
  data["colours"] = {{"ring", kRingColour},     {"path", kPathColour},     {"deleted", kDeletedColour},
                     {"border", kBorderColour}, {"bowtie", kBowtieColour}, {"fold", kFoldColour}};
  data["bowties"] = bowtie_vertices(scene.faces);
  data["folds"] = fold_edges(scene.faces);
  for (int s = 0; s <= 7; ++s) {
    data["colours"]["steps"][std::to_string(s)] = step_colour(s);
    data["titles"].push_back(stage_title(s));
    data["captions"].push_back(stage_caption(s));
  }
  return data;
}

// Step 7's refused edge pairs, each triangle once per refusing rule (its
// first refusal): data.refusals flat [a, b, c, rule index, trace line],
// data.refusal_rules the rule names, data.refusal_titles their titles.
void add_refusals(nlohmann::json& data, const std::vector<TraceEvent>& events) {
  std::map<std::string, std::size_t> rule_index;
  std::set<std::pair<Triangle, std::string>> seen;
  std::vector<std::size_t> flat;
  for (const TraceEvent& e : events) {
    if (e.step != 7 || e.accepted || e.candidate.size() != 3 || e.rule == "face_exists") continue;
    const Triangle t = make_triangle(e.candidate[0], e.candidate[1], e.candidate[2]);
    if (!seen.insert({t, e.rule}).second) continue;
    const auto [it, fresh] = rule_index.try_emplace(e.rule, rule_index.size());
    flat.insert(flat.end(), {e.candidate[0], e.candidate[1], e.candidate[2], it->second, e.line});
  }
  std::vector<std::string> names(rule_index.size()), titles(rule_index.size());
  for (const auto& [name, i] : rule_index) names[i] = name, titles[i] = rule_name(name);
  data["refusals"] = flat;
  data["refusal_rules"] = names;
  data["refusal_titles"] = titles;
}

// At most this many characters of a story go into the page (the file stays small).
constexpr std::size_t kStoryChars = 1200;

std::string brief(std::string text) {
  if (text.size() <= kStoryChars) return text;
  std::size_t cut = text.rfind('\n', kStoryChars);
  if (cut == std::string::npos) cut = kStoryChars;
  return text.substr(0, cut) + "\n… (sdg explain tells the whole story)\n";
}

// The texts of `sdg explain` for every point, every edge of a stage and every face.
// deciding: the deciding numbers of refusals, when the exact points are known.
nlohmann::json explanations(const StageScene& scene, const TraceIndex& index, const DecidingNumbers* deciding) {
  nlohmann::json out = {{"point", nlohmann::json::object()}, {"edge", nlohmann::json::object()},
                        {"face", nlohmann::json::object()}};
  auto text = [&](nlohmann::json story) {
    if (deciding) deciding->add_to(story);
    return brief(story_text(story));
  };
  for (std::size_t p = 0; p < scene.points.size(); ++p)
    out["point"][std::to_string(p)] = text(point_story(index, p, &scene.points));
  std::set<Edge> edges;
  for (const auto& stage : scene.stages)
    for (const SceneEdge& e : stage) edges.insert({e.a, e.b});
  for (const Edge& e : edges)
    out["edge"][std::to_string(e.first) + " " + std::to_string(e.second)] = text(edge_story(index, e));
  for (const auto& f : scene.faces) {
    const Triangle t = make_triangle(f[0], f[1], f[2]);
    out["face"][std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2])] =
        text(face_story(index, t));
  }
  return out;
}

int run_view(const ViewOptions& o) {
  const std::string path = template_path();
  if (!std::filesystem::exists(path))
    throw std::runtime_error("the viewer page " + path + " is missing: the build installs its npm libraries " +
                             "(tools/viewer, npm ci); rebuild with the npm registry reachable (see build/viewer/npm.log)");
  StageScene scene;
  std::unique_ptr<TraceIndex> index;
  std::vector<TraceEvent> events;
  std::vector<Point3> exact;  // input order, from a point file (the deciding numbers of refusals)
  if (std::filesystem::is_directory(o.source)) {
    scene = scene_from_stages_dir(o.source);
    if (!o.trace.empty()) events = read_trace_file(o.trace);
  } else {
    const PipelineRun run = run_on_input(o.source, o.algorithm, true);
    exact = read_mesh_file(o.source).vertices;
    scene = scene_from_pipeline(run.points, run.result);
    events = trace_events(run.trace, run.points);
  }
  nlohmann::json data = scene_data(scene);
  data["source"] = o.source;
  // The rule set that produced the stages: the trace's first line (docs/spec/rules.md).
  for (const TraceEvent& e : events)
    if (e.step == 0 && e.rule == "rule_set") {
      data["rules"] = e.note;
      const auto disabled = disabled_in_rule_set_note(e.note);
      data["captions"] = nlohmann::json::array();
      for (int s = 0; s <= 7; ++s) data["captions"].push_back(stage_caption(s, disabled));
    }
  if (!events.empty()) data["readings"] = reading_set_text(events);
  add_refusals(data, events);
  if (!std::filesystem::is_directory(o.source) || !o.trace.empty())
    index = std::make_unique<TraceIndex>(std::move(events));
  std::unique_ptr<DecidingNumbers> deciding;
  if (index && !exact.empty())
    deciding = std::make_unique<DecidingNumbers>(*index, exact, o.algorithm.params.resolve());
  if (index) data["explain_gz"] = gzip_base64(explanations(scene, *index, deciding.get()).dump());  // unpacked by the page
  std::string json = data.dump();
  for (std::size_t at = 0; (at = json.find("</", at)) != std::string::npos; at += 3) json.replace(at, 2, "<\\/");
  std::string page = read_file_bytes(path);
  replace_once(page, "/*SDG_VIEWER_DATA*/", json);
  write_file_atomically(o.output, [&](std::ostream& out) { out << page; });
  std::cout << o.output << ": " << scene.points.size() << " points, " << scene.stages.size() << " stages, "
            << scene.faces.size() << " faces" << (index ? ", explanations from the trace" : "") << '\n';
  return 0;
}

}  // namespace

Runner add_view_command(CLI::App& app) {
  auto* sub = app.add_subcommand("view", "Write a self-contained HTML viewer of the stages and the triangle filling");
  sub->footer("Open a stage directly with FILE.html#stage=K (1..6) or #stage=mesh. An existing file is replaced.\nExit status: 0 success, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg view points.xyz -o viewer.html");
  auto o = std::make_shared<ViewOptions>();
  sub->add_option("source", o->source, "A point file, or the folder of reconstruct --stages-dir")->required();
  sub->add_option("-o,--output", o->output, "The HTML file")->required();
  sub->add_option("--trace", o->trace, "With a stages folder: the trace, for the explanations");
  o->algorithm.add_to(*sub);
  return [o] { return run_view(*o); };
}

}  // namespace sdg::cli
