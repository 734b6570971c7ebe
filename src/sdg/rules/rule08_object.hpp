// Rule 8 (Object Rule), Mencl & Müller: "An edge is invalid if it connects
// two rings or objects which had been already disconnected in Step 5."
//
// Reading (docs/spec/rule08.md): the text's motivation ("to avoid connecting
// areas which had been already disconnected in the fourth step") shows that
// the disconnection is Step 4's; Step 5 only adds edges. So:
//  - objects: two points belong to different objects when they lie in
//    different connected components of SDG(5). SDG(3) is connected (it
//    contains the EMST), so two components of SDG(5) are parts that Step 4
//    separated and Step 5 did not join again (a Step 5 connection between
//    two parts of SDG(4) deliberately joins them into one object);
//  - rings: the pairs of rings whose connecting edge Rule 4 deleted
//    (Clustering::separated_rings); an edge that connects such a pair
//    (feature_connection.hpp) is invalid even inside one object.
// Step 6 adds edges only inside components, so the labels do not change
// during Step 6.
#pragma once

#include "sdg/core/verdict.hpp"
#include "sdg/graph/sdg.hpp"
#include "sdg/rules/feature_connection.hpp"
#include "sdg/rules/rule_inputs.hpp"

#include <utility>
#include <vector>

namespace sdg {

struct Rule08 {
  std::vector<std::size_t> object;                                   // component label of each vertex
  std::vector<std::pair<std::size_t, std::size_t>> separated_rings;  // sorted (smaller, larger)
  const FeatureIndex* features;                                      // rings of Step 3
};

// Accepted, or rejected with witness_kind "objects" and the two component
// labels (the smallest point of each object), or "rings" and the two rings'
// vertices.
Verdict rule08_object(const Rule08& rule, const EdgeKey& e);

// The rule as Step 6 applies it to a new side (registry.cpp): the objects are
// the components of the graph as Step 6 begins, the rings those of the
// feature index, the separated pairs those of Step 4.
EdgeTest rule08_edge_form(const StepInputs& inputs);

}  // namespace sdg
