// Exact conversion between decimal text and rationals (docs/spec/input.md,
// docs/spec/exact.md "Numbers").
//
// parse_decimal accepts [+-]digits[.digits][(e|E)[+-]digits], also ".5" and
// "5.", and returns the exact rational: "0.1" is 1/10, never the double near
// it. NaN, Inf, hexadecimal floats and anything else are rejected. Exponents
// are limited to |e| <= 100000 so that a corrupt token cannot exhaust memory.
//
// to_decimal writes a rational whose denominator has only the factors 2 and 5
// (every coordinate read from text or from a binary float) as exact decimal
// text; other rationals are written as "p/q". A number of magnitude 10^30 or
// more, or below 10^-29, is written in exponent form ("1.25e300", still
// exact) instead of hundreds of digits.
#pragma once

#include "sdg/exact/rational.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace sdg {

constexpr long kMaxDecimalExponent = 100000;
constexpr long kScientificExponent = 30;

std::optional<Rational> parse_decimal(std::string_view text);

// Why parse_decimal refused `text`: "NaN or infinity is not a coordinate",
// "exponent beyond ±100000", "values separated by commas ...", or "not a decimal number".
std::string decimal_error(std::string_view text);

std::string to_decimal(const Rational& value);

}  // namespace sdg
