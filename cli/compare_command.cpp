// uam compare: every motion side by side on named configurations (experiments/compare.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/compare.hpp"

namespace uam::cli {

Command add_compare_command(CLI::App& app) {
  std::string config_help = "configurations to compare (default: all):";
  for (const auto& n : compare_configuration_names()) config_help += " " + n;
  auto* compare = app.add_subcommand(
      "compare",
      "Every motion (sam, uam-rest, uam-mid, lerp, polar, alexa, bisam, polysam, "
      "polysam-four-point, polyuam, uam-spline, jerk-rest, order-3) side by side on named "
      "configurations: "
      "local-acceleration "
      "constancy, unsteadiness, vertex arc length, speed, curvature, cusps, flips, rigidity, as a "
      "table (stdout, compare.csv, compare.json) and a figure per configuration.");
  auto options = std::make_shared<CompareOptions>();
  compare->add_option("-o,--out", options->out_dir, "results folder")->capture_default_str();
  compare->add_option("--configuration", options->configurations, config_help);
  compare->add_option("--samples", options->samples, "measure samples per smooth piece")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();
  return {compare, [options](const std::string& command_line) {
            return into_results_folder(options->out_dir, command_line,
                                       [&] { return run_compare(*options, std::cout, std::cerr); });
          }};
}

}  // namespace uam::cli
