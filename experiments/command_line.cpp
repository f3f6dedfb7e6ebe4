#include "experiments/command_line.hpp"

#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <new>

#include "experiments/compare.hpp"
#include "experiments/crosscheck.hpp"
#include "experiments/default_set.hpp"
#include "experiments/demo.hpp"
#include "experiments/eval.hpp"
#include "experiments/existence_map.hpp"
#include "experiments/figures.hpp"
#include "experiments/output.hpp"
#include "experiments/property_suite.hpp"
#include "experiments/stress.hpp"

namespace uam {

int run_command_line(int argc, const char* const* argv, bool parse_only) {
  CLI::App app{
      "uam: steady (SAM) and uniformly accelerated (UAM) affine motions in closed form.\n"
      "Run 'uam <command> --help' for the options of a command."};
  app.require_subcommand(1);

  auto* eval = app.add_subcommand(
      "eval",
      "Read JSON Lines cases on stdin, write one JSON answer per line on stdout.\n"
      "Case: {\"id\": ..., \"method\": \"sam\"|\"uam-rest\"|\"uam-mid\", \"poses\": [P0, (Pm,) P1],"
      " \"times\": [t, ...]}\nExit status: 0 when every line was valid, 2 when any was not, "
      "3 when the input could not be read or the answers not written.");
  std::string eval_input = "-", eval_output = "-";
  eval->add_option("-i,--input", eval_input, "input file ('-': stdin)")->capture_default_str();
  eval->add_option("-o,--output", eval_output, "output file ('-': stdout)")->capture_default_str();

  auto* demo = app.add_subcommand(
      "demo",
      "Run built-in configurations through sam, uam-rest and uam-mid; write CSV, JSON "
      "and SVG figures to the results folder.");
  uam::DemoOptions demo_options;
  demo->add_option("-o,--out", demo_options.out_dir, "results folder")->capture_default_str();
  demo->add_option("-n,--frames", demo_options.frames, "frames sampled per motion")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();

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
  uam::StressOptions stress;
  stress.configurations = 0;
  uam::PropertyOptions properties;
  check
      ->add_option("-n,--configurations", properties.configurations,
                   "property suite: configurations per sampling regime and dimension")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  check->add_option("--stress", stress.configurations, "run the stress check on N configurations")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  check->add_option("--seed", stress.seed, "random seed")->capture_default_str();
  check->add_option("--threads", stress.threads, "worker threads of --stress (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  check->add_option("--json", stress.json_path, "also write the report as JSON to this file");
  check
      ->add_option("--replay", stress.replay,
                   "with --stress: print configuration INDEX of the run as `uam eval` lines "
                   "(one per method) instead of running")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  check->add_option("-o,--out", properties.out_dir,
                    "property suite: also write check.csv, check.json and check.png/.svg here");
  check->add_flag("-q,--quiet", properties.quiet, "no progress lines on stderr");

  auto* crosscheck = app.add_subcommand(
      "crosscheck",
      "Run built-in configurations (every regime, 2D and 3D, fixed seed) through the closed "
      "form and each independent reference: the thesis's printed formulas, Boost.Odeint, the "
      "Ceres fit, Eigen MatrixFunctions and MPFR. Prints a table per pair (existence "
      "agreement, worst pose error, cost per case); exit 1 if any pair disagrees.");
  uam::CrosscheckOptions cross;
  crosscheck
      ->add_option("-n,--per-regime", cross.per_regime,
                   "configurations per family (sampled regime or structured map) and dimension")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  crosscheck->add_option("--seed", cross.seed, "random seed")->capture_default_str();
  crosscheck->add_option("--json", cross.json_path, "also write the report as JSON to this file");
  crosscheck->add_flag(
      "--no-mpfr", [&](std::int64_t) { cross.high_precision = false; },
      "leave out the MPFR path (the slowest reference)");

  std::string slice_help = "slices to map (default: all):";
  for (const auto& [name, what] : uam::map_slices()) slice_help += "\n  " + name + ": " + what;
  std::string dist_help = "distribution of the Monte-Carlo configurations:";
  for (const auto& [name, what] : uam::monte_carlo_distributions())
    dist_help += "\n  " + name + ": " + what;
  auto* map = app.add_subcommand(
      "map",
      "Existence maps: over 2D slices of configuration space, classify every cell for sam, "
      "uam-rest, uam-mid and bisam (exists / no-real-solution / degenerate / near-branch-point), "
      "draw the analytic boundary of docs/math.md over the heatmap, check every cell away from the "
      "boundary against it and confirm a sample with the Ceres / ODE references. Writes "
      "map-<slice>.csv, .png, .svg and map.json; exit 1 if a cell disagrees.\n"
      "With --monte-carlo N: instead, the fraction of N random configurations (2D and 3D) where "
      "each method has no real solution, with 95% confidence intervals (monte-carlo.csv/json).");
  uam::MapOptions map_options;
  uam::MonteCarloOptions mc_options;
  std::vector<int> grid;
  map->add_option("-o,--out", map_options.out_dir, "results folder")->capture_default_str();
  map->add_option("--slice", map_options.slices, slice_help);
  map->add_option("--grid", grid, "cells along x and y (default 161 121, at most 1000 each)")
      ->expected(2)
      ->check(CLI::Range(4, 1000));
  map->add_option("--confirm", map_options.confirm,
                  "cells per slice and method confirmed by a reference")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  map->add_option("--seed", map_options.seed, "random seed (reference cells, Monte-Carlo)")
      ->capture_default_str();
  map->add_option("--threads", map_options.threads, "worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  map->add_option("--monte-carlo", mc_options.samples,
                  "run the Monte-Carlo mode on N configurations per dimension")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40));
  map->add_option("--distribution", mc_options.distribution, dist_help)->capture_default_str();
  map->add_flag("-q,--quiet", map_options.quiet, "no progress lines on stderr");

  std::string config_help = "configurations to compare (default: all):";
  for (const auto& n : uam::compare_configuration_names()) config_help += " " + n;
  auto* compare = app.add_subcommand(
      "compare",
      "Every motion (sam, uam-rest, uam-mid, lerp, polar, alexa, bisam, polysam, "
      "polysam-four-point, polyuam) side by side on named configurations: local-acceleration "
      "constancy, unsteadiness, vertex arc length, speed, curvature, cusps, flips, rigidity, as a "
      "table (stdout, compare.csv, compare.json) and a figure per configuration.");
  uam::CompareOptions compare_options;
  compare->add_option("-o,--out", compare_options.out_dir, "results folder")->capture_default_str();
  compare->add_option("--configuration", compare_options.configurations, config_help);
  compare->add_option("--samples", compare_options.samples, "measure samples per smooth piece")
      ->check(CLI::Range(8, 100000))
      ->capture_default_str();

  std::string figure_help = "figures to draw (default: all):";
  for (const auto& [name, title] : uam::figure_list()) figure_help += "\n  " + name + ": " + title;
  auto* figure = app.add_subcommand(
      "figure",
      "Draw the thesis's figures (3.4, 3.7, 3.8, 3.11, 3.14-3.17, 4.3/4.4, 6.2) and a 3D "
      "side-by-side from built-in configurations, as PNG and SVG with measured captions "
      "(figures.json).");
  uam::FigureOptions figure_options;
  figure->add_option("-o,--out", figure_options.out_dir, "figures folder")->capture_default_str();
  figure->add_option("--only", figure_options.only, figure_help);

  auto* experiments = app.add_subcommand(
      "experiments",
      "The default experiment set (the README's main command): existence maps and Monte-Carlo "
      "frequencies (map/), the property suite (check.txt), every motion compared (compare/), the "
      "thesis's figures (figures/) and trajectories (demo/), with index.md saying where to look. "
      "Exit 1 if a check fails.");
  uam::ExperimentSetOptions set_options;
  experiments->add_option("-o,--out", set_options.out_dir, "results folder")->capture_default_str();
  experiments
      ->add_option("--monte-carlo", set_options.monte_carlo,
                   "Monte-Carlo configurations per dimension and distribution")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1} << 40))
      ->capture_default_str();
  experiments
      ->add_option("--check-configurations", set_options.check_configurations,
                   "property-suite configurations per regime")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  std::vector<int> set_grid;
  experiments
      ->add_option("--grid", set_grid,
                   "existence-map cells along x and y (default 161 121, at most 1000 each)")
      ->expected(2)
      ->check(CLI::Range(4, 1000));
  experiments->add_flag("-q,--quiet", set_options.quiet, "no progress lines on stderr");

  app.footer(
      "Exit status: 0 ok; 1 a check, map cell or cross-check pair failed; 2 bad usage or invalid "
      "input; 3 a file or stdout could not be read or written; 4 out of memory.");
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += " " + sub->get_name();
    }
    if (!known) {
      std::cerr << "uam: unknown command '" << argv[1] << "' (commands:" << names
                << "); 'uam --help' says more\n";
      return uam::exit_code::kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the help, or the error and a hint
    return status == 0 ? uam::exit_code::kOk : uam::exit_code::kBadInput;
  }
  if (parse_only) return uam::exit_code::kOk;

  if (*eval) {
    std::ifstream fin;
    uam::OutputFile fout;
    std::istream* in = &std::cin;
    std::ostream* out = &std::cout;
    std::string error;
    struct stat st {};
    const bool stdin_is_folder = eval_input == "-" && ::fstat(0, &st) == 0 && S_ISDIR(st.st_mode);
    if (stdin_is_folder || (eval_input != "-" && uam::is_folder(eval_input))) {
      std::cerr << "uam eval: the input " << (stdin_is_folder ? "(stdin)" : "'" + eval_input + "'")
                << " is a folder, not a file of JSON lines\n";
      return uam::exit_code::kBadInput;
    }
    if (eval_input != "-" && eval_output != "-" && uam::same_file(eval_input, eval_output)) {
      std::cerr << "uam eval: --output '" << eval_output << "' is the input file '" << eval_input
                << "'; writing it would destroy the cases before they are read\n";
      return uam::exit_code::kBadInput;
    }
    if (eval_input != "-") {
      fin.open(eval_input, std::ios::binary);
      if (!fin) {
        std::cerr << "uam eval: cannot open input file '" << eval_input << "'\n";
        return uam::exit_code::kIoError;
      }
      in = &fin;
    }
    if (eval_output != "-") {
      if (!fout.open(eval_output, &error)) {
        std::cerr << "uam eval: " << error << "\n";
        return uam::exit_code::kIoError;
      }
      out = &fout.stream();
    }
    std::ios::sync_with_stdio(false);
    const uam::EvalSummary s = uam::run_eval(*in, *out);
    if (s.read_failed) {
      std::cerr << "uam eval: reading the cases failed after " << s.lines << " lines\n";
      return uam::exit_code::kIoError;
    }
    if (s.write_failed || (eval_output != "-" && !fout.commit(&error))) {
      std::cerr << "uam eval: writing the answers failed after " << s.lines << " lines"
                << (error.empty() ? "" : ": " + error) << "\n";
      return uam::exit_code::kIoError;
    }
    return s.invalid > 0 ? uam::exit_code::kBadInput : uam::exit_code::kOk;
  }
  // A command that writes a results folder records its run there (output.hpp ResultsRun).
  std::string command_line = "uam";
  for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
  auto into = [&](const std::string& folder, auto body) {
    uam::ResultsRun run(folder, command_line, std::cerr);
    const int status = body();
    std::string error;
    if (status == uam::exit_code::kIoError) return status;
    if (!run.finish(&error)) {
      std::cerr << "uam: " << error << "\n";
      return uam::exit_code::kIoError;
    }
    return status;
  };
  if (*map) {
    if (grid.size() == 2) map_options.nx = grid[0], map_options.ny = grid[1];
    return into(map_options.out_dir, [&] {
      if (mc_options.samples > 0) {
        mc_options.out_dir = map_options.out_dir;
        mc_options.seed = map_options.seed;
        mc_options.threads = map_options.threads;
        mc_options.quiet = map_options.quiet;
        return uam::run_monte_carlo(mc_options, std::cout, std::cerr);
      }
      return uam::run_map(map_options, std::cout, std::cerr);
    });
  }
  if (*experiments) {
    if (set_grid.size() == 2) set_options.map_nx = set_grid[0], set_options.map_ny = set_grid[1];
    return into(set_options.out_dir,
                [&] { return uam::run_experiment_set(set_options, std::cout, std::cerr); });
  }
  if (*figure)
    return into(figure_options.out_dir,
                [&] { return uam::run_figures(figure_options, std::cout, std::cerr); });
  if (*compare)
    return into(compare_options.out_dir,
                [&] { return uam::run_compare(compare_options, std::cout, std::cerr); });
  if (*demo)
    return into(demo_options.out_dir,
                [&] { return uam::run_demo(demo_options, std::cout, std::cerr); });
  if (*check) {
    stress.quiet = properties.quiet;
    if (stress.configurations > 0) return uam::run_stress(stress, std::cout, std::cerr);
    if (stress.replay >= 0) {
      std::cerr << "uam check: --replay needs --stress\n";
      return uam::exit_code::kBadInput;
    }
    properties.seed = static_cast<unsigned>(stress.seed);
    properties.json_path = stress.json_path;
    if (properties.out_dir.empty()) return uam::run_check(properties, std::cout, std::cerr);
    return into(properties.out_dir,
                [&] { return uam::run_check(properties, std::cout, std::cerr); });
  }
  if (*crosscheck) return uam::run_crosscheck(cross, std::cout, std::cerr);
  return uam::exit_code::kOk;
}

}  // namespace uam
