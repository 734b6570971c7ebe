// `sdg verify MESH [--points IN] [--json OUT] [--bounds k=v]... [--brute]
//  [--allow-forced-thin] [--max-witnesses N]`: certify a triangle mesh (verify/, docs/spec/certificate.md).
// Exit status: 0 valid, 1 invalid, 2 unreadable input, unwritable --json or bad usage.
#include "cli/commands.hpp"
#include "cli/progress.hpp"

#include "sdg/io/atomic_file.hpp"
#include "sdg/io/input_error.hpp"
#include "verify/certify.hpp"

#include <iostream>
#include <optional>

namespace sdg::cli {
namespace {

struct VerifyOptions {
  std::string mesh, points, json;
  std::vector<std::string> bounds;
  bool brute = false, allow_forced_thin = false, quiet = false;
  std::size_t max_witnesses = 20;
};

int run_verify(const VerifyOptions& o) {
  verify::CheckOptions options;
  for (const std::string& b : o.bounds) verify::set_bound(options.bounds, b);
  options.brute_force = o.brute;
  options.allow_forced_thin = o.allow_forced_thin;
  options.max_witnesses = o.max_witnesses;
  const std::optional<std::string> points = o.points.empty() ? std::nullopt : std::optional<std::string>(o.points);
  const std::vector<std::string>& phases = verify::certify_phases();
  std::vector<double> weights = {10, 5, 5, 5, 30, 5, 5, 30, 5, 5};
  weights.resize(phases.size(), 5);
  ProgressDisplay display(progress_style_for_stderr(o.quiet), "sdg verify", "check", phases, weights);
  const verify::Certificate certificate =
      verify::certify_files(o.mesh, points, options, [&](std::size_t phase, double seconds) {
        display.finish(phase, seconds, "");
        if (phase + 1 < phases.size()) display.update(phase + 1, 0);
      });
  display.close();
  const nlohmann::json json = verify::to_json(certificate);
  const std::string full = verify::summary(certificate);
  const std::string verdict = full.substr(0, full.find('\n') + 1);  // "VALID: ..." or "INVALID: ..."
  if (!o.json.empty()) (o.json == "-" ? std::cerr : std::cout) << verdict;
  if (o.json == "-") {
    std::cout << json.dump(2) << '\n';
  } else if (!o.json.empty()) {
    try {
      write_file_atomically(o.json, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
    } catch (const std::runtime_error& e) {
      throw InputError(e.what());  // an unwritable --json path is a usage error: exit 2
    }
  } else {
    std::cout << verify::summary(certificate);
  }
  return certificate.valid ? 0 : 1;
}

}  // namespace

Runner add_verify_command(CLI::App& app) {
  auto* sub = app.add_subcommand("verify", "Certify a triangle mesh exactly (exit 0 valid, 1 invalid)");
  sub->footer(
      "Prints VALID or INVALID (with --json -: on stderr) and, without --json, the whole summary.\n"
      "Exit status: 0 valid, 1 invalid, 2 unreadable input, unwritable --json or bad usage, 3 internal error.\n"
      "Example: sdg verify mesh.ply --points points.xyz --json certificate.json");
  auto o = std::make_shared<VerifyOptions>();
  sub->add_option("mesh", o->mesh, "Mesh: .off, .ply or .obj")->required();
  sub->add_option("--points", o->points, "Input points: check interpolation and Rule 11");
  sub->add_option("--json", o->json, "Write the certificate as JSON to OUT ('-': stdout)");
  sub->add_option("--bounds", o->bounds,
                  "name=value in degrees: facepair_anglemin (60), thin_triangle_anglemin (10), "
                  "overlay_anglemin (45)");
  sub->add_flag("--brute", o->brute, "All-pairs search for Rules 10 and 11 (slow; for tests)");
  sub->add_flag("--allow-forced-thin", o->allow_forced_thin,
                "Certify despite thin triangles that a close pair of points forces (thin_triangle_forced)");
  sub->add_option("--max-witnesses", o->max_witnesses, "Witnesses kept per check (default 20)");
  sub->add_flag("--quiet", o->quiet, "No progress display on stderr");
  return [o] { return run_verify(*o); };
}

}  // namespace sdg::cli
