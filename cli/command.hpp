// One subcommand of `uam`: each cli/*_command.cpp adds its options to the application and
// returns what runs it once the command line has been parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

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

Command add_eval_command(CLI::App& app);
Command add_demo_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_crosscheck_command(CLI::App& app);
Command add_map_command(CLI::App& app);
Command add_merge_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_figure_command(CLI::App& app);
Command add_experiments_command(CLI::App& app);

}  // namespace uam::cli
