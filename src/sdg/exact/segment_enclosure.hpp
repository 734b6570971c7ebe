// Certified enclosures of a segment ab, computed once from enclosures of its
// end points (no exact subtraction): its direction b − a and the sum a + b
// (twice its midpoint). Filters over many pairs of segments (Step 6's
// Definition 4 and Rule 7) decide on them and leave the rest to the exact
// predicates (docs/spec/exact.md, "Filters").
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <optional>

namespace sdg {

class SegmentEnclosure {
 public:
  SegmentEnclosure(const Point3& a, const Point3& b);

  const Box& direction() const { return direction_; }  // encloses b − a
  const Box& sum() const { return sum_; }              // encloses a + b

 private:
  Box direction_, sum_;
};

// Is low <= angle(u, v) <= high, for u = b − a of e and v = d − c of f? true
// or false when the enclosures decide it (both vectors certainly non-zero),
// nullopt otherwise (then the exact predicates decide). Precondition: low <= high.
std::optional<bool> direction_angle_in_band(const SegmentEnclosure& e, const SegmentEnclosure& f,
                                            const AngleThreshold& low, const AngleThreshold& high);

// The same for u = (c + d) − (a + b) (twice the offset from e's midpoint to
// f's) and v = b − a, e = ab, f = cd.
std::optional<bool> midpoint_offset_angle_in_band(const SegmentEnclosure& e, const SegmentEnclosure& f,
                                                  const AngleThreshold& low, const AngleThreshold& high);

}  // namespace sdg
