// `sdg params [--param k=v]... [--params FILE]`: the parameter table.
#include "cli/commands.hpp"
#include "cli/param_options.hpp"

#include <iostream>

namespace sdg::cli {

Runner add_params_command(CLI::App& app) {
  auto* sub = app.add_subcommand("params", "Print every parameter with its value, unit and source");
  sub->footer("Exit status: 0 success, 2 a bad --param or --params, 3 internal error.\nExample: sdg params --param facepair_anglemin=50");
  auto options = std::make_shared<ParamOptions>();
  options->add_to(*sub);
  return [options] {
    std::cout << params_table(options->resolve());
    return 0;
  };
}

}  // namespace sdg::cli
