#include "cli/conform_compare.hpp"

#include "cli/stage_files.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/io/writers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

namespace sdg::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kNever = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kSentences = 6;  // decisions quoted per element

std::optional<std::string> stage_file_in(const std::string& dir, int k) {
  for (const char* ext : {".obj", ".edges"}) {
    const std::string name = "sdg" + std::to_string(k) + ext;
    if (fs::is_regular_file(dir + "/" + name)) return name;
  }
  return std::nullopt;
}

std::optional<std::string> mesh_file_in(const std::string& dir) {
  for (const char* name : {"mesh.obj", "mesh.faces", "mesh.off", "mesh.ply"})
    if (fs::is_regular_file(dir + "/" + name)) return std::string(name);
  return std::nullopt;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// An input index of the other implementation as sdg names the point: an exact
// duplicate is the first occurrence of its coordinates.
std::size_t sdg_index(const PointSet& points, long i, const std::string& file) {
  if (i < 0 || static_cast<std::size_t>(i) >= points.input_size())
    throw InputError(file + ": point index " + std::to_string(i) + " out of range (" +
                     std::to_string(points.input_size()) + " input points)");
  return points.input_index[points.canonical_of_input[static_cast<std::size_t>(i)]];
}

std::string edge_text(const Edge& e) { return std::to_string(e.first) + "–" + std::to_string(e.second); }

std::string quoted(const TraceEvent& e) {
  return "[trace line " + std::to_string(e.line) + "] " + event_sentence(e);
}

// sdg's stage k by input indices with each edge's group.
std::map<Edge, std::string> sdg_stage(const SdgRun& sdg, int k) {
  std::map<Edge, std::string> out;
  const Sdg& graph = sdg.result.stages.at(k - 1);
  for (const auto& [a, b] : graph.edges())
    out[make_edge(sdg.points.input_index[a], sdg.points.input_index[b])] = edge_group(graph.info(a, b));
  return out;
}

std::map<Edge, std::string> their_stage(const SdgRun& sdg, const std::string& path) {
  std::map<Edge, std::string> out;
  for (const auto& [e, group] : parse_stage_edges(read_file_bytes(path), ends_with(path, ".obj"))) {
    const std::size_t a = sdg_index(sdg.points, e.first, path), b = sdg_index(sdg.points, e.second, path);
    if (a == b) throw InputError(path + ": a loop edge at point " + std::to_string(a));
    out[make_edge(a, b)] = group;
  }
  return out;
}

std::set<Triangle> their_faces(const SdgRun& sdg, const std::string& path) {
  std::vector<std::vector<long>> faces;
  if (ends_with(path, ".faces")) {
    faces = parse_mesh_faces(read_file_bytes(path), false);
  } else {
    const RawMesh mesh = read_mesh_file(path);
    if (mesh.vertices.size() != sdg.points.input_size())
      throw InputError(path + ": " + std::to_string(mesh.vertices.size()) + " vertices, but the input has " +
                       std::to_string(sdg.points.input_size()) + " points (vertex i must be input point i)");
    for (const auto& f : mesh.faces) faces.emplace_back(f.begin(), f.end());
  }
  std::set<Triangle> out;
  for (const auto& f : faces) {
    if (f.size() != 3) throw InputError(path + ": a face with " + std::to_string(f.size()) + " corners");
    out.insert(make_triangle(sdg_index(sdg.points, f[0], path), sdg_index(sdg.points, f[1], path),
                             sdg_index(sdg.points, f[2], path)));
  }
  return out;
}

Rational squared_length(const SdgRun& sdg, const Edge& e) {
  const auto& p = sdg.points;
  return squared_distance(p.points[p.canonical_of_input[e.first]], p.points[p.canonical_of_input[e.second]]);
}

// The place of edge e in sdg's decision order for stage k: first the Step k
// decisions (on e, else at its end points: the leaf of Step 2), then the
// earlier ones on e, then edges sdg never decided on.
std::pair<int, std::size_t> decided_at(const SdgRun& sdg, const Edge& e, int k) {
  const auto& events = sdg.trace.events();
  for (std::size_t i : sdg.trace.events_of_edge(e))
    if (events[i].step == k) return {0, i};
  std::size_t at_point = kNever;
  for (std::size_t p : {e.first, e.second})
    for (std::size_t i : sdg.trace.events_of_point(p))
      if (events[i].step == k) at_point = std::min(at_point, i);
  if (at_point != kNever) return {0, at_point};
  for (std::size_t i : sdg.trace.events_of_edge(e))
    if (events[i].step < k) return {1, i};
  return {2, 0};
}

// What sdg did with edge e up to Step k, and the stages up to k that hold it.
std::string edge_summary(const SdgRun& sdg, const Edge& e, int k) {
  std::string s;
  for (std::size_t i : sdg.trace.events_of_edge(e)) {
    const TraceEvent& x = sdg.trace.events()[i];
    if (x.step > k) continue;
    const std::string step = "Step " + std::to_string(x.step);
    if (x.accepted && (x.step == 1 || x.step == 2 || x.step == 5 || x.step == 6))
      s += "added in " + step + " (" + rule_name(x.rule) + "). ";
    else if (!x.accepted && x.step == 4)
      s += "deleted in Step 4 by " + rule_name(x.rule) + ". ";
    else if (!x.accepted && x.step == 1)
      s += "rejected in Step 1: it closes a cycle of edges earlier in the EMST order. ";
    else if (!x.accepted && x.rule.rfind("rule", 0) == 0)
      s += "refused in " + step + " by " + rule_name(x.rule) + ". ";
  }
  if (s.empty()) s = "never a candidate of Steps 1–" + std::to_string(k) + ". ";
  std::string in;
  for (int j = 1; j <= k; ++j)
    if (sdg.trace.stage_edges(j).count(e)) in += " SDG(" + std::to_string(j) + ")";
  return s + (in.empty() ? "In no stage up to SDG(" + std::to_string(k) + ")." : "In" + in + ".");
}

// sdg's account of edge e in stage k: its own decisions up to Step k or, when
// it never was a candidate, the Step k decisions at its end points.
nlohmann::json explain_edge(const SdgRun& sdg, const Edge& e, int k) {
  nlohmann::json out = {{"explanation", edge_summary(sdg, e, k)}, {"decisions", nlohmann::json::array()}};
  const auto& events = sdg.trace.events();
  const std::vector<std::size_t> on_edge = sdg.trace.events_of_edge(e);
  for (std::size_t i : on_edge)
    if (events[i].step <= k && out["decisions"].size() < kSentences) out["decisions"].push_back(quoted(events[i]));
  if (std::none_of(on_edge.begin(), on_edge.end(), [&](std::size_t i) { return events[i].step == k; })) {
    nlohmann::json at = nlohmann::json::array();
    std::set<std::size_t> seen;
    for (std::size_t p : {e.first, e.second})
      for (std::size_t i : sdg.trace.events_of_point(p))
        if (events[i].step == k && seen.insert(i).second && at.size() < kSentences) at.push_back(quoted(events[i]));
    if (!at.empty()) out["decisions_at_end_points"] = at;
  }
  return out;
}

// An exact tie behind a difference: edges on the other side of the comparison
// (in sdg and not in theirs, or the reverse) with exactly the squared length of
// e that share a point with e, or for Step 1 (whose ties reach along a cycle)
// lie anywhere, those sharing a point first.
std::string tie_note(const SdgRun& sdg, const Edge& e, const std::vector<Edge>& other_side, const char* other_name,
                     bool anywhere) {
  const Rational length = squared_length(sdg, e);
  std::vector<Edge> adjacent, apart;
  for (const Edge& o : other_side) {
    if (squared_length(sdg, o) != length) continue;
    const bool shares = o.first == e.first || o.first == e.second || o.second == e.first || o.second == e.second;
    if (shares || anywhere) (shares ? adjacent : apart).push_back(o);
  }
  adjacent.insert(adjacent.end(), apart.begin(), apart.end());
  if (adjacent.empty()) return "";
  std::string note = "exact tie: |" + edge_text(e) + "|² = " + to_decimal(length) + " = ";
  for (std::size_t i = 0; i < adjacent.size() && i < 3; ++i) note += (i ? ", |" : "|") + edge_text(adjacent[i]) + "|²";
  note += ", " + std::string(adjacent.size() == 1 ? "an edge " : "edges ") + other_name +
          " (sdg orders exact ties canonically, docs/spec/fixtures.md)";
  if (adjacent.size() > 3) note += "; " + std::to_string(adjacent.size()) + " such edges in all";
  return note;
}

// `earlier`: the differing edges of the stage compared before (in: empty for
// the first), replaced by this stage's. The first difference reported is the
// first in sdg's decision order among those this stage adds, if any.
// For a Step 2 difference at a leaf of sdg's SDG(1): how the edge lies
// against Step 2's bounds (display only; sdg decided exactly), so that a
// departure on the cone boundary or at the length bound shows as one.
std::string leaf_geometry(const SdgRun& sdg, const Edge& e) {
  const Sdg& sdg1 = sdg.result.stages.at(0);
  const auto& p = sdg.points;
  for (const auto& [leaf, other] : {std::pair{e.first, e.second}, std::pair{e.second, e.first}}) {
    const std::size_t l = p.canonical_of_input[leaf], x = p.canonical_of_input[other];
    if (sdg1.degree(l) != 1) continue;
    const std::size_t q = sdg1.neighbours(l).front();
    auto vec = [&](std::size_t from, std::size_t to) {
      const Point3 &a = p.points[from], &b = p.points[to];
      return std::array<double, 3>{Rational(b.x - a.x).get_d(), Rational(b.y - a.y).get_d(), Rational(b.z - a.z).get_d()};
    };
    const auto axis = vec(q, l), d = vec(l, x);
    const double la = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const double ld = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double cos = (axis[0] * d[0] + axis[1] * d[1] + axis[2] * d[2]) / (la * ld);
    char text[320];
    std::snprintf(text, sizeof text,
                  "at leaf %zu (SDG(1) edge %zu–%zu): %.15g° off the leaf edge's continuation (the cone's "
                  "half-opening is %.15g°), %.15g × the leaf edge's length (leaf_srch_len_factmax = %.15g); "
                  "doubles, for display: sdg decides both exactly",
                  leaf, leaf, p.input_index[q], std::acos(std::clamp(cos, -1.0, 1.0)) * 180 / M_PI,
                  sdg.params.leaf_search_cone_angle.get_d() / 2, ld / la, sdg.params.leaf_srch_len_factmax.get_d());
    return text;
  }
  return "";
}

nlohmann::json compare_stage(const SdgRun& sdg, int k, const std::string& dir, const std::string& file,
                             std::set<Edge>& earlier) {
  nlohmann::json entry = {{"stage", "SDG(" + std::to_string(k) + ")"}, {"file", file}};
  std::map<Edge, std::string> theirs;
  try {
    theirs = their_stage(sdg, dir + "/" + file);
  } catch (const InputError& x) {
    entry["verdict"] = "unreadable";
    entry["error"] = x.what();
    return entry;
  }
  const std::map<Edge, std::string> ours = sdg_stage(sdg, k);
  const bool their_groups = std::any_of(theirs.begin(), theirs.end(), [](const auto& g) { return !g.second.empty(); });
  std::vector<Edge> only_sdg, only_theirs, regrouped;
  for (const auto& [e, group] : ours) {
    const auto it = theirs.find(e);
    if (it == theirs.end()) only_sdg.push_back(e);
    else if (their_groups && it->second != group) regrouped.push_back(e);
  }
  for (const auto& [e, group] : theirs)
    if (!ours.count(e)) only_theirs.push_back(e);
  entry["sdg_elements"] = ours.size();
  entry["their_elements"] = theirs.size();
  entry["only_sdg"] = only_sdg.size();
  entry["only_theirs"] = only_theirs.size();
  entry["group_differs"] = regrouped.size();
  entry["groups_compared"] = their_groups;
  std::set<Edge> differing;
  for (const auto* list : {&only_sdg, &only_theirs, &regrouped}) differing.insert(list->begin(), list->end());
  const std::set<Edge> before = std::move(earlier);
  earlier = differing;
  if (differing.empty()) {
    entry["verdict"] = "identical";
    return entry;
  }
  entry["verdict"] = "different";
  std::vector<std::pair<std::pair<int, std::size_t>, Edge>> order, order_new;
  for (const Edge& e : differing) {
    order.push_back({decided_at(sdg, e, k), e});
    if (!before.count(e)) order_new.push_back(order.back());
  }
  entry["new_in_stage"] = order_new.size();
  const Edge first = std::min_element(order_new.empty() ? order.begin() : order_new.begin(),
                                      order_new.empty() ? order.end() : order_new.end())
                         ->second;
  const auto in_ours = ours.find(first);
  const auto in_theirs = theirs.find(first);
  nlohmann::json f = explain_edge(sdg, first, k);
  f["edge"] = {first.first, first.second};
  f["sdg"] = in_ours == ours.end() ? "absent" : "present, group " + in_ours->second;
  f["theirs"] = in_theirs == theirs.end() ? "absent"
                : their_groups        ? "present, group " + in_theirs->second
                                      : "present";
  const std::string tie = in_ours == ours.end() ? tie_note(sdg, first, only_sdg, "only sdg has", k == 1)
                          : in_theirs == theirs.end() ? tie_note(sdg, first, only_theirs, "only theirs has", k == 1)
                                                      : "";
  if (!tie.empty()) f["tie"] = tie;
  if (k == 2)
    if (const std::string g = leaf_geometry(sdg, first); !g.empty()) f["leaf_geometry"] = g;
  entry["first"] = f;
  return entry;
}

nlohmann::json compare_mesh(const SdgRun& sdg, const std::string& dir, const std::string& file) {
  nlohmann::json entry = {{"stage", "mesh"}, {"file", file}};
  std::set<Triangle> theirs;
  try {
    theirs = their_faces(sdg, dir + "/" + file);
  } catch (const InputError& x) {
    entry["verdict"] = "unreadable";
    entry["error"] = x.what();
    return entry;
  }
  std::set<Triangle> ours;
  for (const Face& f : sdg.result.faces)
    ours.insert(make_triangle(sdg.points.input_index[f[0]], sdg.points.input_index[f[1]], sdg.points.input_index[f[2]]));
  std::vector<Triangle> only_sdg, only_theirs;
  std::set_difference(ours.begin(), ours.end(), theirs.begin(), theirs.end(), std::back_inserter(only_sdg));
  std::set_difference(theirs.begin(), theirs.end(), ours.begin(), ours.end(), std::back_inserter(only_theirs));
  entry["sdg_elements"] = ours.size();
  entry["their_elements"] = theirs.size();
  entry["only_sdg"] = only_sdg.size();
  entry["only_theirs"] = only_theirs.size();
  if (only_sdg.empty() && only_theirs.empty()) {
    entry["verdict"] = "identical";
    return entry;
  }
  entry["verdict"] = "different";
  auto first_event = [&](const Triangle& t) {
    const auto events = sdg.trace.events_of_triangle(t);
    return events.empty() ? kNever : events.front();
  };
  std::vector<std::pair<std::size_t, Triangle>> order;
  for (const auto* list : {&only_sdg, &only_theirs})
    for (const Triangle& t : *list) order.push_back({first_event(t), t});
  const Triangle first = std::min_element(order.begin(), order.end())->second;
  const nlohmann::json why = refusal(sdg.trace, first);
  nlohmann::json f = {{"face", first},
                      {"sdg", ours.count(first) ? "present" : "absent"},
                      {"theirs", theirs.count(first) ? "present" : "absent"},
                      {"explanation", why["reason"]},
                      {"decisions", nlohmann::json::array()}};
  for (std::size_t i : sdg.trace.events_of_triangle(first))
    if (f["decisions"].size() < kSentences) f["decisions"].push_back(quoted(sdg.trace.events()[i]));
  entry["first"] = f;
  return entry;
}

}  // namespace

int highest_stage_written(const std::string& dir) {
  if (mesh_file_in(dir)) return kFinalStage;
  for (int k = kFinalStage; k >= 1; --k)
    if (stage_file_in(dir, k)) return k;
  return 0;
}

nlohmann::json compare_stages(const SdgRun& sdg, const std::string& dir) {
  nlohmann::json out = nlohmann::json::array();
  bool earlier = false;
  std::set<Edge> differing;  // of the stage compared last
  auto add = [&](nlohmann::json entry) {
    entry["after_earlier_difference"] = earlier;
    earlier = earlier || entry["verdict"] != "identical";
    out.push_back(std::move(entry));
  };
  for (int k = 1; k <= sdg.upto; ++k)
    if (const auto file = stage_file_in(dir, k)) add(compare_stage(sdg, k, dir, *file, differing));
  if (sdg.upto == kFinalStage)
    if (const auto file = mesh_file_in(dir)) add(compare_mesh(sdg, dir, *file));
  return out;
}

}  // namespace sdg::cli
