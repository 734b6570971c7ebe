#include "sdg/rules/new_edge_rules.hpp"

namespace sdg {

void decide_new_edge(const StepRules<EdgeCandidate>& rules, const EdgeCandidate& candidate, Decision& d) {
  auto [failed, verdict] = first_failure(rules, candidate);
  d.accepted = verdict.accepted;
  if (!failed) return;
  d.rule = failed->name;
  d.witness_kind = std::move(verdict.witness_kind);
  d.witness = std::move(verdict.witness);
}

}  // namespace sdg
