#include "cli/scenario_scene.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/io/input_error.hpp"
#include "sdg/io/raw_mesh.hpp"
#include "sdg/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

namespace sdg::cli {
namespace {

using Json = nlohmann::json;

std::vector<Point3> read_points(const Json& list, const std::string& path) {
  std::vector<Point3> out;
  for (const Json& text : list) {
    std::istringstream in(text.get<std::string>());
    std::string x, y, z;
    in >> x >> y >> z;
    const auto px = parse_decimal(x), py = parse_decimal(y), pz = parse_decimal(z);
    if (!px || !py || !pz) throw InputError(path + ": bad point '" + text.get<std::string>() + "'");
    out.push_back({*px, *py, *pz});
  }
  return out;
}

std::vector<SceneEdge> edges_of(const Json& list, int step, unsigned features, std::size_t n, const std::string& path) {
  std::vector<SceneEdge> out;
  for (const Json& e : list) {
    const std::size_t a = e.at(0).get<std::size_t>(), b = e.at(1).get<std::size_t>();
    if (a >= n || b >= n || a == b) throw InputError(path + ": bad edge");
    out.push_back({std::min(a, b), std::max(a, b), step, features});
  }
  return out;
}

// The consecutive edges of a vertex list (closing it when `closed`).
Json chain_edges(const Json& vertices, bool closed) {
  Json out = Json::array();
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) out.push_back({vertices[i], vertices[(i + 1) % n]});
  return out;
}

void merge(std::vector<SceneEdge>& edges, const std::vector<SceneEdge>& more) {
  for (const SceneEdge& m : more) {
    auto it = std::find_if(edges.begin(), edges.end(), [&](const SceneEdge& e) { return e.a == m.a && e.b == m.b; });
    if (it == edges.end()) edges.push_back(m);
    else it->features |= m.features, it->step = std::max(it->step, m.step);
  }
  std::sort(edges.begin(), edges.end(), [](const SceneEdge& x, const SceneEdge& y) {
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
}

// A witness as written: a bare index list or {"kind": K, "indices": [...]}.
std::vector<std::size_t> witness_ids(const Json& w) {
  return (w.is_object() ? w.at("indices") : w).get<std::vector<std::size_t>>();
}

std::vector<std::array<std::size_t, 3>> faces_of(const Json& list, std::size_t n, const std::string& path) {
  std::vector<std::array<std::size_t, 3>> out;
  for (const Json& f : list) {
    const std::array<std::size_t, 3> t{f.at(0).get<std::size_t>(), f.at(1).get<std::size_t>(), f.at(2).get<std::size_t>()};
    if (t[0] >= n || t[1] >= n || t[2] >= n) throw InputError(path + ": bad face");
    out.push_back(t);
  }
  return out;
}

// The rule or definition a kind names, for captions: "Rule 9", "Definition 4".
std::string kind_name(const std::string& kind) {
  const std::string number = std::to_string(std::stoi(kind.substr(kind.find_first_of("0123456789"))));
  return (kind.compare(0, 3, "def") == 0 ? "Definition " : kind.compare(0, 4, "rule") == 0 ? "Rule " : "Step ") + number;
}

bool is_one_of(const std::string& kind, std::initializer_list<const char*> kinds) {
  return std::any_of(kinds.begin(), kinds.end(), [&](const char* k) { return kind == k; });
}

}  // namespace

bool is_scenario_file(const std::string& path) {
  if (path.size() < 5 || path.compare(path.size() - 5, 5, ".json") != 0) return false;
  try {
    const Json j = Json::parse(read_file_bytes(path));
    return j.is_object() && j.contains("kind") && j.contains("points");
  } catch (const std::exception&) {
    return false;
  }
}

ScenarioPicture scenario_picture(const std::string& path) {
  ScenarioPicture out;
  try {
    const Json j = Json::parse(read_file_bytes(path));
    const std::string kind = j.at("kind").get<std::string>();
    const std::vector<Point3> exact = read_points(j.at("points"), path);
    for (const Point3& p : exact) out.scene.points.push_back({p.x.get_d(), p.y.get_d(), p.z.get_d()});
    const std::size_t n = exact.size();
    std::vector<SceneEdge> graph;
    const bool edge_pair = is_one_of(kind, {"rule07", "def3", "def4"});
    if (j.contains("graph")) {
      graph = edges_of(j["graph"], 1, 0, n, path);
    } else if (edge_pair) {  // the two edges of the candidate [a, b, c, d]
      const Json c = j.at("candidate");
      graph = edges_of(Json::array({{c.at(0), c.at(1)}, {c.at(2), c.at(3)}}), 1, 0, n, path);
    } else if (kind == "step2" || kind == "pipeline") {  // start from SDG(1), computed here
      const PointSet points = make_point_set(exact, path);
      Trace trace(false);
      const Params params;
      const Context context{points, params, false, RuleSet()};
      const PipelineResult result = run_pipeline(context, 1, trace);
      for (const auto& [a, b] : result.stages.back().edges())
        graph.push_back({std::min(points.input_index[a], points.input_index[b]),
                         std::max(points.input_index[a], points.input_index[b]), 1, 0});
    }
    const Json expect = j.value("expect", Json::object());
    PictureRequest& r = out.request;
    r.title = j.value("paper", kind);
    r.story.push_back(j.value("description", ""));
    r.occlude = false;
    r.labels = true;
    const std::vector<SceneEdge> given = graph;  // the earlier stages show only the given graph
    const std::string verdict = expect.value("verdict", "");
    if (expect.contains("witness")) {
      const Json& w = expect["witness"];
      const std::vector<std::size_t> ids = witness_ids(w);
      if (w.is_object() && is_one_of(w.value("kind", ""), {"objects", "rings"}))  // points, not one polygon
        for (std::size_t id : ids) r.highlights.push_back({{id}, Highlight::Role::kWitness});
      else
        r.highlights.push_back({ids, Highlight::Role::kWitness});
      r.witness_label = "expected witness";
    }
    if (is_one_of(kind, {"rule01", "rule02", "rule03", "rule04", "rule05", "rule06", "rule08"})) {
      r.stage = is_one_of(kind, {"rule03", "rule04", "rule05"}) ? 3 : kind == "rule06" || kind == "rule08" ? 5 : 1;
      for (const Json& ring : j.value("rings", Json::array())) merge(graph, edges_of(chain_edges(ring, true), 1, kRing, n, path));
      for (const Json& p : j.value("paths", Json::array())) merge(graph, edges_of(chain_edges(p, false), 1, kPath, n, path));
      const Json c = j.at("candidate");
      r.highlights.push_back({{c.at(0).get<std::size_t>(), c.at(1).get<std::size_t>()}, Highlight::Role::kCandidate});
      r.highlight_label = "candidate edge (expected " + verdict + ")";
      r.caption = kind_name(kind) + " on the candidate edge: " + verdict;
    } else if (edge_pair) {
      r.stage = 1;
      for (const SceneEdge& e : graph) r.highlights.push_back({{e.a, e.b}, Highlight::Role::kCandidate});
      r.highlight_label = "the edges ab, cd";
      r.caption = kind_name(kind) + (kind == "def4"   ? ", ab and cd almost parallel: "
                                     : kind == "def3" ? ", ab and cd almost perpendicular: "
                                                      : ", cd in the search space of ab: ") +
                  verdict;
    } else if (is_one_of(kind, {"rule09", "rule10", "rule11", "rule12", "rule13", "rule14", "def5"})) {
      r.stage = 7;  // the given faces, SDG(6) = the given graph, the candidate triangle p a b
      out.scene.faces = faces_of(j.value("faces", Json::array()), n, path);
      out.scene.has_mesh = !out.scene.faces.empty();
      r.highlights.push_back({j.at("candidate").get<std::vector<std::size_t>>(), Highlight::Role::kCandidate});
      r.highlight_label = "candidate triangle (expected " + verdict + ")";
      r.caption = kind_name(kind) + " on the candidate triangle: " + verdict;
    } else if (kind == "def1" || kind == "def2") {
      r.stage = 3;
      const Json c = j.at("candidate");
      const Json walk = chain_edges(c, kind == "def1");
      for (const Json& e : walk)
        r.highlights.push_back({{e.at(0).get<std::size_t>(), e.at(1).get<std::size_t>()}, Highlight::Role::kCandidate});
      r.highlight_label = kind == "def1" ? "the cycle" : "the path";
      r.caption = kind_name(kind) + (kind == "def1" ? ", a ring: " : ", a path: ") + verdict;
    } else if (kind == "step1") {
      r.stage = 1;
      graph = edges_of(expect.value("edges", Json::array()), 1, 0, n, path);
      r.caption = "Step 1: the expected EMST";
    } else if (kind == "step4") {
      r.stage = 4;
      const std::vector<SceneEdge> deleted = edges_of(expect.value("deleted", Json::array()), 1, 0, n, path);
      graph.erase(std::remove_if(graph.begin(), graph.end(),
                                 [&](const SceneEdge& e) {
                                   return std::any_of(deleted.begin(), deleted.end(),
                                                      [&](const SceneEdge& d) { return d.a == e.a && d.b == e.b; });
                                 }),
                  graph.end());
      r.caption = deleted.empty() ? "Step 4: no edge expected to be deleted" : "Step 4: the expected deletions";
    } else if (kind == "step5") {
      r.stage = 5;
      merge(graph, edges_of(expect.value("added", Json::array()), 5, 0, n, path));
      r.caption = expect.value("added", Json::array()).empty() ? "Step 5: no edge expected"
                                                               : "Step 5: the expected path connections";
    } else if (kind == "step7") {
      r.stage = 7;
      out.scene.faces = faces_of(expect.value("faces", Json::array()), n, path);
      out.scene.has_mesh = !out.scene.faces.empty();
      r.caption = "Step 7: the expected triangles";
    } else if (kind == "step2") {
      r.stage = 2;
      merge(graph, edges_of(expect.value("added", Json::array()), 2, 0, n, path));
      r.caption = "Step 2: the expected new edges in blue";
    } else if (kind == "step3") {
      r.stage = 3;
      for (const Json& ring : expect.value("rings", Json::array())) merge(graph, edges_of(chain_edges(ring, true), 1, kRing, n, path));
      for (const Json& p : expect.value("paths", Json::array())) merge(graph, edges_of(chain_edges(p, false), 1, kPath, n, path));
      for (const Json& p : expect.value("closed_paths", Json::array()))
        merge(graph, edges_of(chain_edges(p, true), 1, kPath, n, path));
      r.caption = "Step 3: the expected rings and paths";
    } else if (kind == "step6") {
      r.stage = 6;
      merge(graph, edges_of(expect.value("added", Json::array()), 6, 0, n, path));
      r.caption = expect.value("added", Json::array()).empty() ? "Step 6: no edge expected"
                                                               : "Step 6: the expected quadrilateral edges";
    } else if (kind == "pipeline") {  // the whole run: the points, SDG(1) and the expected counts
      r.stage = 1;
      r.caption = "the whole run (" + j.value("profile", std::string("legacy")) + "): expected " +
                  std::to_string(expect.value("boundary_loops", 0)) + " boundary loop(s)";
      if (expect.contains("points_in_no_face"))
        r.caption += ", " + std::to_string(expect["points_in_no_face"].get<int>()) + " point(s) in no face";
    } else {
      throw InputError(path + ": unknown scenario kind '" + kind + "'");
    }
    for (const Json& d : expect.value("decisions", Json::array()))  // a step's expected refusals
      if (d.value("verdict", "") == "rejected") {
        r.highlights.push_back({d.at("candidate").get<std::vector<std::size_t>>(), Highlight::Role::kCandidate});
        if (d.contains("witness")) r.highlights.push_back({witness_ids(d["witness"]), Highlight::Role::kWitness});
        r.story.push_back("expected: " + d.at("candidate").dump() + " refused by " + d.value("rule", "?"));
        r.highlight_label = "refused candidate";
        r.witness_label = "expected witness";
      }
    std::sort(graph.begin(), graph.end(), [](const SceneEdge& x, const SceneEdge& y) {
      return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
    // The last stage drawn before the mesh holds the graph; the earlier ones
    // only the given graph (so that nothing shows as deleted but Step 4's deletions).
    const int last = std::min(r.stage, 6);
    std::vector<SceneEdge> earlier = given;
    std::sort(earlier.begin(), earlier.end(), [](const SceneEdge& x, const SceneEdge& y) {
      return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
    out.scene.stages.assign(std::size_t(last), earlier);
    out.scene.stages[std::size_t(last - 1)] = graph;
  } catch (const nlohmann::json::exception& x) {
    throw InputError(path + ": not a scenario fixture (" + x.what() + ")");
  }
  return out;
}

}  // namespace sdg::cli
