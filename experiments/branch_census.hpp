// How many real UAMs pass through the same poses (solver/branches.hpp; docs/math.md, "Every
// real UAM"), over random configurations of two distributions in 2D and 3D:
//   uniform:     every pose a random well-shaped pose in [-1, 1]^D (testing/sampling.hpp);
//   near-rigid:  P1 (and Pm) a rigid motion of P0 (a rotation by an angle uniform in
//                [0, 2 pi) about a random axis, a random translation), each vertex moved by
//                N(0, 0.05^2): frames that turn anywhere up to a full turn.
// For uam-rest and uam-mid it counts the real UAMs below the default bound, whether the principal
// one exists, and where it does not, whether another does (as a fraction with its 95% Wilson
// interval). It also draws several UAMs through the same three poses.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace uam {

struct BranchCensusOptions {
  std::string out_dir = "results/branches";
  std::int64_t configurations = 2000;  // per dimension, distribution and method
  unsigned seed = 20261221;
};

/// Writes census.csv (a row per configuration and method), census.json (the histograms and
/// fractions) and several-uams.png / .svg; prints a summary. 0 on success, 3 on a write failure.
int run_branch_census(const BranchCensusOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
