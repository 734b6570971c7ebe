// The one error type for unreadable input: its message names the file and the
// line (text formats) or byte offset (binary formats). The CLI prints it and
// exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace sdg {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline InputError input_error_at_line(const std::string& file, std::size_t line, const std::string& what) {
  return InputError(file + ":" + std::to_string(line) + ": " + what);
}

inline InputError input_error_at_byte(const std::string& file, std::size_t offset, const std::string& what) {
  return InputError(file + ": byte " + std::to_string(offset) + ": " + what);
}

}  // namespace sdg
