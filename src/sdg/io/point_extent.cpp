#include "sdg/io/point_extent.hpp"

#include <algorithm>

namespace sdg {
namespace {

// floor(log2 |q|) within one, for q != 0.
long binary_exponent(const Rational& q) {
  return long(mpz_sizeinbase(q.get_num_mpz_t(), 2)) - long(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

Rational times_power_of_two(const Rational& q, long k) {
  Rational r;
  if (k >= 0)
    mpq_mul_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(k));
  else
    mpq_div_2exp(r.get_mpq_t(), q.get_mpq_t(), static_cast<mp_bitcnt_t>(-k));
  return r;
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

long rescaling_exponent(const std::vector<Point3>& points) {
  bool any = false;
  long largest = 0;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z})
      if (sgn(*c) != 0) {
        const long e = binary_exponent(*c);
        largest = any ? std::max(largest, e) : e;
        any = true;
      }
  if (!any || (largest >= -kKeptExponent && largest <= kKeptExponent)) return 0;
  return -largest;
}

PointSet scaled_by_power_of_two(const PointSet& points, long k) {
  PointSet scaled = points;
  for (Point3& p : scaled.points) p = {times_power_of_two(p.x, k), times_power_of_two(p.y, k), times_power_of_two(p.z, k)};
  return scaled;
}

}  // namespace sdg
