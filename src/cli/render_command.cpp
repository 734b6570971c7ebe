// `sdg render IN_OR_STAGES -o DIR [--view AZ,EL]... [--size WxH] [--fill N]
//  [--svg]`: one PNG per stage, in the style of the paper's figures
// (cli/svg_picture.hpp): DIR/points.png, sdg1.png .. sdg6.png, mesh.png, and
// with --fill N the mesh after 1/N, 2/N, .. of its faces in insertion order
// (fill1.png ..). A second and further --view add "-view2" .. to the names.
// The up axis comes from the data (svg_picture.hpp: choose_up_axis) unless --up names it.
// IN_OR_STAGES is a point file (reconstructed here; --param/--params/--brute)
// or the folder of `sdg reconstruct --stages-dir`. The SVG is rasterised by
// rsvg-convert (Debian package librsvg2-bin), headless, no network.
#include "cli/commands.hpp"
#include "cli/pipeline_run.hpp"
#include "cli/svg_picture.hpp"

#include "sdg/io/atomic_file.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

extern char** environ;

namespace sdg::cli {
namespace {

struct RenderOptions {
  std::string source, output;
  std::vector<std::string> views;
  std::string size = "960x640";
  std::string up = "auto";
  int fill = 0;
  bool keep_svg = false;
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

void rasterise(const std::string& svg, const std::string& png) {
  const char* argv[] = {"rsvg-convert", "-o", png.c_str(), svg.c_str(), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, "rsvg-convert", nullptr, nullptr, const_cast<char**>(argv), environ) != 0)
    throw std::runtime_error("rsvg-convert not found (Debian package librsvg2-bin; tools/setup installs it)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("rsvg-convert failed on " + svg);
}

int run_render(const RenderOptions& o) {
  StageScene scene;
  if (std::filesystem::is_directory(o.source)) {
    scene = scene_from_stages_dir(o.source);
  } else {
    const PipelineRun run = run_on_input(o.source, o.algorithm, false);
    scene = scene_from_pipeline(run.points, run.result);
  }
  std::vector<View> views;
  for (const auto& v : o.views) views.push_back(parse_view(v));
  if (views.empty()) views.push_back(View{});
  const int up = o.up == "auto" ? choose_up_axis(scene.points) : int(std::string("xyz").find(o.up));
  for (View& v : views) v.up = up;
  PictureRequest request;
  const auto x = o.size.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(o.size);
    request.width = std::stoi(o.size.substr(0, x));
    request.height = std::stoi(o.size.substr(x + 1));
  } catch (const std::exception&) {
    throw std::invalid_argument("--size " + o.size + ": expected WIDTHxHEIGHT, e.g. 960x640");
  }
  if (request.width < 400 || request.height < 300) throw std::invalid_argument("--size: at least 400x300");
  std::filesystem::create_directories(o.output);

  std::vector<std::pair<std::string, PictureRequest>> pictures;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const std::string suffix = v == 0 ? "" : "-view" + std::to_string(v + 1);
    PictureRequest r = request;
    r.view = views[v];
    r.stage = 0;
    pictures.push_back({"points" + suffix, r});
    for (int k = 1; k <= int(scene.stages.size()); ++k) {
      r.stage = k;
      pictures.push_back({"sdg" + std::to_string(k) + suffix, r});
    }
    if (!scene.has_mesh) continue;
    r.stage = 7;
    for (int i = 1; i <= o.fill; ++i) {
      r.faces = scene.faces.size() * std::size_t(i) / std::size_t(o.fill + 1);
      pictures.push_back({"fill" + std::to_string(i) + suffix, r});
    }
    r.faces = std::size_t(-1);
    pictures.push_back({"mesh" + suffix, r});
  }
  for (const auto& [name, r] : pictures) {
    const std::string svg = o.output + "/" + name + ".svg", png = o.output + "/" + name + ".png";
    write_file_atomically(svg, [&](std::ostream& out) { out << stage_picture_svg(scene, r); });
    rasterise(svg, png);
    if (!o.keep_svg) std::filesystem::remove(svg);
    std::cout << png << '\n';
  }
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto* sub = app.add_subcommand("render", "Draw every stage as a PNG in the style of the paper's figures");
  sub->footer("Existing pictures in the folder are replaced.\nExit status: 0 success, 2 unreadable input or bad usage, 3 internal error.\nExample: sdg render stages/ -o pictures/");
  auto o = std::make_shared<RenderOptions>();
  sub->add_option("source", o->source, "A point file, or the folder of reconstruct --stages-dir")->required();
  sub->add_option("-o,--output", o->output, "Folder for the pictures")->required();
  sub->add_option("--view", o->views, "View point AZIMUTH,ELEVATION in degrees about the up axis (repeatable; default 35,25)");
  sub->add_option("--up", o->up, "The up axis: x, y, z, or auto (default: from the data's bounding box)")
      ->check(CLI::IsMember({"auto", "x", "y", "z"}));
  sub->add_option("--size", o->size, "Picture size WIDTHxHEIGHT in pixels (default 960x640)");
  sub->add_option("--fill", o->fill, "Also draw the mesh after 1/(N+1) .. N/(N+1) of its faces (fill1.png ..)")
      ->check(CLI::Range(0, 20));
  sub->add_flag("--svg", o->keep_svg, "Keep the SVG beside each PNG");
  o->algorithm.add_to(*sub);
  return [o] { return run_render(*o); };
}

}  // namespace sdg::cli
