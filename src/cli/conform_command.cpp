// `sdg conform --impl 'THEIRS {in} {outdir}' INPUT... [--work DIR] [--json F]
// [--markdown F]`: runs another implementation of the algorithm on every
// input (a point file, a fixture bundle, or a folder of point files), compares
// each stage file and mesh it wrote with sdg's run on the same input under the
// same reading set and parameters, and reports per input and stage
// "identical" or the first differing element with sdg's explanation of it
// (docs/spec/conformance.md). Exit status: 0 every written stage of every
// input is identical, 1 a difference, a failed run or no stage written, 2 bad
// usage, or an input that could not be compared (unreadable, or a reading set
// with an unknown profile, reading or value; the other inputs are still
// compared and reported).
#include "cli/commands.hpp"
#include "cli/conform_compare.hpp"
#include "cli/fixture_bundle.hpp"
#include "cli/param_options.hpp"
#include "cli/rule_options.hpp"

#include "sdg/core/readings.hpp"
#include "sdg/io/atomic_file.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace sdg::cli {
namespace {

namespace fs = std::filesystem;

struct ConformOptions {
  std::string impl, work, json, markdown, data_dir, profile;
  std::vector<std::string> inputs, readings;
  ParamOptions params;
  RuleOptions rules;
};

struct Input {
  std::string name, points;
  std::vector<std::string> param_overrides;  // a bundle's; plain files take --param/--params
  std::vector<std::string> disabled_rules;
  std::string profile;                  // a bundle's reading set (legacy when its manifest names none)
  std::vector<std::string> readings;
  bool bundle = false;
  std::string skipped;  // why it cannot run (an index-only bundle without its scan)
};

bool is_point_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".xyz" || ext == ".ply" || ext == ".off" || ext == ".obj";
}

std::vector<Input> collect_inputs(const ConformOptions& o) {
  std::vector<Input> out;
  for (const std::string& arg : o.inputs) {
    const fs::path p(arg);
    if (fs::is_regular_file(p)) {
      out.push_back({p.stem().string(), arg, {}, {}, "", {}, false, ""});
    } else if (fs::is_regular_file(p / "manifest.json")) {
      Input in{p.filename().string(), "", {}, {}, "", {}, true, ""};
      if (in.name.empty()) in.name = p.parent_path().filename().string();
      if (bundle_needs_data_dir(arg) && (o.data_dir.empty() || !fs::is_directory(o.data_dir))) {
        in.skipped = "the bundle references a real scan and the data folder (--data-dir) is absent";
      } else {
        const BundleSource source = bundle_source(arg, o.data_dir);
        in.points = source.points_path;
        in.param_overrides = source.param_overrides;
        in.disabled_rules = source.disabled_rules;
        in.profile = source.profile;
        in.readings = source.readings;
      }
      out.push_back(in);
    } else if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(p))
        if (entry.is_regular_file() && is_point_file(entry.path())) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw InputError(arg + ": a folder with no point file (.xyz, .ply, .off, .obj) and no manifest.json");
      for (const fs::path& f : files) out.push_back({f.stem().string(), f.string(), {}, {}, "", {}, false, ""});
    } else {
      throw InputError(arg + ": no such file or folder");
    }
  }
  std::set<std::string> names;  // the work folders must not collide
  for (Input& in : out) {
    const std::string base = in.name;
    for (int i = 2; !names.insert(in.name).second; ++i) in.name = base + "-" + std::to_string(i);
  }
  return out;
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The template with {in}, {outdir} and {name} replaced by shell-quoted values.
std::string command_for(const std::string& templ, const Input& in, const std::string& outdir) {
  std::string out;
  for (std::size_t i = 0; i < templ.size();) {
    bool replaced = false;
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", in.points}, {"{outdir}", outdir},
                                     {"{name}", in.name}})
      if (templ.compare(i, key.size(), key) == 0) {
        out += shell_quoted(value);
        i += key.size();
        replaced = true;
        break;
      }
    if (!replaced) out += templ[i++];
  }
  return out;
}

// The reading set of a comparison: the one the other implementation declares
// in OUTDIR/readings.json ({"profile": NAME, "readings": {NAME: VALUE}}), else
// a bundle's (its manifest; legacy when it names none), else the --profile and
// --reading options; absent everywhere, the legacy set (the set of the
// scenario fixtures and of the bundles that name none). An unknown profile,
// reading or value is refused (exit 2).
nlohmann::json reading_set(const ConformOptions& o, const Input& in, const std::string& outdir) {
  nlohmann::json set = {{"profile", o.profile.empty() ? "legacy" : o.profile}, {"readings", nlohmann::json::object()}};
  for (const std::string& a : o.readings) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--reading " + a + ": expected NAME=VALUE");
    set["readings"][a.substr(0, eq)] = a.substr(eq + 1);
  }
  set["declared_by"] = "options";
  if (in.bundle) {
    set = {{"profile", in.profile}, {"readings", nlohmann::json::object()}, {"declared_by", "bundle"}};
    for (const std::string& a : in.readings) {
      const auto eq = a.find('=');
      set["readings"][a.substr(0, eq)] = eq == std::string::npos ? "" : a.substr(eq + 1);
    }
  }
  const std::string declared = outdir + "/readings.json";
  if (fs::is_regular_file(declared)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(read_file_bytes(declared));
    } catch (const nlohmann::json::exception& x) {
      throw InputError(declared + ": not JSON (" + x.what() + ")");
    }
    set = {{"profile", j.value("profile", "legacy")},
           {"readings", j.value("readings", nlohmann::json::object())},
           {"declared_by", "implementation"}};
  }
  return set;
}

// The ReadingSet of a reading_set() object; InputError when a name or value is unknown.
ReadingSet resolve_reading_set(const nlohmann::json& set) {
  try {
    ReadingSet readings = ReadingSet::profile(set["profile"].get<std::string>());
    for (const auto& [name, value] : set["readings"].items()) readings.set(name, value.get<std::string>());
    return readings;
  } catch (const std::exception& x) {
    throw InputError("reading set " + set.dump() + ": " + x.what() + " (sdg readings lists them)");
  }
}

int run_command(const std::string& command, const std::string& log) {
  const int status = std::system(("{ " + command + "\n} >" + shell_quoted(log) + " 2>&1 </dev/null").c_str());
  if (status == -1) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

nlohmann::json conform_input(const ConformOptions& o, const Input& in, const fs::path& work) {
  nlohmann::json r = {{"input", in.name}, {"points", in.points}, {"bundle", in.bundle}};
  if (!in.skipped.empty()) {
    r["verdict"] = "skipped";
    r["reason"] = in.skipped;
    return r;
  }
  const fs::path outdir = work / in.name;
  fs::remove_all(outdir);
  fs::create_directories(outdir);
  const std::string command = command_for(o.impl, in, outdir.string());
  const std::string log = (work / (in.name + ".log")).string();
  const auto start = std::chrono::steady_clock::now();
  const int status = run_command(command, log);
  r["implementation"] = {{"command", command},
                         {"exit_status", status},
                         {"seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()},
                         {"log", log},
                         {"outdir", outdir.string()}};
  if (status != 0) {
    r["verdict"] = "failed";
    r["reason"] = "the implementation exited with status " + std::to_string(status) + " (see " + log + ")";
    return r;
  }
  const int upto = highest_stage_written(outdir.string());
  if (upto == 0) {
    r["verdict"] = "nothing written";
    r["reason"] = "no sdgK.obj, sdgK.edges or mesh file in " + outdir.string();
    return r;
  }
  r["reading_set"] = reading_set(o, in, outdir.string());
  const ReadingSet readings = resolve_reading_set(r["reading_set"]);
  Params params = in.bundle ? Params{} : o.params.resolve();
  for (const std::string& a : in.param_overrides) set_param_assignment(params, a);
  RuleSet rules = in.bundle ? RuleSet{} : o.rules.resolve();
  for (const std::string& name : in.disabled_rules) rules.disable(name);
  rules.check();
  r["param_overrides"] = in.bundle ? in.param_overrides : o.params.assignments;
  const PointSet points = make_point_set(read_mesh_file(in.points).vertices, in.points);
  r["points_read"] = points.input_size();
  Trace trace(true);
  const PipelineResult result = run_pipeline({points, params, false, rules, 1, readings}, upto, trace);
  const TraceIndex index(trace_events(trace, points));
  r["stages"] = compare_stages({points, params, result, index, upto}, outdir.string());
  const bool identical =
      std::all_of(r["stages"].begin(), r["stages"].end(), [](const auto& s) { return s["verdict"] == "identical"; });
  r["verdict"] = identical ? "identical" : "different";
  return r;
}

std::string count_text(const nlohmann::json& s) {
  const std::string unit = s["stage"] == "mesh" ? " faces" : " edges";
  if (s["verdict"] == "identical") return std::to_string(s["sdg_elements"].get<std::size_t>()) + unit;
  std::string t = std::to_string(s["only_sdg"].get<std::size_t>()) + unit + " only in sdg, " +
                  std::to_string(s["only_theirs"].get<std::size_t>()) + " only in theirs";
  if (s.value("group_differs", 0) > 0) t += ", " + std::to_string(s["group_differs"].get<std::size_t>()) + " in another group";
  return t + " (sdg " + std::to_string(s["sdg_elements"].get<std::size_t>()) + ", theirs " +
         std::to_string(s["their_elements"].get<std::size_t>()) + ")";
}

std::string element_text(const nlohmann::json& f) {
  if (f.contains("edge"))
    return "edge " + std::to_string(f["edge"][0].get<std::size_t>()) + "–" + std::to_string(f["edge"][1].get<std::size_t>());
  return "face " + std::to_string(f["face"][0].get<std::size_t>()) + " " + std::to_string(f["face"][1].get<std::size_t>()) +
         " " + std::to_string(f["face"][2].get<std::size_t>());
}

void print_text(std::ostream& out, const nlohmann::json& report) {
  for (const auto& r : report["inputs"]) {
    out << r["input"].get<std::string>() << " (" << r["points"].get<std::string>();
    if (r.contains("points_read")) out << ", " << r["points_read"] << " points";
    if (r.contains("reading_set")) out << ", reading set " << r["reading_set"]["profile"].get<std::string>();
    out << "): " << r["verdict"].get<std::string>() << '\n';
    if (r.contains("reason")) out << "  " << r["reason"].get<std::string>() << '\n';
    for (const auto& s : r.value("stages", nlohmann::json::array())) {
      out << "  " << s["stage"].get<std::string>() << " (" << s["file"].get<std::string>() << "): ";
      if (s["verdict"] == "unreadable") {
        out << "UNREADABLE: " << s["error"].get<std::string>() << '\n';
        continue;
      }
      out << (s["verdict"] == "identical" ? "identical, " : "DIFFERENT: ") << count_text(s);
      if (s["after_earlier_difference"].get<bool>() && s["verdict"] != "identical")
        out << "; follows an earlier difference, " << s["new_in_stage"].get<std::size_t>() << " new in this stage";
      out << '\n';
      if (!s.contains("first")) continue;
      const auto& f = s["first"];
      out << "    first in sdg's decision order: " << element_text(f) << " (sdg: " << f["sdg"].get<std::string>()
          << "; theirs: " << f["theirs"].get<std::string>() << ")\n";
      out << "    sdg: " << f["explanation"].get<std::string>() << '\n';
      for (const auto& d : f["decisions"]) out << "      " << d.get<std::string>() << '\n';
      if (f.contains("decisions_at_end_points")) {
        out << "    sdg's Step " << s["stage"].get<std::string>().substr(4, 1) << " decisions at its end points:\n";
        for (const auto& d : f["decisions_at_end_points"]) out << "      " << d.get<std::string>() << '\n';
      }
      if (f.contains("tie")) out << "    " << f["tie"].get<std::string>() << '\n';
      if (f.contains("leaf_geometry")) out << "    " << f["leaf_geometry"].get<std::string>() << '\n';
    }
  }
  out << "verdict: " << report["identical"] << " of " << report["inputs"].size()
      << " input(s) identical in every stage written" << '\n';
}

std::string markdown_cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string("<br>") : std::string(1, c);
  return out;
}

void write_markdown(const std::string& path, const nlohmann::json& report) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# sdg conform\n\nImplementation: `" << report["implementation"].get<std::string>() << "`\n\n"
        << report["identical"] << " of " << report["inputs"].size() << " input(s) identical in every stage written.\n\n"
        << "| input | stage | verdict | first difference | sdg's explanation |\n|---|---|---|---|---|\n";
    for (const auto& r : report["inputs"]) {
      const auto stages = r.value("stages", nlohmann::json::array());
      if (stages.empty())
        out << "| " << r["input"].get<std::string>() << " | | " << r["verdict"].get<std::string>() << " | | "
            << markdown_cell(r.value("reason", "")) << " |\n";
      for (const auto& s : stages) {
        out << "| " << r["input"].get<std::string>() << " | " << s["stage"].get<std::string>() << " | "
            << s["verdict"].get<std::string>() << " | ";
        if (s.contains("first")) {
          const auto& f = s["first"];
          std::string why = f["explanation"].get<std::string>();
          if (!f["decisions"].empty()) why += "\n" + f["decisions"][0].get<std::string>();
          if (f.contains("decisions_at_end_points"))
            why += "\nat its end points: " + f["decisions_at_end_points"][0].get<std::string>();
          if (f.contains("tie")) why += "\n" + f["tie"].get<std::string>();
          if (f.contains("leaf_geometry")) why += "\n" + f["leaf_geometry"].get<std::string>();
          out << markdown_cell(element_text(f) + " (sdg: " + f["sdg"].get<std::string>() + "; theirs: " +
                               f["theirs"].get<std::string>() + ")")
              << " | " << markdown_cell(why);
        } else {
          out << markdown_cell(s["verdict"] == "unreadable" ? s["error"].get<std::string>() : count_text(s)) << " |";
        }
        out << " |\n";
      }
    }
  });
}

int run_conform(const ConformOptions& o) {
  const std::vector<Input> inputs = collect_inputs(o);
  const bool temporary = o.work.empty();
  const fs::path work = temporary ? fs::temp_directory_path() / ("sdg-conform-" + std::to_string(getpid())) : fs::path(o.work);
  fs::create_directories(work);
  nlohmann::json report = {{"format", "sdg-conform/1"}, {"implementation", o.impl}, {"inputs", nlohmann::json::array()}};
  std::size_t identical = 0, errors = 0;
  for (const Input& in : inputs) {
    try {
      report["inputs"].push_back(conform_input(o, in, work));
    } catch (const InputError& x) {  // this input cannot be compared; the others still are
      report["inputs"].push_back({{"input", in.name}, {"points", in.points}, {"verdict", "error"}, {"reason", x.what()}});
      ++errors;
    }
    identical += report["inputs"].back()["verdict"] == "identical";
  }
  report["identical"] = identical;
  report["verdict"] = identical == inputs.size() ? "conforms" : "departs";
  if (temporary) fs::remove_all(work);
  print_text(std::cout, report);
  if (!o.json.empty()) write_file_atomically(o.json, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  if (!o.markdown.empty()) write_markdown(o.markdown, report);
  return errors > 0 ? 2 : identical == inputs.size() ? 0 : 1;
}

}  // namespace

Runner add_conform_command(CLI::App& app) {
  auto* sub = app.add_subcommand("conform", "Compare another implementation's stages and mesh with sdg's, input by input");
  auto o = std::make_shared<ConformOptions>();
  sub->add_option("inputs", o->inputs, "Point files, fixture bundle folders, or folders of point files")->required();
  sub->add_option("--impl", o->impl,
                  "The other implementation's command; {in} is replaced by the points file, {outdir} by the "
                  "folder it writes sdgK.obj/.edges and mesh.obj/.faces into, {name} by the input's name")
      ->required();
  sub->add_option("--work", o->work, "Keep every run's output folder and log here (default: a temporary folder)");
  sub->add_option("--json", o->json, "Write the report as JSON");
  sub->add_option("--markdown", o->markdown, "Write the report as a Markdown table");
  sub->add_option("--data-dir", o->data_dir, "Folder of real scans (SDG_DATA_DIR), for index-only bundles");
  sub->add_option("--profile", o->profile, "Reading set when the implementation declares none (readings.json)");
  sub->add_option("--reading", o->readings, "Set one reading: NAME=VALUE (repeatable)")->allow_extra_args(false);
  o->params.add_to(*sub);
  o->rules.add_to(*sub);
  sub->footer(
      "Exit status: 0 every stage written is identical for every input; 1 a difference, a failed run or "
      "nothing written; 2 bad usage or an input that could not be compared.\nExample: sdg conform --impl 'python3 "
      "tools/conformance/float_steps12.py {in} {outdir}' fixtures/certified/torus --markdown report.md");
  return [o] { return run_conform(*o); };
}

}  // namespace sdg::cli
