#include "sdg/rules/new_edge_rules.hpp"

namespace sdg {

std::vector<BuiltinRule<EdgeCandidate>> rules01_02(const RuleContext& context, const Rule01& rule01,
                                                   const EdgeBoxTree* overlay_index, const Rule02& rule02,
                                                   const PointKdTree* points_index) {
  const auto& points = context.points.points;
  return {
      {"rule01",
       [&context, &points, &rule01, overlay_index](const EdgeCandidate& c) {
         Verdict v = rule01_overlaying_edges(context, c.graph, c.edge, rule01, overlay_index);
         if (v.accepted && c.partner) {
           const EdgeKey& e = c.edge;
           const EdgeKey& f = *c.partner;
           if (edges_overlay(points[f.first], points[f.second], points[e.first], points[e.second], rule01))
             return Verdict::rejected_by_edge(f.first, f.second);
         }
         return v;
       }},
      {"rule02",
       [&context, &rule02, points_index](const EdgeCandidate& c) {
         return rule02_in_reading(context, c.graph, c.edge, rule02, points_index);
       }},
  };
}

void decide_new_edge(const StepRules<EdgeCandidate>& rules, const EdgeCandidate& candidate, Decision& d) {
  auto [failed, verdict] = first_failure(rules, candidate);
  d.accepted = verdict.accepted;
  if (!failed) return;
  d.rule = failed->name;
  d.witness_kind = std::move(verdict.witness_kind);
  d.witness = std::move(verdict.witness);
}

}  // namespace sdg
