// Runs the `uam` command as a user would: input on stdin, output and exit status captured.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace uam::testing {

struct ProcessResult {
  std::string out;
  int exit_status = -1;
};

/// Runs `command` through the shell with `input` on its standard input.
ProcessResult run_process(const std::string& command, const std::string& input);

/// The JSON value of each line of `out` (a `uam eval` answer stream).
std::vector<nlohmann::json> json_lines(const std::string& out);

/// Path of the built `uam` binary (set by CMake).
std::string uam_binary();

}  // namespace uam::testing
