#include "sdg/rules/rule08_object.hpp"

#include <algorithm>

namespace sdg {

Verdict rule08_object(const Rule08& rule, const EdgeKey& e) {
  const std::size_t oa = rule.object[e.first], ob = rule.object[e.second];
  if (oa != ob) return {false, "objects", {std::min(oa, ob), std::max(oa, ob)}};
  for (const auto& pair : rule.features->connected_rings(e.first, e.second))
    if (std::binary_search(rule.separated_rings.begin(), rule.separated_rings.end(), pair)) {
      const auto& rings = rule.features->features().rings;
      Verdict v{false, "rings", rings[pair.first].vertices};
      v.witness.insert(v.witness.end(), rings[pair.second].vertices.begin(), rings[pair.second].vertices.end());
      return v;
    }
  return Verdict::accept();
}

}  // namespace sdg
