// `sdg render IN_OR_STAGES -o DIR [--view AZ,EL]... [--size WxH] [--fill N]
//  [--svg] [--stage S]... [--trace T] [--decision D] [--highlight E]...
//  [--witness E]... [--around E [--radius R]] [--index-labels] [--label I=NAME]...
//  [--new-only] [--no-occlude] [--slides] [--title T] [--story S]...`:
// one PNG per stage, in the style of the paper's figures (cli/svg_picture.hpp):
// DIR/points.png, sdg1.png .. sdg6.png, mesh.png, and with --fill N the mesh
// after 1/(N+1), 2/(N+1), .. of its faces in insertion order (fill1.png ..).
// A second and further --view add "-view2" .. to the names. --slides draws
// them at 1280x720 with the paper's description of every step and also writes
// DIR/slides.pdf, one page each. IN_OR_STAGES is a point file (reconstructed
// here; --param/--params/--brute/--disable/--enable), the folder of `sdg
// reconstruct --stages-dir` (with --trace for the rule set and decisions), or
// a scenario fixture (fixtures/scenarios/*.json: DIR/NAME.png). From a point
// file, --decision also states the refusal's deciding number (cli/explain_deciding.hpp). The up axis
// comes from the data (svg_picture.hpp: choose_up_axis) unless --up names it. The SVG is
// rasterised by rsvg-convert (Debian package librsvg2-bin), headless, no network.
#include "cli/commands.hpp"
#include "cli/decision_picture.hpp"
#include "cli/explain_deciding.hpp"
#include "cli/picture_caption.hpp"
#include "cli/pipeline_run.hpp"
#include "cli/scenario_scene.hpp"
#include "cli/svg_picture.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

extern char** environ;

namespace sdg::cli {
namespace {

struct RenderOptions {
  std::string source, output, trace, decision, around, title;
  std::vector<std::string> views, stages, highlights, witnesses, labels, story;
  std::string size;
  double radius = 0;
  std::string up = "auto";
  int fill = 0;
  bool keep_svg = false, index_labels = false, new_only = false, no_occlude = false, slides = false;
  AlgorithmOptions algorithm;
};

View parse_view(const std::string& text) {
  const auto comma = text.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument(text);
    return {std::stod(text.substr(0, comma)), std::stod(text.substr(comma + 1))};
  } catch (const std::exception&) {
    throw std::invalid_argument("--view " + text + ": expected AZIMUTH,ELEVATION in degrees, e.g. 35,25");
  }
}

void run_program(std::vector<std::string> args, const std::string& what) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, args[0].c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("rsvg-convert not found (Debian package librsvg2-bin; tools/setup installs it)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("rsvg-convert failed on " + what);
}

// "points", "1".."6" (or "sdg3"), "mesh", "fill": the pictures asked for (empty: all).
bool wanted(const std::vector<std::string>& stages, const std::string& name) {
  if (stages.empty()) return true;
  for (std::string s : stages) {
    if (s.size() == 1 && std::isdigit(static_cast<unsigned char>(s[0]))) s = "sdg" + s;
    if (s == name || (s == "fill" && name.rfind("fill", 0) == 0)) return true;
  }
  return false;
}

// The direction from which a neighbourhood is seen face on: the normal of the
// least-squares plane through its points (smallest eigenvector of their
// covariance, Jacobi rotations), turned away from the centroid of all points
// (outward on a closed surface), as a view about the up axis. Drawing only.
View face_on_view(const StageScene& scene, const std::vector<std::size_t>& around, double radius, int up) {
  using P = std::array<double, 3>;
  P centre{0, 0, 0}, all{0, 0, 0};
  for (std::size_t i : around)
    for (int c = 0; c < 3; ++c) centre[c] += scene.points[i][c] / double(around.size());
  for (const P& p : scene.points)
    for (int c = 0; c < 3; ++c) all[c] += p[c] / double(scene.points.size());
  double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (const P& p : scene.points) {
    const P d = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > radius * radius) continue;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] += d[i] * d[j];
  }
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // columns: eigenvectors
  for (int sweep = 0; sweep < 50; ++sweep)
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(m[p][q]) < 1e-300) continue;
        const double theta = (m[q][q] - m[p][p]) / (2 * m[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // m = J^T m J
          const double a = m[k][p], b = m[k][q];
          m[k][p] = c * a - s * b, m[k][q] = s * a + c * b;
        }
        for (int k = 0; k < 3; ++k) {
          const double a = m[p][k], b = m[q][k];
          m[p][k] = c * a - s * b, m[q][k] = s * a + c * b;
        }
        for (int k = 0; k < 3; ++k) {
          const double a = v[k][p], b = v[k][q];
          v[k][p] = c * a - s * b, v[k][q] = s * a + c * b;
        }
      }
  int smallest = 0;
  for (int i = 1; i < 3; ++i)
    if (m[i][i] < m[smallest][smallest]) smallest = i;
  P n = {v[0][smallest], v[1][smallest], v[2][smallest]};
  const P out = {centre[0] - all[0], centre[1] - all[1], centre[2] - all[2]};
  if (n[0] * out[0] + n[1] * out[1] + n[2] * out[2] < 0) n = {-n[0], -n[1], -n[2]};
  double t[3];
  for (int i = 0; i < 3; ++i) t[i] = n[(up + 1 + i) % 3];  // in the frame whose third axis is up
  View view;
  view.up = up;
  view.elevation = std::asin(std::clamp(t[2], -1.0, 1.0)) * 180 / M_PI;
  view.azimuth = std::atan2(t[1], t[0]) * 180 / M_PI;
  return view;
}

void check_index(const StageScene& scene, const std::vector<std::size_t>& ids, const std::string& option) {
  for (std::size_t i : ids)
    if (i >= scene.points.size())
      throw std::invalid_argument(option + ": point " + std::to_string(i) + " out of range (" +
                                  std::to_string(scene.points.size()) + " points)");
}

int run_render(const RenderOptions& o) {
  StageScene scene;
  PictureRequest request;
  std::vector<TraceEvent> events;
  std::string base_name;  // a scenario's picture name
  const bool need_trace = !o.decision.empty();
  if (is_scenario_file(o.source)) {
    ScenarioPicture picture = scenario_picture(o.source);
    scene = std::move(picture.scene);
    request = std::move(picture.request);
    base_name = std::filesystem::path(o.source).stem().string();
  } else if (std::filesystem::is_directory(o.source)) {
    scene = scene_from_stages_dir(o.source);
    if (!o.trace.empty()) events = read_trace_file(o.trace);
    else if (need_trace) throw std::invalid_argument("--decision with a stages folder needs --trace");
  } else {
    const PipelineRun run = run_on_input(o.source, o.algorithm, need_trace || !o.trace.empty());
    scene = scene_from_pipeline(run.points, run.result);
    events = trace_events(run.trace, run.points);
    request.notes.push_back("rules: " + o.algorithm.rules.resolve().summary());
    request.disabled = o.algorithm.rules.resolve().disabled();
    const auto changed = changed_params(o.algorithm.params.resolve());
    if (!changed.empty()) {
      std::string line = "parameters:";
      for (std::size_t i = 0; i < changed.size(); ++i) line += (i ? "; " : " ") + changed[i];
      request.notes.push_back(line);
    }
  }
  for (const TraceEvent& e : events)  // the rule set (and reading set) that produced the trace
    if (e.step == 0 && e.rule == "rule_set") {
      if (std::filesystem::is_directory(o.source)) {
        request.notes.push_back("rules: " + e.note);
        request.disabled = disabled_in_rule_set_note(e.note);
      }
      if (!e.readings.empty()) {
        std::string line = "readings" + (e.profile.empty() ? std::string() : " (" + e.profile + ")") + ":";
        bool first = true;
        for (const auto& [name, value] : e.readings.items())
          line += (first ? " " : "; ") + name + " = " + (value.is_string() ? value.get<std::string>() : value.dump()),
              first = false;
        request.notes.push_back(line);
      }
    }

  std::vector<View> views;
  for (const auto& v : o.views) views.push_back(parse_view(v));
  const int up = o.up == "auto" ? choose_up_axis(scene.points) : int(std::string("xyz").find(o.up));
  for (View& v : views) v.up = up;
  const std::string size = !o.size.empty() ? o.size : o.slides ? "1280x720" : "960x640";
  const auto x = size.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(size);
    request.width = std::stoi(size.substr(0, x));
    request.height = std::stoi(size.substr(x + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--size " + size + ": expected WIDTHxHEIGHT, e.g. 960x640");
  }
  if (request.width < 400 || request.height < 300) throw std::invalid_argument("--size: at least 400x300");

  request.slide = o.slides;
  request.new_only = o.new_only;
  if (o.no_occlude) request.occlude = false;
  if (o.index_labels) request.labels = true;
  if (!o.title.empty()) request.title = o.title;
  for (const auto& s : o.story) request.story.push_back(s);
  for (const auto& h : o.highlights) {
    request.highlights.push_back({parse_element(h), Highlight::Role::kCandidate});
    check_index(scene, request.highlights.back().ids, "--highlight");
  }
  for (const auto& h : o.witnesses) {
    request.highlights.push_back({parse_element(h), Highlight::Role::kWitness});
    check_index(scene, request.highlights.back().ids, "--witness");
  }
  for (const auto& l : o.labels) {
    const auto eq = l.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--label " + l + ": expected INDEX=NAME, e.g. 12=a");
    const auto ids = parse_element(l.substr(0, eq));
    check_index(scene, ids, "--label");
    request.names[ids.front()] = l.substr(eq + 1);
  }
  bool one_stage = false;
  if (!o.decision.empty()) {
    const TraceEvent& d = find_decision(events, o.decision);
    check_index(scene, d.candidate, "--decision");
    show_decision(events, d, request);
    if (!std::filesystem::is_directory(o.source) && !is_scenario_file(o.source)) {
      // From a point file: the number that decided, as `sdg explain` states it.
      const std::vector<Point3> exact = read_mesh_file(o.source).vertices;
      const TraceIndex index(events);
      if (auto number = DecidingNumbers(index, exact, o.algorithm.params.resolve()).of(d))
        request.story.insert(request.story.begin() + 1, deciding_text(*number));
    }
    one_stage = true;
  }
  if (!o.around.empty()) {
    request.around = parse_element(o.around);
    check_index(scene, request.around, "--around");
    double reach = 0;  // the element's own size
    for (std::size_t i : request.around)
      for (std::size_t j : request.around) {
        const auto &p = scene.points[i], &q = scene.points[j];
        reach = std::max(reach, std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                                          (p[2] - q[2]) * (p[2] - q[2])));
      }
    request.radius = o.radius > 0 ? o.radius : std::max(3 * typical_length(scene), 1.5 * reach);
    if (!(request.radius > 0)) throw std::invalid_argument("--around: give --radius (the points have no edges)");
    if (views.empty()) views.push_back(face_on_view(scene, request.around, request.radius, up));
  } else if (o.radius > 0) {
    throw std::invalid_argument("--radius needs --around");
  }
  if (views.empty()) {
    views.push_back(View{});
    views.back().up = up;
  }
  std::filesystem::create_directories(o.output);

  std::vector<std::pair<std::string, PictureRequest>> pictures;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string suffix = v == 0 ? "" : "-view" + std::to_string(v + 1);
    PictureRequest r = request;
    r.view = views[v];
    if (!base_name.empty() || (one_stage && o.stages.empty())) {
      const std::string name = !base_name.empty() ? base_name
                               : r.stage == 7     ? std::string("mesh")
                                                  : "sdg" + std::to_string(r.stage);
      pictures.push_back({name + suffix, r});
      continue;
    }
    auto add = [&](const std::string& name, PictureRequest p) {
      if (!wanted(o.stages, name)) return;
      if (one_stage && p.stage == 7 && name == "mesh") p.faces = std::size_t(-1);
      if (o.slides)
        for (const std::string& line : stage_story(p.stage)) p.story.push_back(line);
      pictures.push_back({name + suffix, std::move(p)});
    };
    r.stage = 0;
    add("points", r);
    for (int k = 1; k <= int(scene.stages.size()); ++k) {
      r.stage = k;
      add("sdg" + std::to_string(k), r);
    }
    if (!scene.has_mesh) continue;
    r.stage = 7;
    std::size_t before = 0;
    for (int i = 1; i <= o.fill; ++i) {
      r.faces = scene.faces.size() * std::size_t(i) / std::size_t(o.fill + 1);
      r.faces_before = before;
      add("fill" + std::to_string(i), r);
      before = r.faces;
    }
    r.faces = std::size_t(-1);
    r.faces_before = before;
    add("mesh", r);
  }
  if (pictures.empty()) throw std::invalid_argument("--stage: no such picture (points, 1..6, mesh, fill)");
  std::vector<std::string> svgs;
  for (const auto& [name, r] : pictures) {
    const std::string svg = o.output + "/" + name + ".svg", png = o.output + "/" + name + ".png";
    write_file_atomically(svg, [&](std::ostream& out) { out << stage_picture_svg(scene, r); });
    run_program({"rsvg-convert", "-o", png, svg}, svg);
    svgs.push_back(svg);
    std::cout << png << '\n';
  }
  if (o.slides) {
    std::vector<std::string> args = {"rsvg-convert", "-f", "pdf", "-o", o.output + "/slides.pdf"};
    args.insert(args.end(), svgs.begin(), svgs.end());
    run_program(args, "the slides");
    std::cout << o.output << "/slides.pdf\n";
  }
  if (!o.keep_svg)
    for (const auto& svg : svgs) std::filesystem::remove(svg);
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto* sub = app.add_subcommand("render", "Draw every stage as a PNG in the style of the paper's figures");
  sub->footer("Existing pictures in the folder are replaced.\nExit status: 0 success, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg render stages/ -o pictures/");
  auto o = std::make_shared<RenderOptions>();
  sub->add_option("source", o->source,
                  "A point file, the folder of reconstruct --stages-dir, or a scenario fixture (.json)")
      ->required();
  sub->add_option("-o,--output", o->output, "Folder for the pictures")->required();
  sub->add_option("--view", o->views, "View point AZIMUTH,ELEVATION in degrees about the up axis (repeatable; default 35,25)");
  sub->add_option("--up", o->up, "The up axis: x, y, z, or auto (default: from the data's bounding box)")
      ->check(CLI::IsMember({"auto", "x", "y", "z"}));
  sub->add_option("--size", o->size, "Picture size WIDTHxHEIGHT in pixels (default 960x640; slides 1280x720)");
  sub->add_option("--fill", o->fill, "Also draw the mesh after 1/(N+1) .. N/(N+1) of its faces (fill1.png ..)")
      ->check(CLI::Range(0, 20));
  sub->add_option("--stage", o->stages, "Only these pictures: points, 1..6, mesh, fill (repeatable)");
  sub->add_option("--trace", o->trace, "With a stages folder: the trace (rule set, readings, --decision)");
  sub->add_option("--decision", o->decision,
                  "Draw one decision: a trace line, or an edge I,J / a face I,J,K (its refusal): its stage, "
                  "candidate, witness and sentence");
  sub->add_option("--highlight", o->highlights, "Highlight a point I, an edge I,J or a face I,J,K (repeatable)");
  sub->add_option("--witness", o->witnesses, "Highlight in the witness colour (repeatable)");
  sub->add_option("--around", o->around,
                  "Zoom into the neighbourhood of a point I (or an edge I,J, a face I,J,K), seen face on unless --view");
  sub->add_option("--radius", o->radius, "With --around: the radius (default 3 x the median EMST edge length)");
  sub->add_flag("--index-labels", o->index_labels, "Write every drawn point's index beside it");
  sub->add_option("--label", o->labels, "Name a point as in the paper's figures: INDEX=NAME, e.g. 12=a (repeatable)");
  sub->add_flag("--new-only", o->new_only,
                "Only what each step added in colour (the rest grey); the mesh: the faces since the last picture");
  sub->add_flag("--no-occlude", o->no_occlude, "Draw what the mesh hides (default: hidden lines removed)");
  sub->add_flag("--slides", o->slides, "Slides: larger type, the paper's words for each step, DIR/slides.pdf");
  sub->add_option("--title", o->title, "The title instead of the stage's");
  sub->add_option("--story", o->story, "A line of text under the caption (repeatable)");
  sub->add_flag("--svg", o->keep_svg, "Keep the SVG beside each PNG");
  o->algorithm.add_to(*sub);
  return [o] { return run_render(*o); };
}

}  // namespace sdg::cli
