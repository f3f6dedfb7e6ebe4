// `uam experiments`: the default experiment set behind the README's main command. Runs, into one
// results folder: the existence maps and a Monte-Carlo estimate (map/), the property suite
// (check.txt, check.json), the comparison of every motion (compare/), the thesis's figures
// (figures/), the trajectories of the built-in configurations (demo/) and shapes carried by
// the motions (animate/), then writes index.md
// saying where to look.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace uam {

struct ExperimentSetOptions {
  std::string out_dir = "results";
  std::int64_t monte_carlo = 20000;  // configurations per dimension and distribution
  int check_configurations = 40;
  int map_nx = 161, map_ny = 121;  // existence-map cells per axis
  bool quiet = false;
};

/// 0 when every part ran and every check passed; 1 when a check failed (its results are still
/// written); 2 on a write failure.
int run_experiment_set(const ExperimentSetOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
