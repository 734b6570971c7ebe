// What every step reads: what its rules read (core/rule_context.hpp), the rule
// set of the run (which rules are enabled, user-defined rules;
// rules/rule_set.hpp), how many threads may evaluate candidates, and the
// readings (core/readings.hpp).
#pragma once

#include "sdg/core/readings.hpp"
#include "sdg/core/rule_context.hpp"
#include "sdg/rules/rule_set.hpp"

#include <memory>
#include <utility>

namespace sdg {

class PointKdTree;

struct Context : RuleContext {
  Context(const PointSet& points, const Params& params, bool brute = false, RuleSet rules = {},
          unsigned threads = 1, ReadingSet readings = {}, bool rescale = true);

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

  // The kd-tree of the points (spatial/point_kd_tree.hpp), null in the brute
  // form: built at the first call (from any thread) from the points'
  // enclosures, and shared by every step and every copy of this context.
  const PointKdTree* point_index() const;

 private:
  struct SharedPointIndex;
  std::shared_ptr<SharedPointIndex> point_index_;
};

}  // namespace sdg
