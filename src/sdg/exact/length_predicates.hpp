// Exact predicates on distances and sums of lengths (Rule 3's neighbourhood
// and average length, Rule 5's length condition, Rule 11's longest edge;
// docs/spec/rule03.md, docs/spec/exact.md "Filters").
// Each decides first on certified enclosures computed from the points (no
// exact subtraction) and exactly only when they do not separate.
#pragma once

#include "sdg/exact/angle_predicates.hpp"
#include "sdg/exact/rational.hpp"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace sdg {

// The closed ball around `centre` of radius |ab|. The points must outlive it.
class ClosedBall {
 public:
  ClosedBall(const Point3& centre, const Point3& a, const Point3& b);
  // dist(q, centre)² <= |ab|², exactly (the exact |ab|² is computed once, when
  // first needed).
  bool contains(const Point3& q) const;

 private:
  const Point3& centre_;
  const Point3& a_;
  const Point3& b_;
  double radius_squared_lo_, radius_squared_hi_;  // a certified enclosure of |ab|²
  mutable std::optional<Rational> radius_squared_;
};

// |uv| > |xy|, exactly.
bool longer(const Point3& u, const Point3& v, const Point3& x, const Point3& y);
// The same for points[u], points[v], points[x], points[y], filtered on their stored enclosures.
bool longer(const EnclosedPoints& points, std::size_t u, std::size_t v, std::size_t x, std::size_t y);

// |ab| <= factor · max(|cd|, |ef|), exactly (compared squared). Precondition: factor >= 0.
bool within_scaled_longer(const Point3& a, const Point3& b, const Rational& factor, const Point3& c, const Point3& d,
                          const Point3& e, const Point3& f);

// k·|ab| compared with factor·Σ|cd| over the segments (c, d), the segments
// and ab given as pairs of indices into points. Sums of square roots,
// decided exactly (equality included). Preconditions: k >= 0, factor >= 0.
Comparison compare_scaled_length_sum(const std::vector<Point3>& points, const std::pair<std::size_t, std::size_t>& ab,
                                     const Rational& k,
                                     const std::vector<std::pair<std::size_t, std::size_t>>& segments,
                                     const Rational& factor);

}  // namespace sdg
