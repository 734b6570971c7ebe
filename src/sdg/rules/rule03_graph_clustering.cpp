#include "sdg/rules/rule03_graph_clustering.hpp"

#include "sdg/exact/length_predicates.hpp"
#include "sdg/rules/rule_set.hpp"
#include "sdg/spatial/box.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

namespace sdg {

Rule03::Rule03(const Params& params) : factor(params.clustering_factormax) {}

Adjacency::Adjacency(const Sdg& graph) : offset(graph.vertex_count() + 1, 0) {
  for (std::size_t v = 0; v < graph.vertex_count(); ++v) {
    for (std::size_t w : graph.neighbours(v)) target.push_back(w);
    offset[v + 1] = target.size();
  }
}

std::vector<EdgeKey> clustering_neighbourhood(const std::vector<Point3>& points, const Sdg& graph, std::size_t p,
                                              const EdgeKey& ab, const PointKdTree* index,
                                              const Adjacency* adjacency) {
  const Point3& centre = points[p];
  const ClosedBall ball(centre, points[ab.first], points[ab.second]);
  // When p is an end of ab, the other end lies exactly on the sphere.
  const bool p_is_end = p == ab.first || p == ab.second;
  auto inside = [&](std::size_t q) {
    if (p_is_end && (q == ab.first || q == ab.second)) return true;
    return ball.contains(points[q]);
  };
  std::vector<EdgeKey> out;
  if (index == nullptr) {
    for (const EdgeKey& e : graph.edges())
      if (inside(e.first) || inside(e.second)) out.push_back(e);
    return out;  // edges() is sorted
  }
  std::vector<std::size_t> near;
  index->points_in_box(ball_box(centre, points[ab.first], points[ab.second], 1), near);
  for (std::size_t q : near) {
    if (!inside(q)) continue;
    if (adjacency == nullptr) {
      for (std::size_t w : graph.neighbours(q)) out.push_back(edge_key(q, w));
    } else {
      for (std::size_t i = adjacency->offset[q]; i < adjacency->offset[q + 1]; ++i)
        out.push_back(edge_key(q, adjacency->target[i]));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Comparison compare_with_average_length(const std::vector<Point3>& points, const EdgeKey& ab,
                                       const std::vector<EdgeKey>& nbhd, const Rational& factor) {
  return compare_scaled_length_sum(points, ab, Rational(static_cast<unsigned long>(nbhd.size())), nbhd, factor);
}

bool rule03_length_holds_at(const std::vector<Point3>& points, const Sdg& graph, std::size_t p, const EdgeKey& ab,
                            const Rule03& rule, const PointKdTree* index, const Adjacency* adjacency) {
  const std::vector<EdgeKey> nbhd = clustering_neighbourhood(points, graph, p, ab, index, adjacency);
  return compare_with_average_length(points, ab, nbhd, rule.factor) != CGAL::LARGER;
}

Verdict rule03_graph_clustering(const RuleContext& context, const Sdg& graph, const FeatureIndex& features,
                                const EdgeKey& ab, const Rule03& rule, const PointKdTree* index,
                                const Adjacency* adjacency) {
  const auto& points = context.points.points;
  const PointKdTree* used = context.brute ? nullptr : index;
  for (std::size_t p : {ab.first, ab.second}) {
    if (rule03_length_holds_at(points, graph, p, ab, rule, used, adjacency)) continue;
    if (!features.connected_rings(ab.first, ab.second).empty() || features.connects_ring_and_path(ab.first, ab.second))
      return Verdict::accept();  // condition 2
    return Verdict::rejected_by_point(p);
  }
  return Verdict::accept();
}

EdgeTest rule03_edge_form(const StepInputs& inputs) {
  if (!inputs.features) throw std::logic_error("Rule 3 needs the step's feature index");
  const RuleContext& context = inputs.context;
  const FeatureIndex* features = inputs.features;
  const PointKdTree* index = inputs.points_index;
  std::shared_ptr<const Adjacency> adjacency;
  if (!context.brute) adjacency = std::make_shared<const Adjacency>(inputs.graph);
  return [&context, features, index, adjacency, rule = Rule03(context.params)](const EdgeCandidate& c) {
    return rule03_graph_clustering(context, c.graph, *features, c.edge, rule, index, adjacency.get());
  };
}

}  // namespace sdg
