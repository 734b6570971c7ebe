// What every step reads: the canonical points, the parameters, and whether
// the rules run in their literal brute-force form (--brute) or indexed.
#pragma once

#include "sdg/io/point_set.hpp"
#include "sdg/params.hpp"

namespace sdg {

struct Context {
  const PointSet& points;
  const Params& params;
  bool brute = false;
};

}  // namespace sdg
