#include "sdg/rules/rule08_object.hpp"

#include "sdg/graph/clustering.hpp"
#include "sdg/rules/rule_set.hpp"

#include <algorithm>
#include <stdexcept>

namespace sdg {

Verdict rule08_object(const Rule08& rule, const EdgeKey& e) {
  const std::size_t oa = rule.object[e.first], ob = rule.object[e.second];
  if (oa != ob) return Verdict::rejected_by(WitnessKind::kObjects, {std::min(oa, ob), std::max(oa, ob)});
  for (const auto& pair : rule.features->connected_rings(e.first, e.second))
    if (std::binary_search(rule.separated_rings.begin(), rule.separated_rings.end(), pair))
      return rejected_by_rings(*rule.features, pair);
  return Verdict::accept();
}

EdgeTest rule08_edge_form(const StepInputs& inputs) {
  if (!inputs.features || !inputs.separated_rings)
    throw std::logic_error("Rule 8 needs the step's feature index and Step 4's separated rings");
  return [rule = Rule08{component_labels(inputs.graph), *inputs.separated_rings, inputs.features}](
             const EdgeCandidate& c) { return rule08_object(rule, c.edge); };
}

}  // namespace sdg
