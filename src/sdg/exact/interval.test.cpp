// interval_of: a certified enclosure [lo, hi] of a rational, lo and hi equal or
// adjacent doubles, on both paths (53-bit fast path and CGAL's conversion).
#include "sdg/exact/interval.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace sdg {
namespace {

void require_tight_enclosure(const Rational& q) {
  const Interval i = interval_of(q);
  REQUIRE(Rational(i.inf()) <= q);
  REQUIRE(q <= Rational(i.sup()));
  REQUIRE((i.inf() == i.sup() || std::nextafter(i.inf(), i.sup()) == i.sup()));
  if (i.inf() == i.sup()) REQUIRE(Rational(i.inf()) == q);
}

TEST_CASE("interval_of encloses rationals tightly", "[interval]") {
  for (const Rational& q : {Rational(0), Rational(1), Rational(-1), ratio(1, 3), ratio(-2, 3), ratio(123456, 1000000),
                            ratio(-987654321, 1000), Rational(0.1), ratio(mpz_class(1) << 52, 3),
                            ratio((mpz_class(1) << 53) - 1, (mpz_class(1) << 53) - 3)})
    require_tight_enclosure(q);
  std::mt19937_64 random(3);
  for (int i = 0; i < 2000; ++i) {
    // Numerators and denominators of 1 to 120 bits: both paths.
    const int nbits = 1 + int(random() % 120), dbits = 1 + int(random() % 120);
    mpz_class n = 0, d = 0;
    for (int b = 0; b < nbits; b += 32) n = (n << 32) + mpz_class(static_cast<unsigned long>(random() & 0xffffffffu));
    for (int b = 0; b < dbits; b += 32) d = (d << 32) + mpz_class(static_cast<unsigned long>(random() & 0xffffffffu));
    if (d == 0) d = 1;
    require_tight_enclosure(ratio(random() % 2 ? n : mpz_class(-n), d));
  }
}

}  // namespace
}  // namespace sdg
