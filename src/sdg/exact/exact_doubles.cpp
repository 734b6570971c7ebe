#include "sdg/exact/exact_doubles.hpp"

#include <cmath>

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

}  // namespace

std::optional<std::vector<std::array<double, 3>>> exact_double_images(const std::vector<Point3>& points) {
  if (const auto scale = integer_scale(points))
    if (auto scaled = exact_doubles(points, *scale)) return scaled;
  return exact_doubles(points, Rational(1));
}

}  // namespace sdg
