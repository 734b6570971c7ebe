#include "cli/explain_rule03.hpp"

#include "sdg/graph/features.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"

#include <cmath>
#include <cstdio>

namespace sdg::cli {
namespace {

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

double length(const std::vector<Point3>& p, const EdgeKey& e) {
  return std::sqrt(squared_distance(p[e.first], p[e.second]).get_d());
}

// Step 3's rings and paths as the trace recorded them (vertices only: all
// that the connection test reads).
Features features_of(const TraceIndex& index) {
  Features f;
  for (std::size_t i : index.rings()) f.rings.push_back({index.events()[i].candidate, {}, {}});
  for (std::size_t i : index.paths())
    f.paths.push_back({index.events()[i].candidate, index.events()[i].note == "a closed path"});
  return f;
}

}  // namespace

nlohmann::json rule03_story(const TraceIndex& index, const std::vector<Point3>& points, const Params& params,
                            const Edge& e) {
  if (!index.stage_edges(3).count(e) || e.second >= points.size()) return nullptr;
  Sdg graph(points.size());
  for (const Edge& f : index.stage_edges(3)) graph.add_edge(f.first, f.second, 3);
  const EdgeKey ab{e.first, e.second};
  const Rational& factor = params.clustering_factormax;
  nlohmann::json story = {{"ends", nlohmann::json::array()}};
  bool condition1 = true;
  std::size_t decisive = 0;  // the first end where condition 1 fails, else the end nearest to failing
  double worst_ratio = -1;
  for (std::size_t p : {e.first, e.second}) {
    const std::vector<EdgeKey> nbhd = clustering_neighbourhood(points, graph, p, ab, nullptr);
    double sum = 0;
    for (const EdgeKey& f : nbhd) sum += length(points, f);
    const double average = sum / double(nbhd.size()), ab_length = length(points, ab);
    const bool holds = compare_with_average_length(points, ab, nbhd, factor) != CGAL::LARGER;
    const double ratio = holds ? ab_length / (factor.get_d() * average) : 1e300;
    if (condition1 && ratio > worst_ratio) worst_ratio = ratio, decisive = story["ends"].size();
    condition1 = condition1 && holds;
    story["ends"].push_back({{"point", p},
                             {"length", ab_length},
                             {"nbhd_edges", nbhd.size()},
                             {"nbhd_average_length", average},
                             {"clustering_factormax", factor.get_d()},
                             {"limit", factor.get_d() * average},
                             {"condition1_holds", holds}});
  }
  const nlohmann::json& end = story["ends"][decisive];
  story["deciding"] = {{"quantity", "length"},
                       {"value", end["length"]},
                       {"at", {e.first, e.second}},
                       {"relation", end["condition1_holds"].get<bool>() ? "<=" : ">"},
                       {"threshold", "clustering_factormax"},
                       {"threshold_value", factor.get_d()},
                       {"unit", "length"},
                       {"reference", "nbhd_average_length at " + std::to_string(end["point"].get<std::size_t>())},
                       {"reference_value", end["nbhd_average_length"]},
                       {"limit", end["limit"]},
                       {"decides", true}};
  story["condition1_holds"] = condition1;
  story["condition2"] = nlohmann::json::array();
  if (!condition1) {
    const Features features = features_of(index);
    const FeatureIndex feature_index(features, points.size());
    for (const auto& [r1, r2] : feature_index.connected_rings(e.first, e.second))
      story["condition2"].push_back(
          {{"kind", "two rings"}, {"features", {features.rings[r1].vertices, features.rings[r2].vertices}}});
    if (feature_index.connects_ring_and_path(e.first, e.second))
      story["condition2"].push_back({{"kind", "a ring and a path"}, {"features", nlohmann::json::array()}});
  }
  const bool deleted = index.stage_edges(3).count(e) && !index.stage_edges(4).count(e);
  std::string verdict;
  if (condition1)
    verdict = "condition 1 holds at both end points";
  else if (!story["condition2"].empty())
    verdict = "condition 1 fails, but it connects " + story["condition2"][0]["kind"].get<std::string>() +
              " (condition 2)";
  else
    verdict = "condition 1 fails and it connects no two rings and no ring with a path";
  const TraceEvent* rule_set = index.events().empty() ? nullptr : &index.events()[0];
  if (rule_set && rule_set->rule == "rule_set" && rule_set->note.find("rule03") != std::string::npos)
    verdict = "Rule 3 was disabled in this run (" + rule_set->note + "); " + verdict;
  story["verdict"] = verdict;
  story["kept"] = !deleted;
  return story;
}

std::string rule03_text(const nlohmann::json& r) {
  std::string s = std::string("Rule 3 (Graph Clustering) recomputed on SDG(3): ") +
                  (r["kept"].get<bool>() ? "kept, " : "deleted, ") + r["verdict"].get<std::string>() + "\n";
  for (const auto& end : r["ends"])
    s += "  at " + std::to_string(end["point"].get<std::size_t>()) + ": |ab| = " + fmt(end["length"].get<double>()) +
         (end["condition1_holds"].get<bool>() ? " <= " : " > ") + fmt(end["clustering_factormax"].get<double>()) +
         " × " + fmt(end["nbhd_average_length"].get<double>()) + " = " + fmt(end["limit"].get<double>()) +
         " (clustering_factormax × the average length of the " +
         std::to_string(end["nbhd_edges"].get<std::size_t>()) + " edges of Nbhd(" +
         std::to_string(end["point"].get<std::size_t>()) + "))\n";
  for (const auto& c : r["condition2"]) {
    s += "  it connects " + c["kind"].get<std::string>();
    for (const auto& f : c["features"]) s += " [" + std::to_string(f.size()) + " points from " + std::to_string(f[0].get<std::size_t>()) + "]";
    s += "\n";
  }
  return s;
}

}  // namespace sdg::cli
