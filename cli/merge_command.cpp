// uam merge: shard outputs into the files of one unsharded run (experiments/merge.hpp).
#include <iostream>
#include <memory>
#include <vector>

#include "cli/command.hpp"
#include "experiments/merge.hpp"

namespace uam::cli {
namespace {

struct MergeArguments {
  std::string out_dir;
  std::vector<std::string> shard_dirs;
};

}  // namespace

Command add_merge_command(CLI::App& app) {
  auto* merge = app.add_subcommand(
      "merge",
      "Combine the outputs of the N shards of one run (uam map --shard I/N, uam map "
      "--monte-carlo M --shard I/N, uam check --stress M --shard I/N --json DIR/stress.json) "
      "into the files that the unsharded run writes. Every shard 0/N .. N-1/N must be given "
      "once; exit 2 otherwise, 1 if the merged run records a failed check.");
  auto a = std::make_shared<MergeArguments>();
  merge->add_option("-o,--out", a->out_dir, "folder for the merged files")->required();
  merge->add_option("shards", a->shard_dirs, "the shards' output folders")->required();
  return {merge, [a](const std::string& command_line) {
            return into_results_folder(a->out_dir, command_line, [&] {
              return run_merge(a->shard_dirs, a->out_dir, std::cout, std::cerr);
            });
          }};
}

}  // namespace uam::cli
