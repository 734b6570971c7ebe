// What every rule reads (docs/architecture.md, "How a candidate flows"): the
// canonical points, the parameters under the paper's names, and whether the
// rules run in their literal brute-force form (--brute) or through their
// indices (same answers). A rule is constructed from it; whatever a rule may
// consult about the run belongs here, so that every rule sees it at once.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/core/point_set.hpp"

#include <memory>

namespace sdg {

class EnclosedPoints;

struct RuleContext {
  RuleContext(const PointSet& points, const Params& params, bool brute = false);

  const PointSet& points;
  const Params& params;
  bool brute = false;

  // The points beside their enclosures (exact/enclosed_points.hpp): built at
  // the first call (from any thread) and shared by the copies of this context.
  const EnclosedPoints& enclosed() const;

 private:
  struct Enclosures;
  std::shared_ptr<Enclosures> enclosures_;
};

}  // namespace sdg
