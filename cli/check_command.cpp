// uam check: the property suite (experiments/property_suite.hpp), or with --stress the
// robustness run (experiments/stress.hpp).
#include <iostream>
#include <memory>

#include "cli/command.hpp"
#include "experiments/property_suite.hpp"
#include "experiments/stress.hpp"
#include "io/output.hpp"

namespace uam::cli {
namespace {

struct CheckArguments {
  StressOptions stress;
  PropertyOptions properties;
};

int run_check_command(CheckArguments& a, const std::string& command_line) {
  a.stress.quiet = a.properties.quiet;
  if (a.stress.configurations > 0) return run_stress(a.stress, std::cout, std::cerr);
  if (a.stress.replay >= 0) {
    std::cerr << "uam check: --replay needs --stress\n";
    return exit_code::kBadInput;
  }
  a.properties.seed = static_cast<unsigned>(a.stress.seed);
  a.properties.json_path = a.stress.json_path;
  if (a.properties.out_dir.empty()) return run_check(a.properties, std::cout, std::cerr);
  return into_results_folder(a.properties.out_dir, command_line,
                             [&] { return run_check(a.properties, std::cout, std::cerr); });
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto* check = app.add_subcommand(
      "check",
      "Property suite (default): the thesis's claims on N random configurations per sampling "
      "regime (fixed seed) and named adversarial sets, for sam, uam-rest, uam-mid and, measured "
      "alongside, every comparison motion: boundary conditions, constant local acceleration, "
      "zero unsteadiness, affine invariance, reversibility, SAM = UAM at the SAM's midpoint, "
      "rigid/similar inputs, flips, cusps, and the SAM of rigid 3D poses against the screw "
      "motion. Prints a table with worst values; exit 1 if a claimed property fails.\n"
      "--stress N: instead, robustness on N random configurations in every regime and at "
      "every scale (1e-300 .. 1e300), near branch points and degenerate poses, through "
      "every method; fails (exit 1) on a crash-free but wrong answer: NaN/Inf, a "
      "non-existence without reason, or boundary poses missed beyond tolerance.");
  auto a = std::make_shared<CheckArguments>();
  a->stress.configurations = 0;
  check
      ->add_option("-n,--configurations", a->properties.configurations,
                   "property suite: configurations per sampling regime and dimension")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  check
      ->add_option("--stress", a->stress.configurations, "run the stress check on N configurations")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  check->add_option("--seed", a->stress.seed, "random seed")->capture_default_str();
  check
      ->add_option("--comparison-every", a->stress.comparison_every,
                   "with --stress: the comparison motions (uam-spline, order-3, jerk-rest, ...) "
                   "on one scale-ratio configuration in K (1: on all of them; each costs ~22 ms "
                   "of a core, over 300x the rest of a configuration)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str();
  check->add_option("--threads", a->stress.threads, "worker threads of --stress (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  check->add_option("--json", a->stress.json_path, "also write the report as JSON to this file");
  check
      ->add_option("--replay", a->stress.replay,
                   "with --stress: print configuration INDEX of the run as `uam eval` lines "
                   "(one per method) instead of running")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  check->add_option("-o,--out", a->properties.out_dir,
                    "property suite: also write check.csv, check.json and check.png/.svg here");
  const CLI::Option* shard = add_shard_option(
      check,
      "with --stress: I/N, check shard I of N (0 <= I < N) of the run, a contiguous block of "
      "configurations, into --json FILE; `uam merge` combines the N",
      &a->stress.shard);
  check->add_flag("-q,--quiet", a->properties.quiet, "no progress lines on stderr");
  return {check, [a, shard](const std::string& command_line) {
            if (shard->count() > 0 && a->stress.configurations == 0) {
              std::cerr << "uam check: --shard needs --stress\n";
              return static_cast<int>(exit_code::kBadInput);
            }
            return run_check_command(*a, command_line);
          }};
}

}  // namespace uam::cli
