// uam map: existence maps over slices of configuration space, or Monte-Carlo existence
// frequencies (experiments/existence_map.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/existence_map.hpp"
#include "io/output.hpp"

namespace uam::cli {
namespace {

struct MapArguments {
  MapOptions map;
  MonteCarloOptions monte_carlo;
};

}  // namespace

Command add_map_command(CLI::App& app) {
  std::string slice_help = "slices to map (default: all):";
  for (const auto& [name, what] : map_slices()) slice_help += "\n  " + name + ": " + what;
  std::string dist_help = "distribution of the Monte-Carlo configurations:";
  for (const auto& [name, what] : monte_carlo_distributions())
    dist_help += "\n  " + name + ": " + what;
  auto* map = app.add_subcommand(
      "map",
      "Existence maps: over 2D slices of configuration space, classify every cell for sam, "
      "uam-rest, uam-mid and bisam (exists / another-branch: only off the principal one / "
      "no-real-solution / degenerate / near-branch-point), "
      "draw the analytic boundary of docs/math.md over the heatmap, check every cell away from the "
      "boundary against it and confirm a sample with the Ceres / ODE references. Writes "
      "map-<slice>.csv, .png, .svg and map.json; exit 1 if a cell disagrees.\n"
      "With --monte-carlo N: instead, the fraction of N random configurations (2D and 3D) where "
      "each method has no real solution, with 95% confidence intervals (monte-carlo.csv/json).");
  auto a = std::make_shared<MapArguments>();
  map->add_option("-o,--out", a->map.out_dir, "results folder")->capture_default_str();
  map->add_option("--slice", a->map.slices, slice_help);
  add_grid_option(map, "cells", &a->map.nx, &a->map.ny);
  map->add_option("--confirm", a->map.confirm,
                  "cells per slice and method confirmed by a reference")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  map->add_option("--seed", a->map.seed, "random seed (reference cells, Monte-Carlo)")
      ->capture_default_str();
  map->add_option("--threads", a->map.threads, "worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  map->add_option("--monte-carlo", a->monte_carlo.samples,
                  "run the Monte-Carlo mode on N configurations per dimension")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  map->add_option("--distribution", a->monte_carlo.distribution, dist_help)->capture_default_str();
  add_shard_option(map,
                   "I/N: run shard I of N (0 <= I < N) of this run, for a job array: the slices "
                   "dealt round-robin, or with --monte-carlo the chunks of configurations; "
                   "`uam merge` combines the N outputs",
                   &a->map.shard);
  map->add_flag("-q,--quiet", a->map.quiet, "no progress lines on stderr");
  return {map, [a](const std::string& command_line) {
            return into_results_folder(a->map.out_dir, command_line, [&] {
              if (a->monte_carlo.samples > 0) {
                MonteCarloOptions& mc = a->monte_carlo;
                mc.out_dir = a->map.out_dir;
                mc.seed = a->map.seed;
                mc.threads = a->map.threads;
                mc.quiet = a->map.quiet;
                mc.shard = a->map.shard;
                return run_monte_carlo(mc, std::cout, std::cerr);
              }
              return run_map(a->map, std::cout, std::cerr);
            });
          }};
}

}  // namespace uam::cli
