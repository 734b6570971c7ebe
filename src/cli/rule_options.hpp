// The --disable NAME and --enable NAME options (repeatable, one name each)
// shared by every command that runs the algorithm, and the rule set they give
// (docs/spec/rules.md). Names are those of `sdg rules` ("rule13", "rule1",
// "def5"); "all" means every rule and definition that no step requires. The
// disables are applied first, then the enables, so `--disable all --enable
// rule09` keeps Rule 9 alone among the optional ones. A name a step cannot run
// without, or a set in which an enabled rule needs a disabled one, is an error
// (std::invalid_argument: exit status 2).
#pragma once

#include "sdg/rules/rule_set.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sdg::cli {

struct RuleOptions {
  std::vector<std::string> disable, enable;

  void add_to(CLI::App& sub) {
    sub.add_option("--disable", disable, "Disable a rule or definition (see `sdg rules`; repeatable; all: every optional one)")
        ->allow_extra_args(false);
    sub.add_option("--enable", enable, "Enable a rule or definition again (repeatable; applied after --disable)")
        ->allow_extra_args(false);
  }
  RuleSet resolve() const {
    RuleSet rules;
    for (const auto& name : disable) rules.disable(name);
    for (const auto& name : enable) rules.enable(name);
    rules.check();
    return rules;
  }
};

}  // namespace sdg::cli
