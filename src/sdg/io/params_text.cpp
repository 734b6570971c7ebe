#include "sdg/io/params_text.hpp"

#include "sdg/io/decimal.hpp"
#include "sdg/io/raw_mesh.hpp"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace sdg {

void set_param(Params& params, const std::string& name, const std::string& value_text) {
  for (const ParamDescriptor& d : param_descriptors()) {
    if (name != d.name) continue;
    const auto value = parse_decimal(value_text);
    if (!value) throw std::invalid_argument("parameter " + name + ": not a finite decimal number: '" + value_text + "'");
    const bool below = d.minimum_exclusive ? *value <= d.minimum : *value < d.minimum;
    if (below || *value > d.maximum)
      throw std::invalid_argument("parameter " + name + " = " + value_text + " is out of range " +
                                  (d.minimum_exclusive ? "(" : "[") + to_decimal(d.minimum) + ", " +
                                  to_decimal(d.maximum) + "] " + d.unit);
    params.*d.member = *value;
    return;
  }
  throw std::invalid_argument("unknown parameter '" + name + "' (see `sdg params`)");
}

void set_param_assignment(Params& params, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("expected name=value, got '" + assignment + "'");
  set_param(params, assignment.substr(0, eq), assignment.substr(eq + 1));
}

namespace {

// A SAX handler that keeps the source text of numbers, so that 0.1 stays 1/10.
class FlatObjectReader : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::vector<std::pair<std::string, std::string>> entries;
  std::string error;

  bool start_object(std::size_t) override { return ++depth_ == 1 || fail("nested objects are not allowed"); }
  bool end_object() override { --depth_; return true; }
  bool key(string_t& k) override { key_ = k; return true; }
  bool number_integer(number_integer_t v) override { return value(std::to_string(v)); }
  bool number_unsigned(number_unsigned_t v) override { return value(std::to_string(v)); }
  bool number_float(number_float_t, const string_t& s) override { return value(s); }
  bool string(string_t& s) override { return value(s); }
  bool null() override { return fail("null value"); }
  bool boolean(bool) override { return fail("boolean value"); }
  bool binary(binary_t&) override { return fail("binary value"); }
  bool start_array(std::size_t) override { return fail("arrays are not allowed"); }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    return fail("JSON syntax error at byte " + std::to_string(position) + ": " + e.what());
  }

 private:
  bool value(const std::string& text) {
    if (depth_ != 1) return fail("expected one JSON object of name: value pairs");
    entries.emplace_back(key_, text);
    return true;
  }
  bool fail(const std::string& why) {
    if (error.empty()) error = why;
    return false;
  }
  int depth_ = 0;
  std::string key_;
};

}  // namespace

void set_params_from_json_file(Params& params, const std::string& path) {
  std::string bytes;
  try {
    bytes = read_file_bytes(path);
  } catch (const std::exception& e) {
    throw std::invalid_argument(e.what());
  }
  FlatObjectReader reader;
  if (!nlohmann::json::sax_parse(bytes, &reader) || !reader.error.empty())
    throw std::invalid_argument(path + ": " + (reader.error.empty() ? "invalid JSON" : reader.error));
  for (const auto& [name, text] : reader.entries) {
    try {
      set_param(params, name, text);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(path + ": " + e.what());
    }
  }
}

std::string params_table(const Params& params) {
  std::ostringstream out;
  out << std::left << std::setw(42) << "name" << std::setw(10) << "value" << std::setw(9) << "unit"
      << std::setw(13) << "source" << "used by\n";
  for (const ParamDescriptor& d : param_descriptors())
    out << std::setw(42) << d.name << std::setw(10) << to_decimal(params.*d.member) << std::setw(9) << d.unit
        << std::setw(13) << d.source << d.used_by << '\n';
  return out.str();
}

}  // namespace sdg
