// Fuzz target: the command line parser (cli/command_line.hpp), on argument lists an
// input chooses (NUL-separated, after "uam"), parsed but not run. Invariant beyond "no crash,
// no sanitizer finding, no uncaught exception": the status is 0 (a valid command line, or
// --help) or 2 (a usage error), never CLI11's own codes.
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include "cli/command_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kMaxArguments = 16;
  std::vector<std::string> args = {"uam"};
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < kMaxArguments; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty() && args.size() < kMaxArguments) args.push_back(current);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  // The help and error texts go nowhere: a minute of them would fill the log with gigabytes.
  struct Discard : std::streambuf {
    int overflow(int c) override { return c; }
  } discard;
  std::streambuf* const out = std::cout.rdbuf(&discard);
  std::streambuf* const err = std::cerr.rdbuf(&discard);
  const int status = uam::run_command_line(static_cast<int>(argv.size()), argv.data(), true);
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
  if (status != 0 && status != 2) __builtin_trap();
  return 0;
}
