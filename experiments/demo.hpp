// `uam demo`: the default experiment until the experiment drivers land.
#pragma once

#include <iosfwd>
#include <string>

namespace uam {

struct DemoOptions {
  std::string out_dir = "results";
  int frames = 65;
};

/// Solves the built-in configurations with every method and writes, under out_dir:
/// trajectories.csv (vertex positions, velocities and accelerations over t), summary.json
/// (existence, K, V, boundary errors per case), figures/<configuration>.svg (vertex trails and
/// pose snapshots of SAM, UAM from rest and UAM through the midpoint). Returns the exit status.
int run_demo(const DemoOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
