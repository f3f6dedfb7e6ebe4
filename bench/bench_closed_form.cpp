// The closed form: solve (poses to motion), evaluate A(t), vertex positions, and N uniform
// frames, per method, dimension and eigen-regime; and the scalar floor it is measured against.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/inputs.hpp"
#include "solver/frames.hpp"

namespace uam::bench {
namespace {

constexpr Method kMethods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};

void regime_args(benchmark::internal::Benchmark* b) {
  for (int m = 0; m < 3; ++m)
    for (long r = 0; r < static_cast<long>(sampling::all_regimes().size()); ++r) b->Args({m, r});
}

void label(benchmark::State& state) {
  state.SetLabel(std::string(method_name(kMethods[state.range(0)])) + " " +
                 sampling::regime_name(regime_at(state.range(1))));
}

template <int D>
void BM_Solve(benchmark::State& state) {
  const auto set = pose_set<D>(kMethods[state.range(0)], regime_at(state.range(1)));
  std::size_t i = 0;
  for (auto _ : state) {
    auto m = solve_closed_form<D>(kMethods[state.range(0)], set[i]);
    benchmark::DoNotOptimize(m);
    if (++i == set.size()) i = 0;
  }
  label(state);
}

// The first attempt of a solve without its check against the poses (unchecked_sam,
// unchecked_uam_rest, unchecked_uam_mid): solve/.. minus this is what the check costs
// (thresholds::kPoseResidual).
template <int D>
void BM_SolveUnchecked(benchmark::State& state) {
  const Method method = kMethods[state.range(0)];
  const auto set = pose_set<D>(method, regime_at(state.range(1)));
  std::size_t i = 0;
  for (auto _ : state) {
    auto m = method == Method::kSam       ? unchecked_sam<D>(set[i][0], set[i][1])
             : method == Method::kUamRest ? unchecked_uam_rest<D>(set[i][0], set[i][1])
                                          : unchecked_uam_mid<D>(set[i][0], set[i][1], set[i][2]);
    benchmark::DoNotOptimize(m);
    if (++i == set.size()) i = 0;
  }
  label(state);
}

// Solves of the structured family in general position, one kind of map per row.
template <int D>
void BM_SolveStructured(benchmark::State& state) {
  const Method method = kMethods[state.range(0)];
  const auto map = sampling::all_structured_maps().at(state.range(1));
  const auto set = structured_pose_set<D>(method, map);
  if (set.empty()) {
    state.SkipWithError("no motion in this set");
    return;
  }
  std::size_t i = 0;
  for (auto _ : state) {
    auto m = solve_closed_form<D>(method, set[i]);
    benchmark::DoNotOptimize(m);
    if (++i == set.size()) i = 0;
  }
  state.SetLabel(std::string(method_name(method)) + " " + sampling::structured_map_name(map));
}

void structured_args(benchmark::internal::Benchmark* b) {
  for (int m = 0; m < 3; ++m)
    for (long k = 0; k < static_cast<long>(sampling::all_structured_maps().size()); ++k)
      b->Args({m, k});
}

void generic_args(benchmark::internal::Benchmark* b) {
  for (int m = 0; m < 3; ++m) b->Args({m, 0});
}

// A(t) relative to the first pose, at times spread over [0, 1].
template <int D>
void BM_Evaluate(benchmark::State& state) {
  cycle_with_times(state, motion_set<D>(kMethods[state.range(0)], regime_at(state.range(1))),
                   [](const ClosedFormMotion<D>& m, double t) { return m.relative_pose(t); });
  label(state);
}

template <int D>
void BM_Vertices(benchmark::State& state) {
  cycle_with_times(state, motion_set<D>(kMethods[state.range(0)], regime_at(state.range(1))),
                   [](const ClosedFormMotion<D>& m, double t) { return m.vertices(t); });
  label(state);
}

// N uniform world frames on [0, 1] (solver/frames.hpp); items = frames, so the rate column is
// frames per second.
template <int D>
void BM_SampleFrames(benchmark::State& state) {
  const Method method = kMethods[state.range(0)];
  const auto set = motion_set<D>(method, sampling::Regime::kGeneric);
  const auto n = static_cast<std::size_t>(state.range(1));
  std::vector<Hom<D>> frames(n, Hom<D>::Zero());  // pages touched before timing
  std::size_t i = 0;
  for (auto _ : state) {
    uniform_frames<D>(set[i], 0.0, 1.0, n, frames.data());
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
    if (++i == set.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(1));
  state.SetLabel(method_name(method));
}

// What writing the frames costs alone: 10^6 copies of one frame into the same pages as
// `frames/` (ordinary stores; the sampler streams frames past 8 MiB around the cache, which
// skips the read of each line). A sampler cannot go below about this.
template <int D>
void BM_WriteFrames(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<Hom<D>> frames(n, Hom<D>::Zero());  // pages touched before timing
  Hom<D> frame = Hom<D>::Identity();
  for (auto _ : state) {
    frame(0, D) += 1.0;
    std::fill(frames.begin(), frames.end(), frame);
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}

// The floor: the scalar transcendental functions a closed-form evaluation cannot avoid (four
// of cosh / sinh / cos / sin: A(t) of a 2D UAM needs cosh and sinh, or cos and sin, of t times
// each of two square roots of eigenvalues), and for a solve one arccosh more.
void BM_FloorEvaluate(benchmark::State& state) {
  double x = 0.3;
  for (auto _ : state) {
    const double r = std::cosh(x) + std::sinh(x) + std::cos(x) + std::sin(x);
    benchmark::DoNotOptimize(r);
    x = x > 2.0 ? 0.3 : x + 0.0137;
  }
}
void BM_FloorSolve(benchmark::State& state) {
  double x = 1.3;
  for (auto _ : state) {
    const double r = std::acosh(x) + std::cosh(x) + std::sinh(x) + std::cos(x) + std::sin(x);
    benchmark::DoNotOptimize(r);
    x = x > 3.0 ? 1.3 : x + 0.0137;
  }
}

BENCHMARK(BM_Solve<2>)->Apply(regime_args)->Name("solve/2d");
BENCHMARK(BM_Solve<3>)->Apply(regime_args)->Name("solve/3d");
BENCHMARK(BM_SolveUnchecked<2>)->Apply(generic_args)->Name("solve-unchecked/2d");
BENCHMARK(BM_SolveUnchecked<3>)->Apply(generic_args)->Name("solve-unchecked/3d");
BENCHMARK(BM_SolveStructured<2>)->Apply(structured_args)->Name("solve-structured/2d");
BENCHMARK(BM_SolveStructured<3>)->Apply(structured_args)->Name("solve-structured/3d");
BENCHMARK(BM_Evaluate<2>)->Apply(regime_args)->Name("evaluate/2d");
BENCHMARK(BM_Evaluate<3>)->Apply(regime_args)->Name("evaluate/3d");
BENCHMARK(BM_Vertices<2>)->Apply(regime_args)->Name("vertices/2d");
BENCHMARK(BM_Vertices<3>)->Apply(regime_args)->Name("vertices/3d");
BENCHMARK(BM_SampleFrames<2>)
    ->ArgsProduct({{0, 1, 2}, {1000, 1000000}})
    ->Name("frames/2d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SampleFrames<3>)
    ->ArgsProduct({{0, 1, 2}, {1000, 1000000}})
    ->Name("frames/3d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WriteFrames<2>)->Arg(1000000)->Name("frames-write/2d")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WriteFrames<3>)->Arg(1000000)->Name("frames-write/3d")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FloorEvaluate)->Name("floor/evaluate");
BENCHMARK(BM_FloorSolve)->Name("floor/solve");

}  // namespace
}  // namespace uam::bench
