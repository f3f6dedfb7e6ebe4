// uam crosscheck: the closed form against every independent reference
// (experiments/crosscheck.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/crosscheck.hpp"

namespace uam::cli {

Command add_crosscheck_command(CLI::App& app) {
  auto* crosscheck = app.add_subcommand(
      "crosscheck",
      "Run built-in configurations (every regime, 2D and 3D, fixed seed) through the closed "
      "form and each independent reference: the thesis's printed formulas, Boost.Odeint, the "
      "Ceres fit, Eigen MatrixFunctions and MPFR, and jerk-rest and order-3 through odeint, "
      "Ceres and MPFR. Prints a table per pair (existence agreement, worst pose error, cost per "
      "case); exit 1 if any pair disagrees.");
  auto options = std::make_shared<CrosscheckOptions>();
  crosscheck
      ->add_option("-n,--per-regime", options->per_regime,
                   "configurations per family (sampled regime or structured map) and dimension")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  crosscheck->add_option("--seed", options->seed, "random seed")->capture_default_str();
  crosscheck->add_option("--json", options->json_path,
                         "also write the report as JSON to this file");
  crosscheck->add_flag(
      "--no-mpfr", [options](std::int64_t) { options->high_precision = false; },
      "leave out the MPFR path (the slowest reference)");
  crosscheck
      ->add_option("--order-n-every", options->order_n_every,
                   "check jerk-rest and order-3 on every K-th configuration, counted over every "
                   "family and dimension in run order (their Ceres fits cost ~100 ms a case)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  return {crosscheck,
          [options](const std::string&) { return run_crosscheck(*options, std::cout, std::cerr); }};
}

}  // namespace uam::cli
