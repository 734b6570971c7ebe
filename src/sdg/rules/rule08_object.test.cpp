#include "sdg/rules/rule08_object.hpp"

#include <catch2/catch.hpp>

using namespace sdg;

TEST_CASE("Rule 8: no edge between objects or between rings separated in Step 4", "[rule08]") {
  Features f;
  f.rings.push_back({{0, 1, 2}, {0, 0, 1}, {0, 0, 0}});
  f.rings.push_back({{3, 4, 5}, {0, 0, 1}, {0, 0, 0}});
  f.rings.push_back({{6, 7, 8}, {0, 0, 1}, {0, 0, 0}});
  const FeatureIndex index(f, 10);
  Rule08 rule{{0, 0, 0, 0, 0, 0, 0, 0, 0, 9}, {{0, 1}}, &index};
  const Verdict objects = rule08_object(rule, {0, 9});
  CHECK_FALSE(objects.accepted);
  CHECK(objects.witness_kind == WitnessKind::kObjects);
  CHECK(objects.witness == std::vector<std::size_t>{0, 9});
  const Verdict rings = rule08_object(rule, {2, 4});
  CHECK_FALSE(rings.accepted);
  CHECK(rings.witness_kind == WitnessKind::kRings);
  CHECK(rings.witness == std::vector<std::size_t>{0, 1, 2, 3, 4, 5});
  CHECK(rule08_object(rule, {2, 6}).accepted);  // rings 0 and 2 were not separated
  CHECK(rule08_object(rule, {0, 1}).accepted);  // along a ring
}
