// On which side of a line a point lies, seen along the line (Rule 2's
// "every triangle on b's side is thin", docs/spec/rule02.md): for the line
// through a and p and a point b off it, x lies strictly on b's side when
// (x − a)·w > 0, w = (b − a) − t·(p − a), t = (b − a)·(p − a) / |p − a|², the
// direction from the line towards b orthogonal to it. Decided exactly; the
// sign is filtered first on enclosures of the points (docs/spec/exact.md,
// "Filters"): times |p − a|² > 0 it is the sign of
// (x − a)·(b − a)·|p − a|² − ((b − a)·(p − a))·((x − a)·(p − a)).
#pragma once

#include "sdg/exact/box.hpp"
#include "sdg/exact/rational.hpp"

#include <optional>

namespace sdg {

class SideOfLine {
 public:
  // Precondition: a != p. The points must outlive it.
  SideOfLine(const Point3& a, const Point3& p, const Point3& b);
  // (x − a)·w > 0, exactly (w is computed once, when first needed).
  bool on_b_side(const Point3& x) const;

 private:
  const Point3& a_;
  const Point3& p_;
  const Point3& b_;
  Box ia_, ip_, ib_;  // enclosures of a, p and b
  mutable std::optional<Vector3> w_;
};

}  // namespace sdg
