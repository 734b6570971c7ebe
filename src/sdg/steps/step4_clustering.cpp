#include "sdg/steps/step4_clustering.hpp"

#include "sdg/graph/trace_numbers.hpp"
#include "sdg/rules/rule03_graph_clustering.hpp"
#include "sdg/rules/rule04_ring_clustering.hpp"
#include "sdg/rules/step_rules.hpp"
#include "sdg/steps/parallel.hpp"
#include "sdg/steps/step4_spike_objects.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace sdg {
namespace {

// The numbers of Rule 3, condition 1, at the witness end point p (trace only).
void add_rule03_values(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& ab, std::size_t p,
                       const Rule03& rule, const PointKdTree* index, Decision& d) {
  const std::vector<EdgeKey> nbhd = clustering_neighbourhood(points, graph, p, ab, index);
  double sum = 0;
  for (const EdgeKey& e : nbhd) sum += approx_length(points[e.first] - points[e.second]);
  const double average = nbhd.empty() ? 0 : sum / double(nbhd.size());
  d.values = {{"length", approx_length(points[ab.first] - points[ab.second])},
              {"nbhd_edges", double(nbhd.size())},
              {"nbhd_average_length", average},
              {"clustering_factormax", approx(rule.factor)},
              {"limit", approx(rule.factor) * average}};
}

// The numbers of Rule 4 for the rings r1, r2 (trace only).
void add_rule04_values(const std::vector<Point3>& points, const Ring& r1, const Ring& r2, const Params& params,
                       Decision& d) {
  const Vector3 v = r2.centroid - r1.centroid;
  auto line_angle = [&](const Vector3& n) {
    const double a = approx_angle_degrees(v, n);
    return std::min(a, 180.0 - a);
  };
  d.values = {{"angle_to_normal1", line_angle(r1.normal)},
              {"angle_to_normal2", line_angle(r2.normal)},
              {"almost_perpendicular_classifier_anglemin", approx(params.almost_perpendicular_classifier_anglemin)},
              {"centroid_distance", approx_length(v)},
              {"smallest_ring_distance", std::sqrt(approx(smallest_squared_ring_distance(points, r1, r2)))}};
}

// The end point of ab where only Rule 3's condition 1 fails (`witness`, the
// first end where it fails: a, then b), or nullopt when it fails at both.
std::optional<std::size_t> spike_end_of(const std::vector<Point3>& points, const Sdg& graph, const EdgeKey& ab,
                                        std::size_t witness, const Rule03& rule, const PointKdTree* index) {
  if (witness == ab.second) return witness;  // condition 1 held at a
  if (rule03_length_holds_at(points, graph, ab.second, ab, rule, index)) return witness;
  return std::nullopt;
}

}  // namespace

Sdg step4_clustering(const Context& context, Sdg graph, const Features& features, Clustering& clustering,
                     Trace& trace) {
  const auto& points = context.points.points;
  const FeatureIndex feature_index(features, graph.vertex_count());
  const Rule03 rule03(context.params);
  const Rule04 rule04(context.params);
  StepInputs inputs{4, context, context.rules, context.readings, graph};
  inputs.points_index = context.point_index();
  inputs.features = &feature_index;
  const StepRules<EdgeCandidate> rules = edge_rules_of_step(inputs);

  // Every rule sees SDG(3): the deletions come after all edges are decided.
  // So the edges are judged in parallel into one slot each and committed in edge order:
  // the output is the same for every thread count. User-defined rules are
  // judged on one thread (nothing says they may run concurrently).
  struct Judged {
    const StepRule<EdgeCandidate>* failed = nullptr;
    Verdict verdict = Verdict::accept();
  };
  const std::vector<EdgeKey> edges = graph.edges();
  std::vector<Judged> judged(edges.size());
  for_each_index(context.rules.edge_rules().empty() ? context.threads : 1, edges.size(), [&](std::size_t i) {
    auto [failed, verdict] = first_failure(rules, EdgeCandidate{4, graph, edges[i], std::nullopt});
    judged[i] = {failed, std::move(verdict)};
  });

  clustering.separated_rings.clear();
  const std::string rule03_name = trace_name("rule03", 4);
  const std::string rule04_name = trace_name("rule04", 4);
  const bool spikes = context.readings.is("step4_spike_objects", "on");
  std::vector<Step4Deletion> deleted;  // the spike end only judged under step4_spike_objects = on
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const EdgeKey& e = edges[i];
    const auto& [failed, verdict] = judged[i];
    Decision d;
    d.step = 4;
    d.candidate = {e.first, e.second};
    if (failed) d.rule = failed->name;
    // Rule 4 refuses exactly when it finds violating rings: the pair for the note.
    std::optional<std::pair<std::size_t, std::size_t>> rings;
    if (d.rule == rule04_name) rings = rule04_violating_rings(points, feature_index, e, rule04);
    if (d.rule == rule03_name) {
      d.note = "|ab| > clustering_factormax * average length of Nbhd(witness), and ab connects no ring with a ring or path";
    } else if (rings) {
      d.note = "rings " + std::to_string(rings->first) + " (" +
               std::to_string(features.rings[rings->first].vertices.size()) + " points) and " +
               std::to_string(rings->second) + " (" + std::to_string(features.rings[rings->second].vertices.size()) +
               " points): centroid connection almost perpendicular to both normals and longer than their distance";
      clustering.separated_rings.push_back(*rings);
      if (trace.enabled() && !verdict.accepted)
        add_rule04_values(points, features.rings[rings->first], features.rings[rings->second], context.params, d);
    }
    if (verdict.accepted) continue;  // only deletions are recorded per edge
    d.accepted = false;
    if (trace.enabled() && d.rule == rule03_name)
      add_rule03_values(points, graph, e, verdict.witness.front(), rule03, context.point_index(), d);
    d.witness_kind = verdict.witness_kind;
    d.witness = verdict.witness;
    const bool by_rule03 = d.rule == rule03_name;
    deleted.push_back({e, by_rule03,
                       spikes && by_rule03
                           ? spike_end_of(points, graph, e, verdict.witness.front(), rule03, context.point_index())
                           : std::nullopt});
    trace.record(std::move(d));
  }
  std::vector<bool> kept(deleted.size(), false);
  if (spikes) kept = spike_edges_kept(points, graph, deleted);
  std::size_t deleted_count = 0;
  for (std::size_t i = 0; i < deleted.size(); ++i) {
    if (!kept[i]) {
      graph.remove_edge(deleted[i].edge.first, deleted[i].edge.second);
      ++deleted_count;
      continue;
    }
    Decision d;
    d.step = 4;
    d.rule = "step4_spike_objects";
    d.candidate = {deleted[i].edge.first, deleted[i].edge.second};
    d.accepted = true;
    d.note = "kept (step4_spike_objects = on): the part Rule 3 would cut off lies within |ab| of the only end where "
             "Rule 3 fails, or has fewer than three points: a density spike, not a different object";
    trace.record(std::move(d));
  }
  std::sort(clustering.separated_rings.begin(), clustering.separated_rings.end());
  clustering.separated_rings.erase(std::unique(clustering.separated_rings.begin(), clustering.separated_rings.end()),
                                   clustering.separated_rings.end());

  clustering.objects = count_objects(graph);
  Decision summary;
  summary.step = 4;
  summary.rule = "objects";
  summary.accepted = true;
  summary.note = std::to_string(clustering.objects.objects()) + " objects: " +
                 std::to_string(clustering.objects.with_edges) + " components with edges, " +
                 std::to_string(clustering.objects.isolated_points) + " isolated points; " +
                 std::to_string(deleted_count) + " edges deleted";
  trace.record(std::move(summary));
  return graph;
}

}  // namespace sdg
