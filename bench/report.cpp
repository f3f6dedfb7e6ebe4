// uam_bench_report BENCH.json: the ratio table of docs/performance.md from one run of
// `uam_bench --benchmark_out=BENCH.json`: each of the project's targets as measured/target/met,
// the reference ratios for information, and the per-regime extremes, as Markdown; of repeated
// benchmarks (--benchmark_repetitions) the fastest repetition. Exit 1 when the JSON lacks a
// benchmark it needs.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

namespace {

std::map<std::string, double> times_ns;     // benchmark name -> time per iteration (ns)
std::map<std::string, std::string> labels;  // benchmark name -> its label (method, regime)

double ns(const std::string& name) {
  const auto it = times_ns.find(name);
  if (it == times_ns.end()) {
    std::cerr << "uam_bench_report: no benchmark named '" << name << "' in the JSON\n";
    std::exit(1);
  }
  return it->second;
}

void row(const std::string& what, double measured, const std::string& unit, double target,
         bool at_least) {
  const bool met = at_least ? measured >= target : measured <= target;
  std::printf("| %s | %.3g%s | %s %.3g%s | %s |\n", what.c_str(), measured, unit.c_str(),
              at_least ? ">=" : "<=", target, unit.c_str(), met ? "yes" : "**no**");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr
        << "usage: uam_bench_report BENCH.json  (from uam_bench --benchmark_out=BENCH.json)\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "uam_bench_report: cannot open '" << argv[1] << "'\n";
    return 2;
  }
  // Google Benchmark writes a counter whose aggregate is not a number (a coefficient of
  // variation over repetitions that are all 0) as a bare NaN, which is not JSON; the report
  // reads only times, so such values become null.
  std::ostringstream text;
  text << in.rdbuf();
  const std::string cleaned = std::regex_replace(
      text.str(), std::regex(R"(:\s*-?(nan|NaN|inf|Inf|INF|infinity|Infinity)\b)"), ": null");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(cleaned);
  } catch (const std::exception& e) {
    std::cerr << "uam_bench_report: '" << argv[1] << "' is not benchmark JSON: " << e.what()
              << "\n";
    return 2;
  }
  const std::map<std::string, double> unit = {{"ns", 1.0}, {"us", 1e3}, {"ms", 1e6}, {"s", 1e9}};
  for (const auto& b : j.at("benchmarks")) {
    if (b.value("run_type", "iteration") != "iteration") continue;
    const std::string name = b.at("name");
    const std::string key = name.substr(0, name.find("/real_time"));
    const double scale = unit.at(b.value("time_unit", "ns"));
    const bool real = name.find("/real_time") != std::string::npos;
    const double t =
        (real ? b.at("real_time").get<double>() : b.at("cpu_time").get<double>()) * scale;
    // Repetitions: the fastest (a shared VM's other load only ever slows a run down).
    const auto seen = times_ns.find(key);
    times_ns[key] = seen == times_ns.end() ? t : std::min(seen->second, t);
    labels[key] = b.value("label", "");
  }
  const auto& ctx = j.at("context");
  std::printf("Run: %s, %d CPUs at %.0f MHz, %s build of the benchmark library, %s\n\n",
              ctx.value("host_name", "?").c_str(), ctx.value("num_cpus", 0),
              ctx.value("mhz_per_cpu", 0.0), ctx.value("library_build_type", "?").c_str(),
              ctx.value("date", "?").c_str());
  const char* methods[] = {"sam", "uam-rest", "uam-mid"};
  // The targets the project holds itself to (issue 32; docs/performance.md): limits set by the
  // cost of the transcendental functions a closed form needs (the floor: one arccosh and four
  // cosh / sinh for a solve, four for an evaluation), by the slowest regime against the generic
  // one, and by the numeric references a closed form must beat.
  std::printf("| what | measured | target | met |\n|---|---|---|---|\n");
  for (int d = 2; d <= 3; ++d)
    for (int m = 0; m < 3; ++m) {
      const std::string dm = std::to_string(d) + "d/" + std::to_string(m);
      row(std::to_string(d) + "D " + methods[m] + " solve / floor (arccosh + 4 cosh, sinh)",
          ns("solve/" + dm + "/0") / ns("floor/solve"), "x", 10, false);
      row(std::to_string(d) + "D " + methods[m] + " evaluate / floor (4 of cosh, sinh, cos, sin)",
          ns("evaluate/" + dm + "/0") / ns("floor/evaluate"), "x", 2, false);
      for (const char* what : {"solve", "evaluate"}) {
        const std::string base = std::string(what) + "/" + dm + "/";
        double worst = 0.0;
        for (int r = 0; r < 9; ++r) worst = std::max(worst, ns(base + std::to_string(r)));
        row(std::to_string(d) + "D " + methods[m] + " " + what + ": slowest regime / generic",
            worst / ns(base + "0"), "x", 3, false);
      }
      row(std::to_string(d) + "D " + methods[m] +
              " sampling 10^6 frames: per frame / floor evaluate",
          ns("frames/" + dm + "/1000000") / 1e6 / ns("floor/evaluate"), "x", d == 2 ? 0.1 : 0.2,
          false);
    }
  // uam eval on 2D uam-mid lines with 3 times (bench_eval.cpp): the whole command (4096 lines,
  // all cores) against the JSON reader on one core, which is how it ran before the plain-line
  // reader.
  row("uam eval cases/s, all cores / JSON reader on one core",
      ns("eval-line/json") / (ns("run-eval") / 4096.0), "x", 4, true);
  // Key times: the Ceres fit of the same poses against the solve (which solves them all: the
  // `solved` counter of key-times-solve).
  for (const char* k : {"2d/30", "2d/90", "3d/30", "3d/90"})
    row(std::string("key times ") + k + ": Ceres fit / solve",
        ns(std::string("ceres-key-time-fit/") + k) / ns(std::string("key-times-solve/") + k), "x",
        10, true);
  for (const char* d : {"2d", "3d"})
    for (const char* set : {"0", "1"})
      row(std::string("uam-spline through 8 poses (") + d + ", input set " + set +
              ") / one uam-mid solve",
          ns(std::string("uam-spline-solve/") + d + "/8/" + set) /
              ns(std::string("solve/") + d + "/2/0"),
          "x", 100, false);

  // uam animate (bench_animate.cpp): sampling and writing a large mesh's .glb.
  row("uam animate .glb, 10^4 triangles x 120 frames", ns("animate-glb/10000/120") / 1e6, " ms",
      1000, false);

  // For information: the numeric references against the closed form, and the other front ends.
  std::printf("\n| ratio (generic inputs) | measured |\n|---|---|\n");
  const auto info = [](const std::string& what, double value, const char* suffix) {
    std::printf("| %s | %.3g%s |\n", what.c_str(), value, suffix);
  };
  info("2D uam-mid solve: MatrixFunctions / closed form",
       ns("matfun-solve/2d/2") / ns("solve/2d/2/0"), "x");
  info("2D uam-mid solve: Ceres fit / closed form", ns("ceres-fit/2d/2") / ns("solve/2d/2/0"), "x");
  for (int m = 0; m < 3; ++m)
    info(std::string("2D ") + methods[m] + " A(1): odeint (rtol 1e-12) / closed form",
         ns("odeint-to-1/2d/" + std::to_string(m)) / ns("evaluate-at-1/2d/" + std::to_string(m)),
         "x");
  info("2D uam-mid eval line / solve + 3 evaluations", ns("eval-line/plain") / ns("solve-evaluate"),
       "x");
  info("uam view trails (3 motions x 121 frames): HTTP / in process",
       ns("viewer-trails/http") / ns("viewer-trails/direct"), "x");
  info("uam view drag frame: trails + 64 x 48 existence over HTTP, ms",
       (ns("viewer-trails/http") + ns("viewer-existence/http")) / 1e6, "");
  // The sampling targets against the memory: writing 10^6 frames with ordinary stores, per
  // frame, over the floor evaluate (the 0.1x / 0.2x of the targets above).
  for (const char* d : {"2d", "3d"})
    info(std::string(d == std::string("2d") ? "2D" : "3D") +
             " writing 10^6 frames alone: per frame / floor evaluate",
         ns(std::string("frames-write/") + d + "/1000000") / 1e6 / ns("floor/evaluate"), "x");
  for (int m = 0; m < 3; ++m)
    info(std::string("3D / 2D solve, ") + methods[m],
         ns("solve/3d/" + std::to_string(m) + "/0") / ns("solve/2d/" + std::to_string(m) + "/0"),
         "x");

  // The slowest regime of each method: the averages above cannot hide it.
  std::printf(
      "\n| slowest regime | solve 2D | solve 3D | evaluate 2D | evaluate 3D |\n"
      "|---|---|---|---|---|\n");
  for (int m = 0; m < 3; ++m) {
    std::printf("| %s |", methods[m]);
    for (const char* what : {"solve/2d/", "solve/3d/", "evaluate/2d/", "evaluate/3d/"}) {
      double worst = 0.0, generic = 0.0;
      std::string worst_label;
      for (int r = 0; r < 9; ++r) {
        const std::string name = what + std::to_string(m) + "/" + std::to_string(r);
        const double t = ns(name);
        if (r == 0) generic = t;
        if (t > worst) {
          worst = t;
          worst_label = labels[name];
        }
      }
      const std::string regime = worst_label.substr(worst_label.find(' ') + 1);
      std::printf(" %.0f ns (%s; generic %.0f) |", worst, regime.c_str(), generic);
    }
    std::printf("\n");
  }
  std::printf("\n| batch of 10^6 | 1 thread | all cores |\n|---|---|---|\n");
  for (const char* b :
       {"batch-classify/2d", "batch-classify/3d", "batch-solve/2d", "batch-solve/3d"})
    std::printf("| %s | %.0f ms | %.0f ms |\n", b, ns(std::string(b) + "/1/iterations:1") / 1e6,
                ns(std::string(b) + "/0/iterations:1") / 1e6);
  return 0;
}
