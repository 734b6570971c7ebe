// What every step reads: the canonical points, the parameters, whether the
// rules run in their literal brute-force form (--brute) or indexed, and how
// many threads may evaluate candidates.
#pragma once

#include "sdg/io/point_set.hpp"
#include "sdg/params.hpp"

namespace sdg {

struct Context {
  const PointSet& points;
  const Params& params;
  bool brute = false;
  // Worker threads for the parallel candidate evaluations (sdg/parallel.hpp);
  // the output is the same for every value.
  unsigned threads = 1;
};

}  // namespace sdg
