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
    if (j.contains("graph")) {
      graph = edges_of(j["graph"], 1, 0, n, path);
    } else {  // Step 2 scenarios without a graph start from SDG(1), computed here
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
    if (kind == "rule01" || kind == "rule02") {
      r.stage = 1;
      const Json c = j.at("candidate");
      r.highlights.push_back({{c.at(0).get<std::size_t>(), c.at(1).get<std::size_t>()}, Highlight::Role::kCandidate});
      const std::string verdict = expect.value("verdict", "");
      r.highlight_label = "candidate edge (expected " + verdict + ")";
      if (expect.contains("witness")) {
        r.highlights.push_back({expect["witness"].get<std::vector<std::size_t>>(), Highlight::Role::kWitness});
        r.witness_label = "expected witness";
      }
      r.caption = (kind == "rule01" ? "Rule 1 on the candidate edge: " : "Rule 2 on the candidate edge: ") + verdict;
    } else if (kind == "step2") {
      r.stage = 2;
      merge(graph, edges_of(expect.value("added", Json::array()), 2, 0, n, path));
      for (const Json& d : expect.value("decisions", Json::array()))
        if (d.value("verdict", "") == "rejected") {
          r.highlights.push_back({d.at("candidate").get<std::vector<std::size_t>>(), Highlight::Role::kCandidate});
          if (d.contains("witness"))
            r.highlights.push_back({d["witness"].get<std::vector<std::size_t>>(), Highlight::Role::kWitness});
          r.story.push_back("expected: " + d.at("candidate").dump() + " refused by " + d.value("rule", "?"));
        }
      r.highlight_label = "refused candidate";
      r.witness_label = "expected witness";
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
    std::sort(graph.begin(), graph.end(), [](const SceneEdge& x, const SceneEdge& y) {
      return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
    out.scene.stages.assign(std::size_t(r.stage), graph);
    // Earlier stages: only the given graph (so that nothing shows as deleted).
    for (int k = 0; k + 1 < r.stage; ++k) {
      std::vector<SceneEdge> given;
      for (const SceneEdge& e : graph)
        if (e.step == 1) given.push_back(e);
      out.scene.stages[std::size_t(k)] = given;
    }
  } catch (const nlohmann::json::exception& x) {
    throw InputError(path + ": not a scenario fixture (" + x.what() + ")");
  }
  return out;
}

}  // namespace sdg::cli
