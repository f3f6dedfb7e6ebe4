#include "cli/command_line.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <uam/version.hpp>
#include <vector>

#include "cli/command.hpp"
#include "io/output.hpp"

namespace uam {

int run_command_line(int argc, const char* const* argv, bool parse_only) {
  CLI::App app{
      "uam: steady (SAM) and uniformly accelerated (UAM) affine motions in closed form.\n"
      "Run 'uam <command> --help' for the options of a command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("uam ") + kVersion);

  const std::vector<cli::Command> commands = {
      cli::add_eval_command(app),   cli::add_demo_command(app),
      cli::add_check_command(app),  cli::add_crosscheck_command(app),
      cli::add_map_command(app),    cli::add_compare_command(app),
      cli::add_figure_command(app), cli::add_experiments_command(app),
      cli::add_merge_command(app),  cli::add_key_times_command(app),
      cli::add_view_command(app),   cli::add_animate_command(app)};

  app.footer(
      "Exit status: 0 ok; 1 a check, map cell or cross-check pair failed; 2 bad usage or invalid "
      "input; 3 a file or stdout could not be read or written; 4 out of memory.");
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += " " + sub->get_name();
    }
    if (!known) {
      std::cerr << "uam: unknown command '" << argv[1] << "' (commands:" << names
                << "); 'uam --help' says more\n";
      return uam::exit_code::kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the help, or the error and a hint
    return status == 0 ? uam::exit_code::kOk : uam::exit_code::kBadInput;
  }
  if (parse_only) return uam::exit_code::kOk;

  std::string command_line = "uam";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  for (const cli::Command& c : commands) {
    if (*c.app) return c.run(command_line);
  }
  return uam::exit_code::kOk;
}

}  // namespace uam
