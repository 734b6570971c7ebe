// What every step reads: the canonical points, the parameters, whether the
// rules run in their literal brute-force form (--brute) or indexed, the rule
// set (which rules are enabled, user-defined rules; rules/rule_set.hpp), the
// readings (readings.hpp), and
// how many threads may evaluate candidates.
#pragma once

#include "sdg/io/point_set.hpp"
#include "sdg/params.hpp"
#include "sdg/readings.hpp"
#include "sdg/rules/rule_set.hpp"

namespace sdg {

struct Context {
  const PointSet& points;
  const Params& params;
  bool brute = false;
  RuleSet rules = {};
  // Worker threads for the parallel candidate evaluations (sdg/parallel.hpp);
  // the output is the same for every value.
  unsigned threads = 1;
  // The reading of every ambiguous sentence (readings.hpp, docs/spec/readings.md).
  ReadingSet readings = {};
  // Whether run_pipeline may compute on the points scaled by a power of two
  // (io/point_extent.hpp) when their coordinates are huge or tiny; the
  // results are the same either way (canonical indices), only faster.
  bool rescale = true;
};

}  // namespace sdg
