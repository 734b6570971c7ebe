// Rule 7 (Search Space Rule), Mencl & Müller: "An edge e1 is in the search
// space of e iff the connecting vector v of their mid points has the
// following property: arc(v, e) >= search_space_anglemin (e.g. 45 degrees),
// where arc(v, e) denotes the smallest angle between v and e."
//
// Reading (docs/spec/rule07.md): the comparison symbol is lost in the text
// dump; Figure 8 (e1 beside e, not ahead of it) reads it as ">=". e is a
// line, so the smallest angle between v and e is min(α, 180° − α) with
// α = angle(v, b − a); the rule holds when 45° <= α <= 135°. v is computed
// exactly as (a1 + b1) − (a + b), twice the midpoint connection (same angle).
// Equal midpoints (v = 0): no direction, not in the search space.
#pragma once

#include "sdg/core/params.hpp"
#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/segment_enclosure.hpp"
#include "sdg/graph/sdg.hpp"

#include <optional>
#include <vector>

namespace sdg {

struct Rule07 {
  explicit Rule07(const Params& params);
  AngleThreshold angle_min;       // search_space_anglemin
  AngleThreshold angle_min_supp;  // 180° − search_space_anglemin
};

// True when e1 lies in the search space of e.
bool in_search_space(const std::vector<Point3>& points, const EdgeKey& e, const EdgeKey& e1, const Rule07& rule);

// The same decision for e = ab and e1 = a1b1 taken on their enclosures
// (v = (a1 + b1) − (a + b), along = b − a) when the filter decides it (v and
// along certainly non-zero, each needed comparison decided); nullopt
// otherwise (then in_search_space decides).
std::optional<bool> in_search_space_filtered(const SegmentEnclosure& e, const SegmentEnclosure& e1,
                                             const Rule07& rule);

}  // namespace sdg
