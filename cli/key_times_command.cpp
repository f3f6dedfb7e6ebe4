// uam key-times: existence of the UAM through three poses over (tau, configuration)
// (experiments/key_time_map.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/key_time_map.hpp"

namespace uam::cli {

Command add_key_times_command(CLI::App& app) {
  auto* keys = app.add_subcommand(
      "key-times",
      "Where uam-mid exists with its middle pose at key time tau, over (tau, theta) for a 2D "
      "family turning by theta: each cell solved by the continued Newton solve and by the "
      "independent Ceres fit, classified by which found a UAM and whether they agree "
      "(key-time-map.csv, .json, .png, .svg).");
  auto options = std::make_shared<KeyTimeMapOptions>();
  keys->add_option("-o,--out", options->out_dir, "results folder")->capture_default_str();
  add_grid_option(keys, "cells", &options->nx, &options->ny);
  return {keys, [options](const std::string& command_line) {
            return into_results_folder(options->out_dir, command_line, [&] {
              return run_key_time_map(*options, std::cout, std::cerr);
            });
          }};
}

}  // namespace uam::cli
