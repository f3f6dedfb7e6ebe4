// uam eval: JSON Lines cases in, one answer per line out (include/uam/eval.hpp).
#include <sys/stat.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <uam/engine.hpp>
#include <uam/eval.hpp>

#include "cli/command.hpp"
#include "io/output.hpp"

namespace uam::cli {
namespace {

struct EvalFiles {
  std::string input = "-", output = "-";
};

int run_eval_command(const EvalFiles& files) {
  std::ifstream fin;
  OutputFile fout;
  std::istream* in = &std::cin;
  std::ostream* out = &std::cout;
  std::string error;
  struct stat st {};
  const bool stdin_is_folder = files.input == "-" && ::fstat(0, &st) == 0 && S_ISDIR(st.st_mode);
  if (stdin_is_folder || (files.input != "-" && is_folder(files.input))) {
    std::cerr << "uam eval: the input " << (stdin_is_folder ? "(stdin)" : "'" + files.input + "'")
              << " is a folder, not a file of JSON lines\n";
    return exit_code::kBadInput;
  }
  if (files.input != "-" && files.output != "-" && same_file(files.input, files.output)) {
    std::cerr << "uam eval: --output '" << files.output << "' is the input file '" << files.input
              << "'; writing it would destroy the cases before they are read\n";
    return exit_code::kBadInput;
  }
  if (files.input != "-") {
    fin.open(files.input, std::ios::binary);
    if (!fin) {
      std::cerr << "uam eval: cannot open input file '" << files.input << "'\n";
      return exit_code::kIoError;
    }
    in = &fin;
  }
  if (files.output != "-") {
    if (!fout.open(files.output, &error)) {
      std::cerr << "uam eval: " << error << "\n";
      return exit_code::kIoError;
    }
    out = &fout.stream();
  }
  std::ios::sync_with_stdio(false);
  const EvalSummary s = run_eval(*in, *out);
  if (s.read_failed) {
    std::cerr << "uam eval: reading the cases failed after " << s.lines << " lines\n";
    return exit_code::kIoError;
  }
  if (s.write_failed || (files.output != "-" && !fout.commit(&error))) {
    std::cerr << "uam eval: writing the answers failed after " << s.lines << " lines"
              << (error.empty() ? "" : ": " + error) << "\n";
    return exit_code::kIoError;
  }
  return s.invalid > 0 ? exit_code::kBadInput : exit_code::kOk;
}

}  // namespace

Command add_eval_command(CLI::App& app) {
  std::string methods_text;
  for (const MethodInfo& m : methods()) {
    const std::string poses = m.max_poses < 0 ? std::to_string(m.min_poses) + " or more"
                              : m.min_poses == m.max_poses ? std::to_string(m.min_poses)
                                                           : std::to_string(m.min_poses) + " to " +
                                                                 std::to_string(m.max_poses);
    methods_text += "  " + m.name + " (" + poses + " poses): " + m.summary + "\n";
  }
  auto* eval = app.add_subcommand(
      "eval",
      "Read JSON Lines cases on stdin, write one JSON answer per line on stdout (README, "
      "\"uam eval\").\n"
      "Case: {\"id\": ..., \"method\": ..., \"poses\": [P0, ..., Pn], \"times\": [t, ...]}, and "
      "where the method takes them \"key_times\": [t0, ..., tn] (uam-mid, uam-spline, order-3), "
      "\"order\": n (order-n-rest, 1 to 6), \"branches\": \"all\" (uam-rest, uam-mid, order-3: "
      "every real motion found) with \"bound\", \"solver\": \"matfun\".\nMethods:\n" +
          methods_text +
          "Exit status: 0 when every line was valid, 2 when any was not, 3 when the input could "
          "not be read or the answers not written.");
  auto files = std::make_shared<EvalFiles>();
  eval->add_option("-i,--input", files->input, "input file ('-': stdin)")->capture_default_str();
  eval->add_option("-o,--output", files->output, "output file ('-': stdout)")
      ->capture_default_str();
  return {eval, [files](const std::string&) { return run_eval_command(*files); }};
}

}  // namespace uam::cli
