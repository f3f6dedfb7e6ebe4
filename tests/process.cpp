#include "tests/process.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace uam::testing {

ProcessResult run_process(const std::string& command, const std::string& input) {
  namespace fs = std::filesystem;
  const fs::path in = fs::temp_directory_path() /
                      ("uam-test-input-" + std::to_string(std::random_device{}()) + ".jsonl");
  {
    std::ofstream f(in);
    f << input;
  }
  ProcessResult r;
  FILE* pipe = popen((command + " < '" + in.string() + "'").c_str(), "r");
  if (!pipe) return r;
  char buf[65536];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  fs::remove(in);
  return r;
}

std::vector<nlohmann::json> json_lines(const std::string& out) {
  std::vector<nlohmann::json> v;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) v.push_back(nlohmann::json::parse(line));
  return v;
}

std::string uam_binary() { return UAM_BINARY; }

}  // namespace uam::testing
