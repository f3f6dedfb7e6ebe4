// `uam check --stress N`: N random configurations in every regime and at every scale, each through
// sam, uam-rest and uam-mid, checking that nothing crashes, no existing motion yields NaN or Inf,
// every non-existence carries a reason and a message, and the given poses are reproduced.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace uam {

struct StressOptions {
  std::int64_t configurations = 100000;
  std::uint64_t seed = 1;
  int threads = 0;           // 0: all cores
  std::string json_path;     // optional machine-readable report
  std::int64_t replay = -1;  // >= 0: print configuration `replay` as `uam eval` lines instead
  bool quiet = false;        // no progress lines
};

/// Runs the stress test, prints a table per family (cases, motions, failures, worst boundary
/// error against its tolerance) and progress on `err`. Returns 0 when every check passed, 1
/// otherwise.
int run_stress(const StressOptions& options, std::ostream& out, std::ostream& err);

}  // namespace uam
