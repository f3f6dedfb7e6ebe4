// uam demo: built-in configurations through every method (experiments/demo.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/demo.hpp"

namespace uam::cli {

Command add_demo_command(CLI::App& app) {
  auto* demo = app.add_subcommand(
      "demo",
      "Run built-in configurations through sam, uam-rest and uam-mid; write CSV, JSON "
      "and PNG/SVG figures to the results folder.");
  auto options = std::make_shared<DemoOptions>();
  demo->add_option("-o,--out", options->out_dir, "results folder")->capture_default_str();
  demo->add_option("-n,--frames", options->frames, "frames sampled per motion")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  return {demo, [options](const std::string& command_line) {
            return into_results_folder(options->out_dir, command_line,
                                       [&] { return run_demo(*options, std::cout, std::cerr); });
          }};
}

}  // namespace uam::cli
