// `sdg rules [--json]`: the registry of the paper's rules and definitions —
// name, paper number, description, the steps that apply them, the parameters
// they read — and each step's order of evaluation (rules/registry.hpp).
#include "cli/commands.hpp"

#include "sdg/rules/registry.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace sdg::cli {

Runner add_rules_command(CLI::App& app) {
  auto* sub = app.add_subcommand("rules", "List the rules and definitions of the paper that --disable/--enable name");
  sub->footer("Exit status: 0 success, 2 bad usage, 3 internal error.\nExample: sdg rules --json");
  auto json = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "Print the registry as JSON");
  return [json] {
    if (!*json) {
      std::cout << rules_table();
      return 0;
    }
    nlohmann::json out;
    for (const RuleInfo& r : rule_registry()) {
      nlohmann::json j = {{"name", r.name},   {"paper", r.paper},   {"title", r.title},
                          {"description", r.description}, {"steps", r.steps}, {"params", r.params},
                          {"needs", r.needs}};
      if (r.required_by_step != 0) j["required_by_step"] = r.required_by_step;
      out["rules"].push_back(j);
    }
    for (int step = 1; step <= 7; ++step) out["steps"][std::to_string(step)] = rules_of_step(step);
    std::cout << out.dump(2) << '\n';
    return 0;
  };
}

}  // namespace sdg::cli
