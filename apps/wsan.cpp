// wsan — the command-line tool. Every command prints a key=value summary on stdout and writes files for
// the rest; errors go to stderr as "wsan: error: ..." with exit code 1 (bad input) or 2 (bad usage).
// `wsan explore` exits 0 when the property holds, 3 when a bound was hit, 4 when it is violated.
// Each command's options live in its own file (cmd_*.cpp, registered through cli_common.hpp); this file
// only lists them, parses, and maps exceptions to exit codes.
#include <CLI/CLI.hpp>

#include <iostream>
#include <new>

#include "cli_common.hpp"

namespace cli = wsan::cli;

int main(int argc, char** argv) {
  CLI::App app{"wsan: UGV navigation and coverage-hole patching in coordinate-free wireless sensor and actuator networks"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Help for every command");
  cli::command_list commands;
  for (auto add : {cli::add_deploy_command, cli::add_levels_command, cli::add_explore_command, cli::add_prove_command, cli::add_promela_command,
                   cli::add_elect_command, cli::add_allocate_command, cli::add_holes_command, cli::add_patch_command, cli::add_tour_command,
                   cli::add_navigate_command, cli::add_render_command, cli::add_view_command, cli::add_hw_command, cli::add_report_command,
                   cli::add_replay_command})
    add(app, commands);
  cli::require_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --help-all exit 0; every other command-line error exits 2, whatever CLI11's own code
    // (104 ... 114) for its kind: the contract is docs/errors.md's table, checked by tests/cli_test.sh.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();  // the deepest chosen subcommand: each command lists its own subcommands first
  } catch (const cli::usage_error& e) {
    std::cerr << "wsan: error: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {  // what escaped the estimates: say so, not just "std::bad_alloc"
    std::cerr << "wsan: error: out of memory: this input or these parameters need more memory than the process may use (std::bad_alloc)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "wsan: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
