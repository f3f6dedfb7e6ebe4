// `uam merge --out DIR SHARD_DIR...`: the outputs of the N shards of one run (`--shard I/N`,
// shard.hpp) combined into the files that the unsharded run writes.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace uam {

/// Each shard folder holds the outputs of one shard: map.json (and its slices' files) of
/// `uam map --shard`, monte-carlo.json of `uam map --monte-carlo --shard`, or stress.json of
/// `uam check --stress --shard --json SHARD_DIR/stress.json`. Every kind the first folder holds
/// is merged into out_dir. Returns the merged run's status (0, or 1 when it records a failed
/// check), 2 when the shards do not form one run, 3 when a file cannot be written.
int run_merge(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
              std::ostream& out, std::ostream& err);

}  // namespace uam
