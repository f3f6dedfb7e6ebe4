#include "cli/command.hpp"

#include <iostream>
#include <optional>
#include <vector>

#include "io/output.hpp"

namespace uam::cli {

int into_results_folder(const std::string& folder, const std::string& command_line,
                        const std::function<int()>& body) {
  ResultsRun run(folder, command_line, std::cerr);
  const int status = body();
  if (status == exit_code::kIoError) return status;
  std::string error;
  if (!run.finish(&error)) {
    std::cerr << "uam: " << error << "\n";
    return exit_code::kIoError;
  }
  return status;
}

CLI::Option* add_grid_option(CLI::App* app, const std::string& cells, int* nx, int* ny) {
  const std::string help = cells + " along x and y (default " + std::to_string(*nx) + " " +
                           std::to_string(*ny) + ", at most 1000 each)";
  return app
      ->add_option_function<std::vector<int>>(
          "--grid",
          [nx, ny](const std::vector<int>& n) {
            *nx = n[0];
            *ny = n[1];
          },
          help)
      ->expected(2)
      ->check(CLI::Range(4, 1000));
}

CLI::Option* add_shard_option(CLI::App* app, const std::string& help, Shard* shard) {
  return app->add_option_function<std::string>(
      "--shard",
      [shard](const std::string& text) {
        const std::optional<Shard> parsed = parse_shard(text);
        if (!parsed)
          throw CLI::ValidationError("--shard", "'" + text + "' is not I/N with 0 <= I < N <= " +
                                                    std::to_string(kMaxShards));
        *shard = *parsed;
      },
      help);
}

}  // namespace uam::cli
