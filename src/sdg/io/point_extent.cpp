#include "sdg/io/point_extent.hpp"

#include <algorithm>

namespace sdg {
namespace {

// floor(log2 |q|) within one, for q != 0.
long binary_exponent(const Rational& q) {
  return long(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - long(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

// The exponent of the prime p in q != 0 (negative for a denominator factor).
long valuation(const Rational& q, unsigned long p) {
  mpz_class rest, prime(p);
  const long up = long(mpz_remove(rest.get_mpz_t(), q.get_num_mpz_t(), prime.get_mpz_t()));
  return up - long(mpz_remove(rest.get_mpz_t(), q.get_den_mpz_t(), prime.get_mpz_t()));
}

Rational power(unsigned long base, long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), base, static_cast<unsigned long>(e < 0 ? -e : e));
  return e < 0 ? Rational(mpz_class(1), p) : Rational(p);
}

// The largest binary exponent over the nonzero coordinates times `factor`, or nothing.
template <class F>
void for_each_nonzero(const std::vector<Point3>& points, F f) {
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z})
      if (sgn(*c) != 0) f(*c);
}

bool in_kept_range(const std::vector<Point3>& points, const Rational& factor, long* largest_out) {
  bool any = false;
  long largest = 0;
  for_each_nonzero(points, [&](const Rational& c) {
    const long e = binary_exponent(c * factor);
    largest = any ? std::max(largest, e) : e;
    any = true;
  });
  *largest_out = largest;
  return !any || (largest >= -kKeptExponent && largest <= kKeptExponent);
}

}  // namespace

bool all_on_one_line(const std::vector<Point3>& points) {
  if (points.size() < 3) return true;
  const Point3& o = points[0];
  std::size_t second = 1;
  while (second < points.size() && is_zero(points[second] - o)) ++second;
  if (second == points.size()) return true;
  const Vector3 u = points[second] - o;
  return std::all_of(points.begin(), points.end(), [&](const Point3& p) { return is_zero(cross(u, p - o)); });
}

bool all_in_one_plane(const std::vector<Point3>& points) {
  if (all_on_one_line(points)) return true;
  const Point3& o = points[0];
  std::size_t second = 1;
  while (is_zero(points[second] - o)) ++second;
  const Vector3 u = points[second] - o;
  Vector3 normal{};
  for (const Point3& p : points)
    if (normal = cross(u, p - o); !is_zero(normal)) break;
  return std::all_of(points.begin(), points.end(), [&](const Point3& p) { return sgn(dot(normal, p - o)) == 0; });
}

Rational rescaling_factor(const std::vector<Point3>& points) {
  long largest = 0;
  if (in_kept_range(points, Rational(1), &largest)) return Rational(1);
  bool first = true;
  long twos = 0, fives = 0;  // the shared exponents of 2 and 5
  for_each_nonzero(points, [&](const Rational& c) {
    const long t = valuation(c, 2), f = valuation(c, 5);
    twos = first ? t : std::min(twos, t), fives = first ? f : std::min(fives, f);
    first = false;
  });
  Rational factor = power(2, -twos) * power(5, -fives);
  if (!in_kept_range(points, factor, &largest)) factor *= power(2, -largest);
  return factor;
}

PointSet scaled_point_set(const PointSet& points, const Rational& factor) {
  PointSet scaled = points;
  for (Point3& p : scaled.points) p = {p.x * factor, p.y * factor, p.z * factor};
  return scaled;
}

}  // namespace sdg
