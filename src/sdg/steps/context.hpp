// What every step reads: what its rules read (core/rule_context.hpp), the rule
// set of the run (which rules are enabled, user-defined rules;
// rules/rule_set.hpp), how many threads may evaluate candidates, and the
// readings (core/readings.hpp).
#pragma once

#include "sdg/core/readings.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

#include <utility>

namespace sdg {

struct Context : RuleContext {
  Context(const PointSet& points, const Params& params, bool brute = false, RuleSet rules = {},
          unsigned threads = 1, ReadingSet readings = {}, bool rescale = true)
      : RuleContext{points, params, brute},
        rules(std::move(rules)),
        threads(threads),
        readings(std::move(readings)),
        rescale(rescale) {}

  RuleSet rules;
  // Worker threads for the parallel candidate evaluations (steps/parallel.hpp);
  // the output is the same for every value.
  unsigned threads;
  // The reading of every ambiguous sentence (docs/spec/readings.md).
  ReadingSet readings;
  // Whether run_pipeline may compute on the points scaled by a power of two
  // (io/point_extent.hpp) when their coordinates are huge or tiny; the
  // results are the same either way (canonical indices), only faster.
  bool rescale;
};

}  // namespace sdg
