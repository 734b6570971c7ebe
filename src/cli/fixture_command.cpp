// `sdg fixture IN -o DIR [--param k=v]... [--disable NAME]... [--enable NAME]...
// [--data-dir D]`: write a certified fixture bundle (docs/spec/fixtures.md);
// the rule set is recorded in the manifest and reused by --check/--regenerate. With --data-dir, IN must lie under D
// (a real scan): the bundle references it by path and SHA-256 and is index-only.
// `sdg fixture --check DIR [--data-dir D]`: regenerate the bundle in a scratch
// folder and compare; exit 0 identical, 1 different (the first differing stage
// and element on stderr), 77 when its scan is absent (skipped), 2 unreadable.
// `sdg fixture --regenerate DIR [--data-dir D]`: rewrite the bundle in place
// from its recorded input and parameter overrides, with the current defaults;
// exit 1 when the bundle's certificate was valid and no longer is (the bundle
// is rewritten all the same, for review), 0 otherwise.
// `sdg fixture --compare EXPECTED ACTUAL`: compare two bundle folders.
#include "cli/commands.hpp"
#include "cli/fixture_bundle.hpp"
#include "cli/reading_options.hpp"
#include "cli/rule_options.hpp"

#include "sdg/io/input_error.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>
#include <iostream>

namespace sdg::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kSkipped = 77;  // CTest SKIP_RETURN_CODE

struct FixtureOptions {
  std::string input, output, check, regenerate, data_dir;
  std::vector<std::string> compare, params;
  RuleOptions rules;
  ReadingOptions readings;
  unsigned threads = std::max(1u, std::thread::hardware_concurrency());
};

// `points` relative to `data_dir`, or an InputError when it does not lie under it.
std::string path_under(const std::string& points, const std::string& data_dir) {
  const fs::path rel = fs::relative(fs::weakly_canonical(points), fs::weakly_canonical(data_dir));
  if (rel.empty() || *rel.begin() == "..") throw InputError(points + " does not lie under --data-dir " + data_dir);
  return rel.generic_string();
}

// The `certificate.valid` flag the manifest of the bundle in `dir` records.
bool recorded_certificate_valid(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest.is_discarded() || !manifest.contains("certificate"))
    throw InputError(dir + "/manifest.json: no certificate entry");
  return manifest["certificate"].value("valid", false);
}

int report_difference(const std::optional<std::string>& difference, const std::string& what) {
  if (!difference) {
    std::cout << what << ": identical\n";
    return 0;
  }
  std::cerr << what << ": DIFFERENT\n" << *difference << '\n';
  return 1;
}

int run_fixture(const FixtureOptions& o) {
  if (!o.compare.empty())
    return report_difference(first_bundle_difference(o.compare[0], o.compare[1]), o.compare[1] + " vs " + o.compare[0]);
  const std::string dir = !o.check.empty() ? o.check : o.regenerate;
  if (!dir.empty()) {
    if (bundle_needs_data_dir(dir) && (o.data_dir.empty() || !fs::is_directory(o.data_dir))) {
      std::cerr << dir << ": skipped: the bundle references a real scan and the data folder (--data-dir, "
                << "SDG_DATA_DIR) '" << o.data_dir << "' is absent\n";
      return kSkipped;
    }
    const BundleSource source = bundle_source(dir, o.data_dir);
    if (!o.regenerate.empty()) {
      const bool was_valid = recorded_certificate_valid(dir);
      const bool valid = write_bundle(source, dir, o.threads);
      std::cout << dir << ": regenerated, certificate " << (valid ? "valid" : "INVALID") << '\n';
      if (was_valid && !valid) {
        std::cerr << dir << ": the certificate was valid and is not any more (violations: " << dir
                  << "/certificate.json)\n";
        return 1;
      }
      return 0;
    }
    const fs::path scratch = fs::temp_directory_path() / ("sdg-fixture-check-" + std::to_string(getpid()));
    fs::remove_all(scratch);
    write_bundle(source, scratch.string(), o.threads);
    const auto difference = first_bundle_difference(dir, scratch.string());
    fs::remove_all(scratch);
    return report_difference(difference, dir);
  }
  if (o.input.empty() || o.output.empty()) throw InputError("sdg fixture needs IN -o DIR, --check, --regenerate or --compare");
  BundleSource source{o.input, o.data_dir.empty() ? "" : path_under(o.input, o.data_dir), o.params,
                      o.rules.resolve().disabled(), o.readings.profile, o.readings.assignments};
  o.readings.resolve();  // an unknown profile, reading or value is a usage error before any work
  const bool valid = write_bundle(source, o.output, o.threads);
  std::cout << o.output << ": bundle written, certificate " << (valid ? "valid" : "INVALID") << '\n';
  return 0;
}

}  // namespace

Runner add_fixture_command(CLI::App& app) {
  auto* sub = app.add_subcommand("fixture", "Write, check or regenerate a certified fixture bundle");
  auto o = std::make_shared<FixtureOptions>();
  sub->add_option("input", o->input, "Points: .xyz, .pwn, .ply, .off or .obj");
  sub->add_option("-o,--output", o->output, "Bundle folder to write");
  sub->add_option("--param", o->params, "Set a parameter: name=value (recorded as an override)")->take_all();
  sub->add_option("--data-dir", o->data_dir,
                  "Folder of real scans (SDG_DATA_DIR): IN under it makes an index-only bundle");
  o->rules.add_to(*sub);
  o->readings.add_to(*sub);
  sub->add_option("--threads", o->threads, "Threads for the parallel candidate evaluations (the bundle is identical)")
      ->check(CLI::Range(1u, 1024u));
  sub->footer(
      "Exit status: 0 written or identical, 1 --check found a difference, 2 unreadable input or bad usage,\n"
      "3 internal error, 77 --check skipped (its scan is absent).\n"
      "Example: sdg fixture points.xyz -o bundle/ ; sdg fixture --check bundle/");
  auto* check = sub->add_option("--check", o->check, "Regenerate the bundle DIR in a scratch folder and compare");
  auto* regenerate = sub->add_option("--regenerate", o->regenerate, "Rewrite the bundle DIR in place");
  auto* compare = sub->add_option("--compare", o->compare, "Compare bundle folders EXPECTED ACTUAL")->expected(2);
  check->excludes(regenerate)->excludes(compare);
  regenerate->excludes(compare);
  return [o] { return run_fixture(*o); };
}

}  // namespace sdg::cli
