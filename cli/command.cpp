#include "cli/command.hpp"

#include <iostream>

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

}  // namespace uam::cli
