// `sdg readings [--profile NAME] [--reading NAME=VALUE]... [--json]`: the
// registry of readings — the paper's ambiguous sentences, each with its
// alternatives, the value every profile gives it, and its docs/spec section
// (sdg/core/readings.hpp) — and the values of the reading set the options select.
#include "cli/commands.hpp"
#include "cli/reading_options.hpp"

#include "sdg/core/readings.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace sdg::cli {

Runner add_readings_command(CLI::App& app) {
  auto* sub = app.add_subcommand("readings", "List the readings of ambiguous sentences that --profile/--reading choose");
  auto json = std::make_shared<bool>(false);
  auto options = std::make_shared<ReadingOptions>();
  sub->add_flag("--json", *json, "Print the registry as JSON");
  options->add_to(*sub);
  return [json, options] {
    const ReadingSet current = options->resolve();
    if (!*json) {
      std::cout << readings_table(current);
      return 0;
    }
    nlohmann::json out;
    out["profiles"] = reading_profiles();
    out["default_profile"] = default_profile();
    out["selected"] = {{"profile", current.profile_name()}, {"summary", current.summary()}};
    for (const ReadingInfo& r : reading_registry()) {
      nlohmann::json j = {{"name", r.name},     {"paper", r.paper}, {"words", r.words},
                          {"extension", r.extension}, {"spec", r.spec}, {"value", current.value(r.name)},
                          {"profiles", r.profile_values}};
      for (const ReadingAlternative& a : r.alternatives)
        j["alternatives"].push_back({{"value", a.value}, {"description", a.description}});
      out["readings"].push_back(j);
    }
    std::cout << out.dump(2) << '\n';
    return 0;
  };
}

}  // namespace sdg::cli
