// The --profile NAME and --reading NAME=VALUE options shared by every command
// that runs the algorithm, and the reading set they give (docs/spec/readings.md):
// the profile's value for every reading, then each --reading in order. An
// unknown profile, reading or value is an error (std::invalid_argument: exit 2).
#pragma once

#include "sdg/core/readings.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace sdg::cli {

struct ReadingOptions {
  std::string profile = default_profile();
  std::vector<std::string> assignments;

  void add_to(CLI::App& sub) {
    sub.add_option("--profile", profile,
                   "Reading profile: paper (default), legacy or closed-surface (see `sdg readings`)");
    sub.add_option("--reading", assignments, "Set one reading: NAME=VALUE (repeatable; see `sdg readings`)")
        ->allow_extra_args(false);
  }
  ReadingSet resolve() const {
    ReadingSet readings = ReadingSet::profile(profile);
    for (const auto& a : assignments) readings.set_assignment(a);
    return readings;
  }
};

}  // namespace sdg::cli
