#include "sdg/rules/new_edge_rules.hpp"

namespace sdg {

void decide_rules01_02(const Context& context, const Sdg& graph, const EdgeKey& candidate, const Rule01& rule01,
                       const SegmentGrid* overlay_index, const Rule02& rule02, const PointKdTree* points_index,
                       Decision& d) {
  Verdict verdict = rule01_overlaying_edges(context, graph, candidate, rule01, overlay_index);
  d.rule = "rule01_overlaying_edges";
  if (verdict.accepted) {
    verdict = rule02_thin_triangle(context, candidate, rule02, points_index);
    d.rule = "rule02_thin_triangle";
  }
  d.accepted = verdict.accepted;
  d.witness_kind = verdict.witness_kind;
  d.witness = verdict.witness;
}

}  // namespace sdg
