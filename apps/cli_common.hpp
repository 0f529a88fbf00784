// apps/cli_common.hpp — how a command of the wsan tool registers itself. Each command's file holds its
// options next to its code: add_<name>_command adds the subcommand (and its own subcommands) to the app and
// appends what runs each; wsan.cpp only calls them, in the order --help lists them, and runs the one chosen.
// CLI11 is included here, by the command files, and not by commands.hpp (which the report also includes).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"

namespace wsan::cli {

/// A chosen subcommand and what runs it (exit code). A command with subcommands of its own appends those
/// first, so that the first entry whose subcommand was parsed is the deepest one.
struct command {
  CLI::App* sub;
  std::function<int()> run;
};
using command_list = std::vector<command>;

void add_deploy_command(CLI::App& app, command_list& out);    // cmd_deploy.cpp
void add_levels_command(CLI::App& app, command_list& out);    // cmd_levels.cpp
void add_explore_command(CLI::App& app, command_list& out);   // cmd_explore.cpp
void add_replay_command(CLI::App& app, command_list& out);    // cmd_explore.cpp
void add_prove_command(CLI::App& app, command_list& out);     // cmd_prove.cpp (prove, prove merge)
void add_promela_command(CLI::App& app, command_list& out);   // cmd_promela.cpp
void add_elect_command(CLI::App& app, command_list& out);     // cmd_elect.cpp
void add_allocate_command(CLI::App& app, command_list& out);  // cmd_allocate.cpp
void add_holes_command(CLI::App& app, command_list& out);     // cmd_holes.cpp
void add_patch_command(CLI::App& app, command_list& out);     // cmd_holes.cpp
void add_tour_command(CLI::App& app, command_list& out);      // cmd_tour.cpp
void add_navigate_command(CLI::App& app, command_list& out);  // cmd_navigate.cpp
void add_render_command(CLI::App& app, command_list& out);    // cmd_render.cpp
void add_view_command(CLI::App& app, command_list& out);      // cmd_render.cpp
void add_hw_command(CLI::App& app, command_list& out);        // cmd_hw.cpp (hw navigate, hw emulate)
void add_report_command(CLI::App& app, command_list& out);    // cmd_report.cpp (report, report merge)

/// Range checks with messages that say what is expected; each refuses text that is not a number.
extern const CLI::Validator nonnegative, positive, probability, at_least_one;
/// Every floating-point option of every subcommand refuses nan and ±inf.
void require_finite_numbers(CLI::App& app);
/// Refuses (usage_error) an output that names the same file as an input, or as another output.
void refuse_overwriting_inputs(const std::vector<std::pair<const char*, std::string>>& outputs,
                               const std::vector<std::pair<const char*, std::string>>& inputs);

}  // namespace wsan::cli
