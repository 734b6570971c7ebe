// The --param name=value (repeatable) and --params FILE.json options shared by
// every command that runs the algorithm. A file is applied first, then the
// single assignments in command-line order.
#pragma once

#include "sdg/io/params_text.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sdg::cli {

struct ParamOptions {
  std::vector<std::string> assignments;
  std::string file;

  void add_to(CLI::App& sub) {
    sub.add_option("--param", assignments, "Set a parameter: name=value (exact decimal)")->take_all();
    sub.add_option("--params", file, "Read parameters from a JSON object {\"name\": value}");
  }
  Params resolve() const {
    Params params;
    if (!file.empty()) set_params_from_json_file(params, file);
    for (const auto& a : assignments) set_param_assignment(params, a);
    return params;
  }
};

}  // namespace sdg::cli
