#include "sdg/io/decimal.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using namespace sdg;

TEST_CASE("decimal text is parsed exactly", "[io]") {
  CHECK(*parse_decimal("0.1") == Rational(1, 10));
  CHECK(*parse_decimal("-.5") == Rational(-1, 2));
  CHECK(*parse_decimal("+5.") == Rational(5));
  CHECK(*parse_decimal("1e-3") == Rational(1, 1000));
  CHECK(*parse_decimal("1E+2") == Rational(100));
  CHECK(*parse_decimal("007.2500") == Rational(29, 4));
  CHECK(*parse_decimal("-0") == Rational(0));
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 300);
  CHECK(*parse_decimal("1e300") == Rational(big));
  CHECK(*parse_decimal("1e-300") == Rational(mpz_class(1), big));
}

TEST_CASE("anything that is not a finite decimal is rejected", "[io]") {
  for (const char* bad : {"", ".", "+", "e5", "1e", "1e+", "nan", "NaN", "inf", "-Infinity", "0x1p3", "1.2.3", "--1",
                          "1,5", "1e100001", "1e9999999", " 1", "1 "})
    CHECK_FALSE(parse_decimal(bad).has_value());
  CHECK(parse_decimal("1e100000").has_value());
}

TEST_CASE("rationals with denominators 2^a 5^b print as exact decimals", "[io]") {
  CHECK(to_decimal(Rational(1, 10)) == "0.1");
  CHECK(to_decimal(Rational(-1, 2000)) == "-0.0005");
  CHECK(to_decimal(Rational(123)) == "123");
  CHECK(to_decimal(Rational(0)) == "0");
  CHECK(to_decimal(Rational(1, 3)) == "1/3");
  CHECK(to_decimal(Rational(0.1)) == "0.1000000000000000055511151231257827021181583404541015625");
  for (const char* text : {"3.14159", "-2.5e-7", "6.0e5", "0.000123"})
    CHECK(*parse_decimal(to_decimal(*parse_decimal(text))) == *parse_decimal(text));
}

TEST_CASE("a canonical decimal prints as itself, short or long", "[io]") {
  // Up to 20 + 20 digits: numerators of one limb and of several, denominators
  // 10^k of one limb and of two (the machine-integer route and GMP's).
  std::mt19937_64 random(7);
  for (int i = 0; i < 3000; ++i) {
    std::string text = random() % 2 ? "-" : "";
    const int int_digits = int(random() % 21), frac_digits = int(random() % 21);
    std::string int_part, frac_part;
    for (int k = 0; k < int_digits; ++k) int_part += char('0' + random() % 10);
    while (int_part.size() > 1 && int_part[0] == '0') int_part.erase(0, 1);
    if (int_part.empty()) int_part = "0";
    for (int k = 0; k < frac_digits; ++k) frac_part += char('0' + random() % 10);
    while (!frac_part.empty() && frac_part.back() == '0') frac_part.pop_back();
    if (int_part == "0" && frac_part.empty()) continue;  // zero prints without its sign
    text += int_part + (frac_part.empty() ? "" : "." + frac_part);
    CHECK(to_decimal(*parse_decimal(text)) == text);
  }
}

TEST_CASE("huge and tiny numbers print exactly in exponent form, and read back", "[io]") {
  mpz_class e300;
  mpz_ui_pow_ui(e300.get_mpz_t(), 10, 300);
  const Rational big = Rational(125) * Rational(e300) / 100;  // 1.25e300
  CHECK(to_decimal(big) == "1.25e300");
  CHECK(*parse_decimal(to_decimal(big)) == big);
  const Rational tiny = -ratio(mpz_class(3), e300);  // -3e-300
  CHECK(to_decimal(tiny) == "-3e-300");
  CHECK(*parse_decimal(to_decimal(tiny)) == tiny);
  CHECK(to_decimal(Rational(mpz_class("1" + std::string(29, '0')))) == "1" + std::string(29, '0'));  // 1e29: plain
  CHECK(to_decimal(Rational(mpz_class("1" + std::string(30, '0')))) == "1e30");
}

TEST_CASE("a refused number says why", "[io]") {
  CHECK(decimal_error("1e999999").find("exponent") != std::string::npos);
  CHECK(decimal_error("nan").find("NaN") != std::string::npos);
  CHECK(decimal_error("-Inf").find("NaN or infinity") != std::string::npos);
  CHECK(decimal_error("1,5").find("commas") != std::string::npos);
  CHECK(decimal_error("x").find("not a decimal number") != std::string::npos);
}
