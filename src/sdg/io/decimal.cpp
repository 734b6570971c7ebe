#include "sdg/io/decimal.hpp"

#include <algorithm>
#include <cctype>

namespace sdg {
namespace {

bool all_digits(std::string_view s) {
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

mpz_class power_of_ten(unsigned long e) {
  mpz_class p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, e);
  return p;
}

// digits · 10^-places as "d.ddde±N" when |N| >= kScientificExponent, else "".
std::string scientific(const std::string& digits, unsigned long places) {
  if (digits == "0") return "";
  std::size_t significant = digits.size();
  while (significant > 1 && digits[significant - 1] == '0') --significant;
  const long exponent = long(digits.size()) - 1 - long(places);
  if (exponent > -kScientificExponent && exponent < kScientificExponent) return "";
  std::string out = digits.substr(0, 1);
  if (significant > 1) out += "." + digits.substr(1, significant - 1);
  return out + "e" + std::to_string(exponent);
}

}  // namespace

std::optional<Rational> parse_decimal(std::string_view s) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  const auto e_pos = s.find_first_of("eE");
  if (e_pos != std::string_view::npos) {
    std::string_view e = s.substr(e_pos + 1);
    s = s.substr(0, e_pos);
    bool e_negative = false;
    if (!e.empty() && (e[0] == '+' || e[0] == '-')) {
      e_negative = e[0] == '-';
      e.remove_prefix(1);
    }
    if (e.empty() || !all_digits(e)) return std::nullopt;
    while (e.size() > 1 && e[0] == '0') e.remove_prefix(1);
    if (e.size() > 6) return std::nullopt;
    exponent = std::stol(std::string(e));
    if (exponent > kMaxDecimalExponent) return std::nullopt;
    if (e_negative) exponent = -exponent;
  }
  const auto dot = s.find('.');
  std::string_view int_part = s.substr(0, dot);
  std::string_view frac_part = dot == std::string_view::npos ? std::string_view{} : s.substr(dot + 1);
  if (int_part.empty() && frac_part.empty()) return std::nullopt;
  if (!all_digits(int_part) || !all_digits(frac_part)) return std::nullopt;

  std::string digits(int_part);
  digits += frac_part;
  while (digits.size() > 1 && digits[0] == '0') digits.erase(0, 1);
  mpz_class mantissa(digits, 10);
  if (negative) mantissa = -mantissa;
  exponent -= static_cast<long>(frac_part.size());

  Rational value;
  if (exponent >= 0) {
    value = Rational(mantissa * power_of_ten(static_cast<unsigned long>(exponent)));
  } else {
    value = Rational(mantissa, power_of_ten(static_cast<unsigned long>(-exponent)));
    value.canonicalize();
  }
  return value;
}

std::string decimal_error(std::string_view text) {
  std::string lower;
  for (char c : text) lower += char(std::tolower(static_cast<unsigned char>(c)));
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  if (lower == "nan" || lower == "inf" || lower == "infinity") return "NaN or infinity is not a coordinate";
  if (text.find(',') != std::string_view::npos)
    return "values separated by commas (expected columns separated by spaces, and '.' as the decimal point)";
  const auto e_pos = text.find_first_of("eE");
  if (e_pos != std::string_view::npos && parse_decimal(text.substr(0, e_pos))) {
    std::string_view e = text.substr(e_pos + 1);
    if (!e.empty() && (e[0] == '+' || e[0] == '-')) e.remove_prefix(1);
    if (!e.empty() && all_digits(e))
      return "exponent beyond the limit of " + std::to_string(kMaxDecimalExponent) + " (in absolute value)";
  }
  return "not a decimal number";
}

namespace {

// |digits| · 10^-places with the sign, in the form to_decimal promises.
std::string place_point(std::string digits, bool negative, unsigned long places) {
  if (const std::string e = scientific(digits, places); !e.empty()) return (negative ? "-" : "") + e;
  if (places > 0) {
    if (digits.size() <= places) digits.insert(0, places - digits.size() + 1, '0');
    digits.insert(digits.size() - places, ".");
  }
  return (negative ? "-" : "") + digits;
}

// to_decimal when numerator and denominator fit in one limb each and the
// scaled numerator in 128 bits (every coordinate read from ordinary decimal
// text): the same digits from machine integers; nullopt otherwise.
std::optional<std::string> to_decimal_in_machine_integers(const Rational& value) {
  const mpz_srcptr n = value.get_num_mpz_t(), d = value.get_den_mpz_t();
  if (mpz_size(n) > 1 || mpz_size(d) != 1) return std::nullopt;
  const mp_limb_t den = mpz_getlimbn(d, 0);
  const unsigned long twos = static_cast<unsigned long>(__builtin_ctzll(den));
  mp_limb_t rest = den >> twos;
  unsigned long fives = 0;
  while (rest % 5 == 0) rest /= 5, ++fives;
  if (rest != 1) return value.get_str();  // not of the form 2^a 5^b
  const unsigned long places = std::max(twos, fives);
  // n · 10^places / den = n · 2^(places − twos) · 5^(places − fives), exactly.
  using u128 = unsigned __int128;
  constexpr u128 kLimit = u128(1) << 64;
  u128 multiplier = 1;
  for (unsigned long k = twos; k < places; ++k)
    if ((multiplier *= 2) >= kLimit) return std::nullopt;
  for (unsigned long k = fives; k < places; ++k)
    if ((multiplier *= 5) >= kLimit) return std::nullopt;
  u128 scaled = u128(mpz_getlimbn(n, 0)) * multiplier;  // < 2^128
  std::string digits;
  do {
    digits.push_back(char('0' + int(scaled % 10)));
    scaled /= 10;
  } while (scaled != 0);
  std::reverse(digits.begin(), digits.end());
  return place_point(std::move(digits), mpz_sgn(n) < 0, places);
}

}  // namespace

std::string to_decimal(const Rational& value) {
  if (std::optional<std::string> fast = to_decimal_in_machine_integers(value)) return *std::move(fast);
  mpz_class den = value.get_den();
  unsigned long twos = mpz_remove(den.get_mpz_t(), den.get_mpz_t(), mpz_class(2).get_mpz_t());
  unsigned long fives = mpz_remove(den.get_mpz_t(), den.get_mpz_t(), mpz_class(5).get_mpz_t());
  if (den != 1) return value.get_str();
  const unsigned long places = std::max(twos, fives);
  const mpz_class scaled = value.get_num() * power_of_ten(places) / value.get_den();  // exact
  return place_point(mpz_class(abs(scaled)).get_str(), sgn(scaled) < 0, places);
}

}  // namespace sdg
