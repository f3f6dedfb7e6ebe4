// `uam`: the command line (cli/command_line.hpp), with the two failures no command
// answers itself: memory exhausted outside a per-line answer, and a report that did not reach
// stdout.
#include <cstdio>
#include <iostream>
#include <new>

#include "cli/command_line.hpp"
#include "io/output.hpp"

int main(int argc, char** argv) {
  int status = uam::exit_code::kOk;
  try {
    status = uam::run_command_line(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("uam: out of memory\n", stderr);
    return uam::exit_code::kOutOfMemory;
  }
  // A report that did not reach stdout (a full device, a closed pipe) is a failed run.
  std::cout.flush();
  if (!std::cout && status != uam::exit_code::kIoError) {
    std::fputs("uam: writing to stdout failed\n", stderr);
    return uam::exit_code::kIoError;
  }
  return status;
}
