// The parameters (core/params.hpp) from and to text: a decimal value per
// name, exactly (0.1 is 1/10), from the command line or a JSON file, and the
// table of `sdg params` (docs/spec/parameters.md).
#pragma once

#include "sdg/core/params.hpp"

#include <string>

namespace sdg {

// Sets one parameter from its decimal text. Throws std::invalid_argument with
// a clear message for an unknown name, a non-number or an out-of-range value.
void set_param(Params& params, const std::string& name, const std::string& value_text);
// "name=value".
void set_param_assignment(Params& params, const std::string& assignment);
// A JSON object {"name": value, ...}; values may be numbers or strings and are
// read from their text exactly. Throws std::invalid_argument naming the file.
void set_params_from_json_file(Params& params, const std::string& path);

// The table printed by `sdg params`.
std::string params_table(const Params& params);

}  // namespace sdg
