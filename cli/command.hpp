// One subcommand of `uam`: each cli/*_command.cpp adds its options to the application and
// returns what runs it once the command line has been parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "experiments/shard.hpp"

namespace uam::cli {

struct Command {
  CLI::App* app;  // the subcommand: selected when *app is true after parsing
  /// Runs the command; `command_line` is the whole invocation, as a results folder records it.
  std::function<int(const std::string& command_line)> run;
};

/// Runs `body`, which writes into `folder`, as a recorded run (io/output.hpp ResultsRun): the
/// folder is marked incomplete until the body has returned and its manifest is written.
int into_results_folder(const std::string& folder, const std::string& command_line,
                        const std::function<int()>& body);

/// Adds `--grid NX NY` (4 to 1000 cells per axis) storing into *nx, *ny, whose values on entry
/// are the defaults the help states; `cells` says what the cells are of.
CLI::Option* add_grid_option(CLI::App* app, const std::string& cells, int* nx, int* ny);

/// Adds `--shard I/N` storing into *shard; a value that is not I/N with 0 <= I < N <=
/// kMaxShards is a usage error (exit 2). `help` says how the run is split.
CLI::Option* add_shard_option(CLI::App* app, const std::string& help, Shard* shard);

Command add_eval_command(CLI::App& app);
Command add_demo_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_map_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_figure_command(CLI::App& app);
Command add_experiments_command(CLI::App& app);
Command add_key_times_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_animate_command(CLI::App& app);

}  // namespace uam::cli
