// uam experiments: the default experiment set, the README's main command
// (experiments/default_set.hpp).
#include <iostream>
#include <memory>
#include <vector>

#include "cli/command.hpp"
#include "experiments/default_set.hpp"

namespace uam::cli {
namespace {

struct ExperimentsArguments {
  ExperimentSetOptions options;
  std::vector<int> grid;
};

}  // namespace

Command add_experiments_command(CLI::App& app) {
  auto* experiments = app.add_subcommand(
      "experiments",
      "The default experiment set (the README's main command): existence maps and Monte-Carlo "
      "frequencies (map/), the property suite (check.txt), every motion compared (compare/), the "
      "thesis's figures (figures/) and trajectories (demo/), with index.md saying where to look. "
      "Exit 1 if a check fails.");
  auto a = std::make_shared<ExperimentsArguments>();
  experiments->add_option("-o,--out", a->options.out_dir, "results folder")->capture_default_str();
  experiments
      ->add_option("--monte-carlo", a->options.monte_carlo,
                   "Monte-Carlo configurations per dimension and distribution")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str();
  experiments
      ->add_option("--check-configurations", a->options.check_configurations,
                   "property-suite configurations per regime")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  experiments
      ->add_option("--grid", a->grid,
                   "existence-map cells along x and y (default 161 121, at most 1000 each)")
      ->expected(2)
      ->check(CLI::Range(4, 1000));
  experiments->add_flag("-q,--quiet", a->options.quiet, "no progress lines on stderr");
  return {experiments, [a](const std::string& command_line) {
            if (a->grid.size() == 2) a->options.map_nx = a->grid[0], a->options.map_ny = a->grid[1];
            return into_results_folder(a->options.out_dir, command_line, [&] {
              return run_experiment_set(a->options, std::cout, std::cerr);
            });
          }};
}

}  // namespace uam::cli
