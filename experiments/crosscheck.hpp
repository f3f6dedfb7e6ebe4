// `uam crosscheck`: a built-in set of configurations (every sampled regime, 2D and 3D, fixed
// seed) through the closed form and each independent reference: the thesis's printed case-1
// formulas (2D uam-rest), Boost.Odeint integration of the closed form's K and V, the Ceres fit
// from its parabola start, Eigen MatrixFunctions, and the MPFR path. One table row per pair:
// cases, existence agreement, worst pose error relative to the configuration's scale, and the
// reference's cost per case.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace uam {

struct CrosscheckOptions {
  int per_regime = 20;  // configurations per regime and dimension
  std::uint64_t seed = 1;
  std::string json_path;       // optional machine-readable report
  bool high_precision = true;  // include the MPFR path (the slowest reference)
  int order_n_every = 1;       // the order-n rows on every K-th configuration (in run order)
};

/// Runs the cross-check, prints the table on `out` and progress on `err`. Returns 0 when every
/// pair agreed (existence and poses within the pair's stated tolerance), 1 otherwise.
int run_crosscheck(const CrosscheckOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
