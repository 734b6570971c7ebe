#include "cli/trace_events.hpp"

#include "sdg/core/readings.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/rules/registry.hpp"

#include <map>
#include <sstream>

namespace sdg::cli {

std::vector<TraceEvent> read_trace_file(const std::string& path) {
  std::istringstream in(read_file_bytes(path));
  std::vector<TraceEvent> out;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      TraceEvent e;
      e.line = number;
      e.step = j.at("step").get<int>();
      e.rule = j.at("rule").get<std::string>();
      e.candidate = j.at("candidate").get<std::vector<std::size_t>>();
      e.accepted = j.at("verdict").get<std::string>() == "accepted";
      if (j.contains("witness_kind")) e.witness_kind = j["witness_kind"].get<std::string>();
      if (j.contains("witness")) e.witness = j["witness"].get<std::vector<std::size_t>>();
      if (j.contains("note")) e.note = j["note"].get<std::string>();
      if (j.contains("values")) e.values = j["values"];
      if (j.contains("def5_excluded")) e.def5_excluded = j["def5_excluded"].get<std::vector<std::vector<std::size_t>>>();
      if (j.contains("profile")) e.profile = j["profile"].get<std::string>();
      if (j.contains("readings")) e.readings = j["readings"];
      out.push_back(std::move(e));
    } catch (const nlohmann::json::exception& x) {
      throw InputError(path + ":" + std::to_string(number) + ": not a trace event (" + x.what() + ")");
    }
  }
  return out;
}

std::vector<TraceEvent> trace_events(const Trace& trace, const PointSet& points) {
  auto to_input = [&](const std::vector<std::size_t>& canonical) {
    std::vector<std::size_t> out;
    for (std::size_t c : canonical) out.push_back(points.input_index.at(c));
    return out;
  };
  std::vector<TraceEvent> out;
  for (const Decision& d : trace.decisions()) {
    TraceEvent e;
    e.line = out.size() + 1;
    e.step = d.step;
    e.rule = d.rule;
    e.candidate = to_input(d.candidate);
    e.accepted = d.accepted;
    e.witness_kind = witness_kind_name(d.witness_kind);
    e.witness = to_input(d.witness);
    e.note = d.note;
    for (const auto& [name, value] : d.values) e.values[name] = value;
    for (const auto& [x, y] : d.def5_excluded) e.def5_excluded.push_back(to_input({x, y}));
    e.profile = d.profile;
    for (const auto& [name, value] : d.readings) e.readings[name] = value;
    out.push_back(std::move(e));
  }
  return out;
}

std::string reading_set_text(const std::vector<TraceEvent>& events) {
  for (const TraceEvent& e : events) {
    if (e.step != 0 || e.rule != "rule_set") continue;
    if (e.profile.empty()) return "legacy";
    ReadingSet set = ReadingSet::profile(e.profile);
    for (const auto& [name, value] : e.readings.items())
      if (find_reading(name)) set.set(name, value.get<std::string>());
    return set.summary();
  }
  return "not recorded";
}

nlohmann::json to_json(const TraceEvent& e) {
  nlohmann::json j = {{"line", e.line},
                      {"step", e.step},
                      {"rule", e.rule},
                      {"candidate", e.candidate},
                      {"verdict", e.accepted ? "accepted" : "rejected"}};
  if (!e.witness_kind.empty()) j["witness_kind"] = e.witness_kind, j["witness"] = e.witness;
  if (!e.note.empty()) j["note"] = e.note;
  if (!e.values.empty()) j["values"] = e.values;
  if (!e.def5_excluded.empty()) j["def5_excluded"] = e.def5_excluded;
  return j;
}

std::string rule_name(const std::string& rule) {
  // "rule01", "rule01_overlaying_edges": the registry's paper number and title without " Rule".
  if (rule.size() >= 6 && rule.compare(0, 4, "rule") == 0 && std::isdigit(rule[4]) && std::isdigit(rule[5]))
    if (const RuleInfo* r = find_rule_info(rule.substr(0, 6))) {
      const std::string suffix = " Rule";
      const std::string& t = r->title;
      const bool ends = t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0;
      return r->paper + " (" + (ends ? t.substr(0, t.size() - suffix.size()) : t) + ")";
    }
  static const std::map<std::string, std::string> others = {
      {"emst", "EMST"},
      {"step2_leaf_extension", "leaf extension"},
      {"search_cone", "search cone"},
      {"leaf", "leaf"},
      {"def1_ring", "Definition 1 (ring)"},
      {"def2_path", "Definition 2 (path)"},
      {"step5_path_connection", "path connection"},
      {"step6_associated_edges", "associated edges"},
      {"operation4", "Operation 4 (face inserted)"},
      {"face_exists", "Operation 4 (face already inserted)"},
      {"close_holes", "closing pass (beyond the paper)"},
      {"close_holes_take_out", "closing pass: taken out"},
      {"close_holes_put_back", "closing pass: put back"},
      {"degenerate", "degenerate triangle (collinear points)"}};
  const auto it = others.find(rule);
  return it == others.end() ? rule : it->second;
}

}  // namespace sdg::cli
