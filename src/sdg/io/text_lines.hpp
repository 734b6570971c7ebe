// Line-by-line tokenising of text formats, keeping line numbers for errors.
// A '#' starts a comment that runs to the end of the line.
#pragma once

#include "sdg/exact/rational.hpp"
#include "sdg/io/input_error.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace sdg {

// A token as shown in an error: quoted, at most 40 characters, bytes that
// are not printable ASCII written as \xNN.
std::string printable_token(std::string_view token);

class TextLines {
 public:
  TextLines(std::string name, const std::string& bytes) : name_(std::move(name)), bytes_(bytes) {}

  // Advances to the next line that has tokens; false at end of file.
  bool next();
  const std::vector<std::string_view>& tokens() const { return tokens_; }
  std::size_t line_number() const { return line_; }
  const std::string& name() const { return name_; }

  InputError error(const std::string& what) const { return input_error_at_line(name_, line_, what); }
  InputError error_at_end(const std::string& what) const {
    return InputError(name_ + ": unexpected end of file: " + what);
  }
  // The token as an exact rational, or an error naming it.
  Rational number(std::size_t token_index) const;
  // The token as a non-negative integer (counts and indices).
  std::size_t count(std::size_t token_index) const;

 private:
  std::string name_;
  const std::string& bytes_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::vector<std::string_view> tokens_;
};

}  // namespace sdg
