// The subcommands of `sdg`. Each adds itself to the app and returns the
// function that runs it after parsing and yields the exit status.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace sdg::cli {

using Runner = std::function<int()>;

Runner add_reconstruct_command(CLI::App& app);
Runner add_params_command(CLI::App& app);
Runner add_verify_command(CLI::App& app);
Runner add_explain_command(CLI::App& app);
Runner add_diff_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_view_command(CLI::App& app);
Runner add_rules_command(CLI::App& app);
Runner add_readings_command(CLI::App& app);
Runner add_fixture_command(CLI::App& app);
Runner add_conform_command(CLI::App& app);

}  // namespace sdg::cli
