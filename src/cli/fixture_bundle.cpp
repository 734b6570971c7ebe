// Writing a certified fixture bundle (format: docs/spec/fixtures.md).
#include "cli/fixture_bundle.hpp"

#include "sdg/core/readings.hpp"
#include "sdg/io/atomic_file.hpp"
#include "sdg/io/decimal.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/params_text.hpp"
#include "sdg/io/point_set.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/trace_writer.hpp"
#include "sdg/io/writers.hpp"
#include "sdg/pipeline.hpp"
#include "sdg/rules/registry.hpp"
#include "sdg/steps/step7_mesh_topology.hpp"
#include "verify/certify.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>

namespace sdg::cli {
namespace {

constexpr const char* kFormat = "sdg-fixture/1";

std::string stage_file(std::size_t stage, bool index_only) {
  return "sdg" + std::to_string(stage) + (index_only ? ".edges" : ".obj");
}

void write_points_xyz(const std::string& path, const PointSet& points) {
  write_file_atomically(path, [&](std::ostream& out) {
    for (std::size_t i = 0; i < points.input_size(); ++i) {
      const Point3& p = points.points[points.canonical_of_input[i]];
      out << to_decimal(p.x) << ' ' << to_decimal(p.y) << ' ' << to_decimal(p.z) << '\n';
    }
  });
}

// A stage without coordinates: the groups of write_graph, edges as 0-based input index pairs.
void write_index_only_graph(const std::string& path, const PointSet& points, const Sdg& graph, std::size_t stage) {
  std::map<std::string, std::vector<EdgeKey>> groups;
  for (const auto& [a, b] : graph.edges())
    groups[edge_group(graph.info(a, b))].push_back(edge_key(points.input_index[a], points.input_index[b]));
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# sdg stage SDG(" << stage << "), index-only: " << graph.edge_count()
        << " edges as 0-based input index pairs, grouped as in sdg<k>.obj\n";
    for (auto& [name, group] : groups) {
      std::sort(group.begin(), group.end());
      out << "g " << name << '\n';
      for (const auto& [a, b] : group) out << a << ' ' << b << '\n';
    }
  });
}

void write_index_only_mesh(const std::string& path, const PointSet& points, const std::vector<Face>& faces) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# sdg mesh, index-only: " << faces.size() << " oriented faces as 0-based input index triples\n";
    for (const Face& f : faces)
      out << points.input_index[f[0]] << ' ' << points.input_index[f[1]] << ' ' << points.input_index[f[2]] << '\n';
  });
}

verify::CheckOptions check_options(const Params& params) {
  verify::CheckOptions options;  // the certificate's bounds are the parameters the mesh was built with
  options.bounds.facepair_anglemin = params.facepair_anglemin;
  options.bounds.thin_triangle_anglemin = params.thin_triangle_anglemin;
  options.bounds.overlay_anglemin = params.overlay_anglemin;
  return options;
}

// The rule set of a bundle: the registry with its disabled entries switched off.
RuleSet rule_set(const std::vector<std::string>& disabled) {
  RuleSet rules;
  for (const std::string& name : disabled) rules.disable(name);
  rules.check();
  return rules;
}

// The rules and definitions that ran, in registry order.
nlohmann::json enabled_rules(const RuleSet& rules) {
  nlohmann::json names = nlohmann::json::array();
  for (const RuleInfo& r : rule_registry())
    if (rules.enabled(r.name)) names.push_back(r.name);
  return names;
}

}  // namespace

bool write_bundle(const BundleSource& source, const std::string& dir, unsigned threads) {
  Params params;
  for (const std::string& a : source.param_overrides) set_param_assignment(params, a);
  const std::string input_bytes = read_file_bytes(source.points_path);
  const RawMesh raw = read_mesh_file(source.points_path);
  const PointSet points = make_point_set(raw.vertices, source.points_path);
  const bool index_only = !source.data_dir_path.empty();

  Trace trace(true);
  const RuleSet rules = rule_set(source.disabled_rules);
  ReadingSet readings = ReadingSet::profile(source.profile);
  for (const std::string& a : source.readings) readings.set_assignment(a);
  const PipelineResult result = run_pipeline({points, params, false, rules, threads, readings}, kFinalStage, trace);
  const MeshTopology topology = mesh_topology(points.points, result.faces);

  std::filesystem::create_directories(dir);
  std::vector<std::string> files;  // in the order of the comparison
  if (!index_only) {
    write_points_xyz(dir + "/input.xyz", points);
    files.push_back("input.xyz");
  }
  for (std::size_t k = 0; k < result.stages.size(); ++k) {
    const std::string name = stage_file(k + 1, index_only);
    if (index_only)
      write_index_only_graph(dir + "/" + name, points, result.stages[k], k + 1);
    else
      write_graph(dir + "/" + name, points, result.stages[k]);
    files.push_back(name);
  }
  const std::string mesh_name = index_only ? "mesh.faces" : "mesh.obj";
  if (index_only)
    write_index_only_mesh(dir + "/" + mesh_name, points, topology.oriented);
  else
    write_mesh(dir + "/" + mesh_name, points, topology.oriented);
  files.push_back(mesh_name);
  write_trace(dir + "/trace.jsonl", trace, points, !index_only);  // no numbers derived from a scan
  files.push_back("trace.jsonl");

  // The certificate of `sdg verify MESH --points INPUT` with the parameters' bounds.
  RawMesh mesh;
  for (std::size_t i = 0; i < points.input_size(); ++i) mesh.vertices.push_back(points.points[points.canonical_of_input[i]]);
  for (const Face& f : topology.oriented)
    mesh.faces.push_back({points.input_index[f[0]], points.input_index[f[1]], points.input_index[f[2]]});
  verify::Certificate certificate = verify::certify(mesh, &mesh.vertices, check_options(params));
  // The input as the bundle holds it: its input.xyz, or the referenced scan.
  certificate.input_sha256 = verify::sha256_hex(index_only ? input_bytes : read_file_bytes(dir + "/input.xyz"));
  certificate.mesh_sha256 = verify::sha256_hex(read_file_bytes(dir + "/" + mesh_name));
  write_file_atomically(dir + "/certificate.json",
                        [&](std::ostream& out) { out << verify::to_json(certificate).dump(2) << '\n'; });
  files.push_back("certificate.json");

  nlohmann::ordered_json manifest;
  manifest["format"] = kFormat;
  manifest["sdg_version"] = SDG_VERSION;
  if (index_only)
    manifest["input"] = {{"data_dir_path", source.data_dir_path}, {"sha256", verify::sha256_hex(input_bytes)}};
  else
    manifest["input"] = {{"file", "input.xyz"}};
  manifest["input"]["points_read"] = points.input_size();
  manifest["input"]["points_distinct"] = points.size();
  manifest["param_overrides"] = source.param_overrides;
  nlohmann::ordered_json param_set;
  for (const ParamDescriptor& d : param_descriptors()) param_set[d.name] = to_decimal(params.*d.member);
  manifest["params"] = param_set;
  manifest["rules"] = enabled_rules(rules);
  manifest["rules_disabled"] = rules.disabled();
  if (!readings.is_legacy()) {  // a legacy bundle's manifest keeps its first form
    nlohmann::ordered_json values;
    for (const auto& [name, value] : readings.values()) values[name] = value;
    nlohmann::ordered_json changes = nlohmann::ordered_json::array();
    for (const auto& [name, value] : readings.changes()) changes.push_back(name + "=" + value);
    manifest["readings"] = {{"profile", readings.profile_name()}, {"changes", changes}, {"values", values}};
  }
  manifest["form"] = index_only ? "index-only" : "full";
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < result.stages.size(); ++k)
    stages.push_back({{"stage", k + 1}, {"file", stage_file(k + 1, index_only)}, {"edges", result.stages[k].edge_count()}});
  manifest["stages"] = stages;
  manifest["mesh"] = {{"file", mesh_name},
                      {"faces", result.faces.size()},
                      {"objects", topology.components},
                      {"boundary_loops", topology.boundary_loops},
                      {"non_orientable_objects", topology.non_orientable_components},
                      {"points_in_no_face", topology.vertices_without_face}};
  manifest["trace"] = {{"file", "trace.jsonl"}, {"decisions", trace.decisions().size()}};
  manifest["certificate"] = {{"file", "certificate.json"}, {"valid", certificate.valid}};
  nlohmann::ordered_json hashes = nlohmann::ordered_json::array();
  for (const std::string& f : files)
    hashes.push_back({{"file", f}, {"sha256", verify::sha256_hex(read_file_bytes(dir + "/" + f))}});
  manifest["files"] = hashes;
  write_file_atomically(dir + "/manifest.json", [&](std::ostream& out) { out << manifest.dump(2) << '\n'; });
  return certificate.valid;
}

namespace {

nlohmann::json read_manifest(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  try {
    return nlohmann::json::parse(read_file_bytes(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not a fixture manifest: " + e.what());
  }
}

}  // namespace

bool bundle_needs_data_dir(const std::string& dir) { return read_manifest(dir)["input"].contains("data_dir_path"); }

BundleSource bundle_source(const std::string& dir, const std::string& data_dir) {
  const nlohmann::json manifest = read_manifest(dir);
  BundleSource source;
  for (const auto& a : manifest.at("param_overrides")) source.param_overrides.push_back(a.get<std::string>());
  if (manifest.contains("rules_disabled"))
    for (const auto& r : manifest.at("rules_disabled")) source.disabled_rules.push_back(r.get<std::string>());
  if (manifest.contains("readings")) {
    source.profile = manifest["readings"].at("profile").get<std::string>();
    for (const auto& a : manifest["readings"].at("changes")) source.readings.push_back(a.get<std::string>());
  }
  const nlohmann::json& input = manifest.at("input");
  if (!input.contains("data_dir_path")) {
    source.points_path = dir + "/" + input.at("file").get<std::string>();
    return source;
  }
  source.data_dir_path = input.at("data_dir_path").get<std::string>();
  source.points_path = data_dir + "/" + source.data_dir_path;
  if (!std::filesystem::exists(source.points_path))
    throw InputError(source.points_path + ": the scan this bundle references is absent (SDG_DATA_DIR)");
  const std::string sha = verify::sha256_hex(read_file_bytes(source.points_path));
  if (sha != input.at("sha256").get<std::string>())
    throw InputError(source.points_path + ": SHA-256 " + sha + " differs from the manifest's " +
                             input.at("sha256").get<std::string>() + " (a different scan)");
  return source;
}

}  // namespace sdg::cli
