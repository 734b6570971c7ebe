// `sdg`: the command line front end. Exit status: 0 success, 1 a verified mesh
// is invalid, 2 unreadable input or bad usage (message on stderr, no partial
// output), 3 internal error.
#include "cli/commands.hpp"

#include "sdg/io/input_error.hpp"
#include "sdg/pipeline.hpp"

#include <iostream>
#include <map>

int main(int argc, char** argv) {
  CLI::App app{"sdg " SDG_VERSION " — exact reference implementation of Mencl & Müller's graph-based surface "
               "reconstruction"};
  app.set_version_flag("--version", std::string("sdg ") + SDG_VERSION);
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 a mesh is invalid (verify, reconstruct --require-valid) or differs (diff,\n"
             "fixture --check), 2 unreadable input, unwritable output or bad usage, 3 internal error.\n"
             "Example: sdg reconstruct points.xyz -o mesh.ply && sdg verify mesh.ply --points points.xyz");
  std::map<const CLI::App*, sdg::cli::Runner> runners;
  auto remember = [&](sdg::cli::Runner r) { runners[app.get_subcommands({}).back()] = std::move(r); };
  remember(sdg::cli::add_reconstruct_command(app));
  remember(sdg::cli::add_params_command(app));
  remember(sdg::cli::add_verify_command(app));
  remember(sdg::cli::add_rules_command(app));
  remember(sdg::cli::add_readings_command(app));
  remember(sdg::cli::add_fixture_command(app));
  remember(sdg::cli::add_conform_command(app));
  remember(sdg::cli::add_explain_command(app));
  remember(sdg::cli::add_diff_command(app));
  remember(sdg::cli::add_render_command(app));
  remember(sdg::cli::add_view_command(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "sdg: error: " << e.what() << " (see sdg --help)\n";
    return 2;
  }
  try {
    for (const auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const sdg::InputError& e) {  // unreadable input
    std::cerr << "sdg: error: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {  // bad parameters or options
    std::cerr << "sdg: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sdg: internal error: " << e.what() << '\n';
    return 3;
  }
  return 2;
}
