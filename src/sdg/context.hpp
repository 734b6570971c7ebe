// What every step reads: the canonical points, the parameters, whether the
// rules run in their literal brute-force form (--brute) or indexed, and the
// rule set (which rules are enabled, user-defined rules; rules/rule_set.hpp).
#pragma once

#include "sdg/io/point_set.hpp"
#include "sdg/params.hpp"
#include "sdg/rules/rule_set.hpp"

namespace sdg {

struct Context {
  const PointSet& points;
  const Params& params;
  bool brute = false;
  RuleSet rules = {};
};

}  // namespace sdg
