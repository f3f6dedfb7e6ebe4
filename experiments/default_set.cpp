#include "experiments/default_set.hpp"

#include <chrono>
#include <ostream>
#include <sstream>

#include "experiments/animation_set.hpp"
#include "experiments/branch_census.hpp"
#include "experiments/compare.hpp"
#include "experiments/demo.hpp"
#include "experiments/existence_map.hpp"
#include "experiments/figures.hpp"
#include "experiments/key_time_map.hpp"
#include "experiments/order_region.hpp"
#include "experiments/property_suite.hpp"
#include "io/output.hpp"

namespace uam {

int run_experiment_set(const ExperimentSetOptions& o, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::to_string(std::chrono::duration_cast<std::chrono::seconds>(
                              std::chrono::steady_clock::now() - start)
                              .count()) +
           " s";
  };
  int worst = 0;
  std::ostringstream index;
  index << "# uam default experiment set\n\nEvery file below was written by `uam experiments --out "
        << o.out_dir << "`.\n\n";
  auto step = [&](const std::string& what, int status) {
    out << "[" << elapsed() << "] " << what
        << (status == 0 ? ": ok" : ": FAILED (exit " + std::to_string(status) + ")") << "\n"
        << std::flush;
    worst = std::max(worst, status);
  };

  // Existence maps and Monte-Carlo frequencies.
  {
    std::ostringstream log;
    MapOptions m;
    m.out_dir = o.out_dir + "/map";
    m.nx = o.map_nx;
    m.ny = o.map_ny;
    m.quiet = o.quiet;
    step("existence maps", run_map(m, log, err));
    for (const char* dist : {"uniform-vertices", "near-rigid"}) {
      MonteCarloOptions mc;
      mc.out_dir = o.out_dir + "/map/" + dist;
      mc.samples = o.monte_carlo;
      mc.distribution = dist;
      mc.quiet = o.quiet;
      step(std::string("Monte-Carlo existence frequencies (") + dist + ")",
           run_monte_carlo(mc, log, err));
    }
    std::string error;
    if (!write_file_atomically(o.out_dir + "/map/map.txt", log.str(), &error)) {
      err << "uam experiments: " << error << "\n";
      return exit_code::kIoError;
    }
    index
        << "## Existence maps: `map/`\n\n- `map-<slice>.png` / `.svg`: one heatmap per slice and "
           "method (exists / another-branch / no-real-solution / degenerate / near-branch-point), "
           "the analytic "
           "boundary of docs/math.md in black, reference-confirmed cells as dots;\n- "
           "`map-<slice>.csv`: "
           "every cell; `map.json`: counts, disagreements (must be 0) and reference verdicts;\n"
           "- `<distribution>/monte-carlo.csv` / `.json`: how often each method has no real "
           "solution, with 95% intervals;\n- `map.txt`: the printed summary.\n\n";
  }
  // The property suite.
  {
    std::ostringstream table;
    PropertyOptions p;
    p.configurations = o.check_configurations;
    p.out_dir = o.out_dir;
    p.quiet = true;
    const auto rows = run_properties(p, MotionFactories::standard(), err);
    const int s = report_properties(rows, p, table, err);
    std::string error;
    if (!write_file_atomically(o.out_dir + "/check.txt", table.str(), &error)) {
      err << "uam experiments: " << error << "\n";
      return exit_code::kIoError;
    }
    step("property suite (check.txt)", s);
    index << "## Properties: `check.txt`, `check.csv`, `check.json`, `check.png`\n\nThe thesis's "
             "claims, per property, method "
             "and dimension, with the worst value seen and the bar; `claim = measured` rows are "
             "reported without a claim.\n\n";
  }
  // Every motion side by side.
  {
    std::ostringstream table;
    CompareOptions c;
    c.out_dir = o.out_dir + "/compare";
    const int s = run_compare(c, table, err);
    std::string error;
    if (s == 0 && !write_file_atomically(c.out_dir + "/compare.txt", table.str(), &error)) {
      err << "uam experiments: " << error << "\n";
      return exit_code::kIoError;
    }
    step("comparison of the motions (compare/)", s);
    index << "## Comparison motions: `compare/`\n\n`compare.txt` (table), `compare.csv`, "
             "`compare.json`, and `compare-<configuration>.png` with every motion's trails.\n\n";
  }
  // Every real UAM through the same poses.
  {
    std::ostringstream log;
    BranchCensusOptions b;
    b.out_dir = o.out_dir + "/branches";
    step("every real UAM through the same poses (branches/)", run_branch_census(b, log, err));
    index << "## Every real UAM: `branches/`\n\n"
          << "```\n"
          << log.str() << "```\n\n"
          << "`census.csv` (a row per configuration and method: how many real UAMs within the "
             "default bound, whether the principal one exists), `census.json` (histograms and "
             "the fraction where the principal motion fails but another real UAM exists, with "
             "95% Wilson intervals), `several-uams.png` / `.svg` (several UAMs through the same "
             "three poses). docs/math.md, \"Every real UAM\".\n\n";
  }
  // Existence at key times off the midpoint.
  {
    std::ostringstream log;
    KeyTimeMapOptions k;
    k.out_dir = o.out_dir + "/key-times";
    step("uam-mid at key times (key-times/)", run_key_time_map(k, log, err));
    index << "## Key times: `key-times/`\n\n`key-time-map.png` / `.svg`: over (tau, theta), where "
             "the Newton solve and the independent Ceres fit find a UAM through the three poses "
             "at (0, tau, 1), and whether they agree; `key-time-map.csv` (every cell) and "
             "`key-time-map.json` (the counts).\n\n";
  }
  // Past the thesis: where the order-n motions from rest exist.
  {
    std::ostringstream log;
    OrderRegionOptions r;
    r.out_dir = o.out_dir + "/order-n";
    step("order-n motions from rest (order-n/)", run_order_region(r, log, err));
    index << "## Order-n motions from rest: `order-n/`\n\n"
          << "```\n"
          << log.str() << "```\n\n"
          << "`order-region.png` / `.svg`: over the eigenvalues lambda of G1, where the solver "
             "returns a real M on the principal branch of F_n^-1, on the real roots past its cut "
             "(n >= 3), or none, for n = 1 (sam) to 4; `order-region.csv` (every cell) and "
             "`order-region.json` (lambda_c, the counts, the boundary found on the real axis). "
             "docs/math.md, \"Order-n motions from rest\".\n\n";
  }
  // The thesis's figures.
  {
    std::ostringstream list;
    FigureOptions f;
    f.out_dir = o.out_dir + "/figures";
    const int s = run_figures(f, list, err);
    step("thesis figures (figures/)", s);
    index << "## Figures: `figures/`\n\n" << list.str() << "\n";
  }
  // Trajectories of the built-in configurations.
  {
    std::ostringstream log;
    DemoOptions d;
    d.out_dir = o.out_dir + "/demo";
    step("trajectories of the built-in configurations (demo/)", run_demo(d, log, err));
    index << "## Trajectories: `demo/`\n\n`trajectories.csv` (vertex positions, velocities, "
             "accelerations over t), `summary.json` (K, V, boundary errors) and `figures/*.svg`.\n";
  }
  // A shape carried by the motions.
  {
    std::ostringstream log;
    step("shapes carried by the motions (animate/)",
         run_animation_set(o.out_dir + "/animate", log, err));
    index << "\n## Animations: `animate/`\n\n```\n"
          << log.str()
          << "```\n\nThe SVG plays in a browser. The .glb files are glTF 2.0 (two nested "
          << "nodes hold each affine frame), passed by the Khronos validator and played by "
          << "three.js in the tests (tests/animate). `uam animate` writes such files for any "
          << "`uam eval` line and shape: docs/animate.md.\n";
  }
  std::string error;
  if (!write_file_atomically(o.out_dir + "/index.md", index.str(), &error)) {
    err << "uam experiments: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "[" << elapsed() << "] results in " << o.out_dir << "/ — start with " << o.out_dir
      << "/index.md, " << o.out_dir << "/check.txt and " << o.out_dir << "/figures/\n";
  return worst;
}

}  // namespace uam
