// uam-mid at key times (solver/key_times.hpp) against the closed form at tau = 1/2 and against
// the Ceres fit (reference/least_squares.hpp), on the same generic poses:
//   key-times-solve/<d>/<tau percent>  the continued Newton solve, the poses declared at tau
//   key-times-solve/<d>/50             the same call at tau = 1/2: the closed form
//   key-times-evaluate/<d>             A(t) of the motion found at tau = 0.3
// The Ceres fit at t = 1/2 on generic uam-mid poses is ceres-fit/<d>/2 (bench_references.cpp).
#include <benchmark/benchmark.h>

#include "bench/inputs.hpp"
#include "solver/key_times.hpp"

namespace uam::bench {
namespace {

template <int D>
void BM_KeyTimeSolve(benchmark::State& state) {
  const auto set = pose_set<D>(Method::kUamMid, sampling::Regime::kGeneric);
  const double tau = static_cast<double>(state.range(0)) / 100.0;
  int solved = 0, calls = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto m = solve_uam_at_tau<D>(set[i], tau);
    solved += m.ok();
    ++calls;
    benchmark::DoNotOptimize(m);
    if (++i == set.size()) i = 0;
  }
  state.counters["solved"] = calls ? double(solved) / calls : 0.0;
}

template <int D>
void BM_KeyTimeEvaluate(benchmark::State& state) {
  std::vector<ClosedFormMotion<D>> motions;
  for (const auto& poses : pose_set<D>(Method::kUamMid, sampling::Regime::kGeneric))
    if (auto m = solve_uam_at_tau<D>(poses, 0.3)) motions.push_back(*m);
  cycle_with_times(state, motions,
                   [](const ClosedFormMotion<D>& m, double t) { return m.pose(t); });
}

BENCHMARK(BM_KeyTimeSolve<2>)
    ->Arg(50)
    ->Arg(30)
    ->Arg(90)
    ->Name("key-times-solve/2d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KeyTimeSolve<3>)
    ->Arg(50)
    ->Arg(30)
    ->Arg(90)
    ->Name("key-times-solve/3d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KeyTimeEvaluate<2>)->Name("key-times-evaluate/2d");
BENCHMARK(BM_KeyTimeEvaluate<3>)->Name("key-times-evaluate/3d");

}  // namespace
}  // namespace uam::bench
