#include "sdg/io/text_lines.hpp"

#include "sdg/io/decimal.hpp"

#include <cctype>

namespace sdg {

bool TextLines::next() {
  while (pos_ < bytes_.size()) {
    std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string::npos) end = bytes_.size();
    std::string_view line(bytes_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    tokens_.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
      std::size_t j = i;
      while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
      if (j > i) tokens_.push_back(line.substr(i, j - i));
      i = j;
    }
    if (!tokens_.empty()) return true;
  }
  tokens_.clear();
  return false;
}

std::string printable_token(std::string_view token) {
  constexpr std::size_t kShown = 40;
  std::string out;
  for (std::size_t i = 0; i < token.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      out += char(c);
    } else {
      static const char* const hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  if (token.size() > kShown) out += "...";
  return "'" + out + "'";
}

namespace {

// Why a token is no count: a hint for the common mistakes.
std::string not_a_count(std::string_view t) {
  if (t.find(',') != std::string_view::npos)
    return "values separated by commas: " + printable_token(t) + " (expected columns separated by spaces)";
  return "not a valid count or index: " + printable_token(t);
}

}  // namespace

Rational TextLines::number(std::size_t k) const {
  const auto value = parse_decimal(tokens_.at(k));
  if (!value) throw error(decimal_error(tokens_.at(k)) + ": " + printable_token(tokens_.at(k)));
  return *value;
}

std::size_t TextLines::count(std::size_t k) const {
  const std::string_view t = tokens_.at(k);
  if (t.empty() || t.size() > 18) throw error(not_a_count(t));
  std::size_t n = 0;
  for (char c : t) {
    if (!std::isdigit(static_cast<unsigned char>(c))) throw error(not_a_count(t));
    n = n * 10 + static_cast<std::size_t>(c - '0');
  }
  return n;
}

}  // namespace sdg
