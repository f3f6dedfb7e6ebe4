// uam experiments: the default experiment set, the README's main command
// (experiments/default_set.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/default_set.hpp"

namespace uam::cli {

Command add_experiments_command(CLI::App& app) {
  auto* experiments = app.add_subcommand(
      "experiments",
      "The default experiment set (the README's main command): existence maps and Monte-Carlo "
      "frequencies (map/), the property suite (check.txt), every motion compared (compare/), the "
      "thesis's figures (figures/) and trajectories (demo/), with index.md saying where to look. "
      "Exit 1 if a check fails.");
  auto a = std::make_shared<ExperimentSetOptions>();
  experiments->add_option("-o,--out", a->out_dir, "results folder")->capture_default_str();
  experiments
      ->add_option("--monte-carlo", a->monte_carlo,
                   "Monte-Carlo configurations per dimension and distribution")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str();
  experiments
      ->add_option("--check-configurations", a->check_configurations,
                   "property-suite configurations per regime")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  add_grid_option(experiments, "existence-map cells", &a->map_nx, &a->map_ny);
  experiments->add_flag("-q,--quiet", a->quiet, "no progress lines on stderr");
  return {experiments, [a](const std::string& command_line) {
            return into_results_folder(a->out_dir, command_line, [&] {
              return run_experiment_set(*a, std::cout, std::cerr);
            });
          }};
}

}  // namespace uam::cli
