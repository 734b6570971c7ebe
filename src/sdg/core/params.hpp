// Every parameter of the paper, under the paper's name, with its unit and
// default. Angles are exact rational degrees, factors exact rationals.
// Values the paper gives are marked "paper"; the five it does not give are
// "calibrated": chosen by the sweep over the generated examples
// (tools/calibrate/sweep.sh, table and reasoning in docs/spec/parameters.md).
#pragma once

#include "sdg/exact/rational.hpp"

#include <vector>

namespace sdg {

struct Params {
  // Step 2
  Rational leaf_srch_len_factmax{2};              // calibrated
  Rational leaf_search_cone_angle{90};            // paper: "search angle of 90 degrees"; the FULL opening (half-angle 45°), docs/spec/step2.md
  // Rules 1, 2
  Rational edge_overlay_anglemin{25};             // paper
  Rational thin_triangle_anglemin{10};            // paper
  // Step 3: Definitions 1, 2
  Rational ring_classifier_anglemin{135};         // paper
  Rational ring_classifier_percentagemax{20};     // calibrated
  Rational path_classifier_anglemin{170};         // paper
  // Step 4: Rules 3, 4, Definition 3
  Rational clustering_factormax{3};               // calibrated
  Rational almost_perpendicular_classifier_anglemin{60};  // paper
  // Step 5: Rule 5
  Rational path_conn_factormax{2};                // calibrated
  // Step 6: Definition 4, Rules 6, 7
  Rational almost_parallel_classifier_anglemax{30};       // paper
  Rational quadri_edge_anglemin{20};              // calibrated
  Rational search_space_anglemin{45};             // paper
  // Step 7: Rules 11, 12, 13
  Rational overlay_anglemin{45};                  // paper
  Rational facepair_anglemin{60};                 // paper
  Rational edgepair_anglemax{120};                // paper
};

struct ParamDescriptor {
  const char* name;
  const char* unit;          // "deg", "factor" or "percent"
  const char* source;        // "paper" or "calibrated"
  const char* used_by;       // the Step/Rule/Definition that reads it
  Rational minimum, maximum; // inclusive range of valid values
  bool minimum_exclusive;    // true: value must be > minimum
  Rational Params::*member;
};

const std::vector<ParamDescriptor>& param_descriptors();

}  // namespace sdg
