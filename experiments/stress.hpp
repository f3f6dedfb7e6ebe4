// `uam check --stress N`: N random configurations in every regime and at every scale, each through
// sam, uam-rest and uam-mid, checking that nothing crashes, no existing motion yields NaN or Inf,
// every non-existence carries a reason and a message, and the given poses are reproduced.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/shard.hpp"

namespace uam {

struct StressOptions {
  std::int64_t configurations = 100000;
  std::uint64_t seed = 1;
  int threads = 0;           // 0: all cores
  std::string json_path;     // optional machine-readable report
  std::int64_t replay = -1;  // >= 0: print configuration `replay` as `uam eval` lines instead
  bool quiet = false;        // no progress lines
  Shard shard;               // the block of configuration indices this run checks (shard.hpp)
  // The comparison motions (uam-spline, order-3, jerk-rest, ...) on one scale-ratio
  // configuration in this many: they cost ~22 ms of a core a configuration, over 300x the rest
  // of a configuration's checks.
  std::int64_t comparison_every = kDefaultComparisonEvery;
  static constexpr std::int64_t kDefaultComparisonEvery = 128;
};

/// Runs the stress test, prints a table per family (cases, motions, failures, worst boundary
/// error against its tolerance) and progress on `err`. Returns 0 when every check passed, 1
/// otherwise.
/// With a shard: its block of indices alone, written to json_path (required) with what
/// merge_stress needs; the decline budget is then judged by the merge.
int run_stress(const StressOptions& options, std::ostream& out, std::ostream& err);

/// The report of one unsharded run from the JSON of every shard of a split (0 .. N-1 exactly
/// once, same seed): the same table, verdict and JSON (to json_path, if not empty), with the
/// shards' seconds summed. Returns 0 or 1 as run_stress, 2 when the shards do not form one run.
int merge_stress(const std::vector<std::string>& shard_jsons, const std::string& json_path,
                 std::ostream& out, std::ostream& err);

}  // namespace uam
