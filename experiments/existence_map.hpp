// `uam map`: existence maps over 2D slices of configuration space, and a Monte-Carlo estimate of
// how often each method exists.
//
// A slice fixes P0 (the unit triangle) and moves the other poses along two parameters (e.g. the
// rotation angle and stretch of G1). Every cell centre is solved by sam, uam-rest, uam-mid or
// bisam and classified (exists / no-real-solution / degenerate / near-branch-point); the
// closed-form criterion of docs/math.md (analysis/existence_criteria.hpp) is evaluated on the
// same poses, its boundary located by bisection on a finer grid and drawn over the heatmap, and
// every cell away from the boundary (its corners agree) must agree with it. A sample of cells is
// confirmed by an independent reference: the Ceres fit for the UAMs, Eigen's matrix logarithm
// followed by the ODE for the SAM.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "experiments/shard.hpp"

namespace uam {

/// The Wilson score interval for k successes in n trials at 95% (z = 1.96).
std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n);

struct MapOptions {
  std::string out_dir = "results/map";
  std::vector<std::string> slices;  // empty: every slice
  int nx = 161, ny = 121;           // cells per axis
  int confirm = 12;                 // cells per (slice, method) sent to a reference
  unsigned seed = 1;
  int threads = 0;  // 0: all cores
  bool quiet = false;
  Shard shard;  // the slices this run maps, dealt round-robin (shard.hpp)
};

struct MonteCarloOptions {
  std::string out_dir = "results/map";
  std::int64_t samples = 0;  // per dimension; 0: no Monte-Carlo run
  std::string distribution = "uniform-vertices";
  unsigned seed = 1;
  int threads = 0;
  bool quiet = false;
  Shard shard;  // the chunks of configurations this run draws (shard.hpp)
};

/// Names and one-line descriptions of the slices.
std::vector<std::pair<std::string, std::string>> map_slices();
/// Names and descriptions of the Monte-Carlo distributions.
std::vector<std::pair<std::string, std::string>> monte_carlo_distributions();

/// Writes map-<slice>.csv, map-<slice>.png/.svg and map.json; returns 0, or 1 when a judged cell
/// disagrees with the criterion or a reference contradicts the solver, 2 on bad options.
/// With a shard: only its slices, and "shard" (with the order of every slice) in map.json.
int run_map(const MapOptions& options, std::ostream& out, std::ostream& err);

/// The files of one unsharded run from the outputs of every shard of a split: map.json in the
/// run's slice order, and each slice's csv, png and svg copied. Returns 0, 1 when a merged
/// slice records a disagreement, 2 when the shards do not form one run, 3 on a write failure.
int merge_map(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
              std::ostream& out, std::ostream& err);

/// Writes monte-carlo.csv / .json: the fraction of configurations where each method exists, in
/// 2D and 3D, with 95% Wilson intervals. Returns 0, or 2 on bad options.
/// With a shard, the counts of its chunks alone, and "shard" in the JSON.
int run_monte_carlo(const MonteCarloOptions& options, std::ostream& out, std::ostream& err);

/// The monte-carlo.csv / .json (and lines) of one unsharded run, from the monte-carlo.json of
/// every shard of a split (0 .. N-1 exactly once, same distribution and seed). Returns 0, 2
/// when the shards do not form one run, 3 when a file cannot be written.
int merge_monte_carlo(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                      std::ostream& out, std::ostream& err);

}  // namespace uam
