#include "sdg/exact/exact_doubles.hpp"

#include <cmath>
#include <cstdint>
#include <utility>

namespace sdg {
namespace {

// The value as a double when it is one exactly.
std::optional<double> exact_double(const Rational& q) {
  const double d = q.get_d();
  if (!std::isfinite(d) || Rational(d) != q) return std::nullopt;
  return d;
}

// Every coordinate as a double after multiplying by `scale`, if all are exact.
std::optional<std::vector<std::array<double, 3>>> exact_doubles(const std::vector<Point3>& points,
                                                               const Rational& scale) {
  std::vector<std::array<double, 3>> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Rational* c[3] = {&points[i].x, &points[i].y, &points[i].z};
    for (int k = 0; k < 3; ++k) {
      const auto d = exact_double(*c[k] * scale);
      if (!d) return std::nullopt;
      out[i][std::size_t(k)] = *d;
    }
  }
  return out;
}

// Common denominator of all coordinates, when scaling by it yields integers below 2^53.
std::optional<Rational> integer_scale(const std::vector<Point3>& points) {
  mpz_class denominator = 1;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z}) {
      mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), c->get_den_mpz_t());
      if (mpz_sizeinbase(denominator.get_mpz_t(), 2) > 64) return std::nullopt;
    }
  const mpz_class limit = mpz_class(1) << 53;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z})
      if (abs(c->get_num()) * (denominator / c->get_den()) >= limit) return std::nullopt;
  return Rational(denominator);
}

// One-limb numerator and denominator of q (mpz_getlimbn gives 0 for a zero numerator).
bool one_limb(const Rational& q) { return mpz_size(q.get_num_mpz_t()) <= 1 && mpz_size(q.get_den_mpz_t()) == 1; }

std::uint64_t gcd(std::uint64_t a, std::uint64_t b) {
  while (b != 0) a = std::exchange(b, a % b);
  return a;
}

// integer_scale and exact_doubles(points, D) in machine integers, when every
// numerator and denominator has one limb and D fits in 64 bits: q·D =
// n·(D/d) is an integer, exact as a double when below 2^53 in magnitude.
// nullopt when it does not apply or some |q·D| >= 2^53; the caller then
// takes the general route, which gives the same images whenever this one does.
std::optional<std::vector<std::array<double, 3>>> integer_images_in_machine_words(const std::vector<Point3>& points) {
  std::uint64_t denominator = 1;
  for (const Point3& p : points)
    for (const Rational* c : {&p.x, &p.y, &p.z}) {
      if (!one_limb(*c)) return std::nullopt;
      const std::uint64_t d = mpz_getlimbn(c->get_den_mpz_t(), 0);
      if (denominator % d == 0) continue;
      const std::uint64_t factor = denominator / gcd(denominator, d);
      if (factor > UINT64_MAX / d) return std::nullopt;  // the lcm needs more than 64 bits
      denominator = factor * d;
    }
  constexpr std::uint64_t limit = std::uint64_t(1) << 53;
  std::vector<std::array<double, 3>> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Rational* c[3] = {&points[i].x, &points[i].y, &points[i].z};
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t n = mpz_getlimbn(c[k]->get_num_mpz_t(), 0), d = mpz_getlimbn(c[k]->get_den_mpz_t(), 0);
      const std::uint64_t scale = denominator / d;  // >= 1
      if (n >= limit || (n != 0 && scale > (limit - 1) / n)) return std::nullopt;  // n·scale >= 2^53
      const double magnitude = double(n * scale);  // exact: below 2^53
      out[i][std::size_t(k)] = sgn(*c[k]) < 0 ? -magnitude : magnitude;
    }
  }
  return out;
}

}  // namespace

std::optional<std::vector<std::array<double, 3>>> exact_double_images(const std::vector<Point3>& points) {
  if (auto images = integer_images_in_machine_words(points)) return images;
  if (const auto scale = integer_scale(points))
    if (auto scaled = exact_doubles(points, *scale)) return scaled;
  return exact_doubles(points, Rational(1));
}

}  // namespace sdg
