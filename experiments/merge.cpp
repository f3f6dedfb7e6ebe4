#include "experiments/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>

#include "experiments/existence_map.hpp"
#include "experiments/stress.hpp"
#include "io/output.hpp"

namespace uam {

int run_merge(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
              std::ostream& out, std::ostream& err) {
  if (shard_dirs.empty()) {
    err << "uam merge: no shard folders given\n";
    return exit_code::kBadInput;
  }
  const std::string& first = shard_dirs.front();
  auto holds = [&](const char* file) { return std::filesystem::exists(first + "/" + file); };
  int status = exit_code::kOk;
  bool merged_any = false;
  // The worst status wins: a write failure over bad shards over a failed check.
  auto keep = [&](int s) {
    merged_any = true;
    status = std::max(status, s);
  };
  if (holds("map.json")) keep(merge_map(shard_dirs, out_dir, out, err));
  if (holds("monte-carlo.json")) keep(merge_monte_carlo(shard_dirs, out_dir, out, err));
  if (holds("stress.json")) {
    std::vector<std::string> jsons;
    for (const std::string& dir : shard_dirs) jsons.push_back(dir + "/stress.json");
    keep(merge_stress(jsons, out_dir + "/stress.json", out, err));
  }
  if (!merged_any) {
    err << "uam merge: " << first
        << " holds no shard output (map.json, monte-carlo.json or stress.json)\n";
    return exit_code::kBadInput;
  }
  return status;
}

}  // namespace uam
