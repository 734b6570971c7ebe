#include "sdg/rules/rule08_object.hpp"

#include <algorithm>

namespace sdg {

Verdict rule08_object(const Rule08& rule, const EdgeKey& e) {
  const std::size_t oa = rule.object[e.first], ob = rule.object[e.second];
  if (oa != ob) return Verdict::rejected_by(WitnessKind::kObjects, {std::min(oa, ob), std::max(oa, ob)});
  for (const auto& pair : rule.features->connected_rings(e.first, e.second))
    if (std::binary_search(rule.separated_rings.begin(), rule.separated_rings.end(), pair))
      return rejected_by_rings(*rule.features, pair);
  return Verdict::accept();
}

}  // namespace sdg
