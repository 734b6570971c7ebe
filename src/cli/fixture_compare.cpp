// Comparing two fixture bundles file by file in manifest order, naming the
// first differing stage and element (docs/spec/fixtures.md). Elements are
// named by 0-based input indices in every form (.obj "l"/"f" lines are 1-based).
#include "cli/fixture_bundle.hpp"
#include "cli/stage_files.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace sdg::cli {
namespace {

using Edge = IndexEdge;

std::vector<std::string> lines_of(const std::string& bytes) {
  std::vector<std::string> out;
  std::istringstream in(bytes);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string face_text(const std::vector<long>& f) {
  std::string s = "(";
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? " " : "") + std::to_string(f[i]);
  return s + ")";
}

std::string first_line_difference(const std::string& file, const std::string& what, const std::string& expected,
                                  const std::string& actual) {
  const auto e = lines_of(expected), a = lines_of(actual);
  for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    const std::string el = i < e.size() ? e[i] : "<end of file>", al = i < a.size() ? a[i] : "<end of file>";
    if (el != al)
      return file + ": first difference at line " + std::to_string(i + 1) + " (" + what + " " + std::to_string(i + 1) +
             "):\n  expected:    " + el + "\n  regenerated: " + al;
  }
  return file + ": differs (line endings or trailing bytes)";
}

std::string describe(const std::string& file, const std::string& expected, const std::string& actual) {
  const bool obj = ends_with(file, ".obj");
  if (file.rfind("sdg", 0) == 0 && (obj || ends_with(file, ".edges"))) {
    const std::string stage = "stage SDG(" + file.substr(3, file.find('.') - 3) + ") (" + file + ")";
    const auto e = parse_stage_edges(expected, obj), a = parse_stage_edges(actual, obj);
    std::set<Edge> all;
    for (const auto& [edge, group] : e) all.insert(edge);
    for (const auto& [edge, group] : a) all.insert(edge);
    for (const Edge& edge : all) {
      const auto ei = e.find(edge), ai = a.find(edge);
      const std::string eg = ei == e.end() ? "absent" : "in group " + ei->second;
      const std::string ag = ai == a.end() ? "absent" : "in group " + ai->second;
      if (eg != ag)
        return stage + ": first differing element: edge " + std::to_string(edge.first) + "-" +
               std::to_string(edge.second) + " (input indices): expected " + eg + ", regenerated " + ag + " (" +
               std::to_string(e.size()) + " vs " + std::to_string(a.size()) + " edges)";
    }
    return first_line_difference(stage, "vertex or comment line", expected, actual);
  }
  if (file.rfind("mesh.", 0) == 0) {
    const auto e = parse_mesh_faces(expected, obj), a = parse_mesh_faces(actual, obj);
    // Is it the face set, or only the order or orientation of the faces?
    auto face_set = [](std::vector<std::vector<long>> faces) {
      for (auto& f : faces) std::sort(f.begin(), f.end());
      return std::set<std::vector<long>>(faces.begin(), faces.end());
    };
    const auto es = face_set(e), as = face_set(a);
    if (es != as) {
      std::vector<std::vector<long>> only_e, only_a;
      std::set_difference(es.begin(), es.end(), as.begin(), as.end(), std::back_inserter(only_e));
      std::set_difference(as.begin(), as.end(), es.begin(), es.end(), std::back_inserter(only_a));
      const bool missing = !only_e.empty() && (only_a.empty() || only_e.front() < only_a.front());
      return "mesh (" + file + "): first differing element: face " + face_text(missing ? only_e.front() : only_a.front()) +
             " (input indices, sorted) " + (missing ? "expected, absent when regenerated" : "regenerated, not expected") +
             " (" + std::to_string(only_e.size()) + " expected faces absent, " + std::to_string(only_a.size()) +
             " new; " + std::to_string(e.size()) + " vs " + std::to_string(a.size()) + " faces)";
    }
    for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
      const std::string ef = i < e.size() ? face_text(e[i]) : "absent", af = i < a.size() ? face_text(a[i]) : "absent";
      if (ef != af)
        return "mesh (" + file + "): same face set, but order or orientation differ: first at face #" +
               std::to_string(i) + " (input indices): expected " + ef + ", regenerated " + af;
    }
    return first_line_difference("mesh (" + file + ")", "vertex line", expected, actual);
  }
  if (file == "trace.jsonl") return first_line_difference("trace (" + file + ")", "decision", expected, actual);
  return first_line_difference(file, "line", expected, actual);
}

std::string read_or_absent(const std::string& path) {
  return std::filesystem::exists(path) ? read_file_bytes(path) : std::string("<absent>\n");
}

}  // namespace

std::optional<std::string> first_bundle_difference(const std::string& expected, const std::string& actual) {
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(read_file_bytes(expected + "/manifest.json"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(expected + "/manifest.json: not a fixture manifest: " + e.what());
  }
  std::vector<std::string> files;
  for (const auto& f : manifest.at("files")) files.push_back(f.at("file").get<std::string>());
  files.push_back("manifest.json");
  for (const std::string& f : files) {
    const std::string e = read_or_absent(expected + "/" + f), a = read_or_absent(actual + "/" + f);
    if (e != a) return describe(f, e, a);
  }
  return std::nullopt;
}

}  // namespace sdg::cli
