// uam-mid at key times (solver/key_times.hpp) against the closed form at tau = 1/2 and against
// the Ceres fit (reference/least_squares.hpp):
//   key-times-solve/<d>/<tau percent>  the solve on the poses of true UAMs at 0, tau, 1 (a real
//                                       motion exists for each; the solved fraction beside)
//   key-times-solve/<d>/50             the same call at tau = 1/2: the closed form
//   key-times-evaluate/<d>             A(t) of the motion found at tau = 0.3
//   key-times-spectrum/<d>/<tau percent>  the roots of det T alone (solver/key_time_spectrum.hpp)
//   key-times-all/<d>/<tau percent>    every real UAM at tau (solve_all_uam_at_tau): the spectrum,
//                                       a polished motion per linear block, and the continuations
//   ceres-key-time-fit/<d>/<tau percent>  the Ceres fit of the same true-UAM poses, from its
//                                       parabola start (reference/least_squares.hpp)
// The spectrum and the listing run on generic uam-mid poses declared at tau.
//   uam-spline-solve/<d>/<N>   uam-spline (solver/uam_spline.hpp) through N poses of one true
//                              UAM at random key times, and through the same poses moved by 2%
//   uam-spline-evaluate/<d>    F(t) of an 8-pose uam-spline
// The Ceres fit at t = 1/2 on generic uam-mid poses is ceres-fit/<d>/2 (bench_references.cpp).
#include <benchmark/benchmark.h>

#include <numbers>

#include "bench/inputs.hpp"
#include "reference/least_squares.hpp"
#include "solver/key_time_spectrum.hpp"
#include "solver/key_times.hpp"
#include "solver/uam_spline.hpp"
#include "testing/true_uam.hpp"

namespace uam::bench {
namespace {

// The poses at 0, tau, 1 of kSetSize true UAMs (testing/true_uam.hpp: K and V N(0, 0.8^2) in
// the first pose's frame, frames by Eigen's exponential), as the key-time tests draw them.
template <int D>
std::vector<std::vector<Vertices<D>>> true_uam_poses(double tau) {
  sampling::ConfigurationSampler<D> sampler(20261223);
  std::vector<std::vector<Vertices<D>>> set;
  for (int c = 0; c < kSetSize; ++c) set.push_back(testing::sample_uam<D>(sampler).poses(tau));
  return set;
}

template <int D>
void BM_KeyTimeSolve(benchmark::State& state) {
  const double tau = static_cast<double>(state.range(0)) / 100.0;
  const auto set = true_uam_poses<D>(tau);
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
void BM_KeyTimeSpectrum(benchmark::State& state) {
  const auto set = pose_set<D>(Method::kUamMid, sampling::Regime::kGeneric);
  const double tau = static_cast<double>(state.range(0)) / 100.0;
  std::vector<std::pair<Linear<D>, Linear<D>>> blocks;
  for (const auto& poses : set) {
    const auto f0 = world_from_local<D>(poses[0], "pose 0");
    const auto f1 = world_from_local<D>(poses[1], "pose 1");
    const auto f2 = world_from_local<D>(poses[2], "pose 2");
    if (!f0 || !f1 || !f2) continue;
    const Hom<D> inv = f0->inverse();
    blocks.emplace_back((inv * *f1).template topLeftCorner<D, D>(),
                        (inv * *f2).template topLeftCorner<D, D>());
  }
  std::int64_t roots = 0, calls = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto s =
        key_time_spectrum<D>(blocks[i].first, blocks[i].second, tau, 10.0 * std::numbers::pi);
    roots += static_cast<std::int64_t>(s.roots.size());
    ++calls;
    benchmark::DoNotOptimize(s);
    if (++i == blocks.size()) i = 0;
  }
  state.counters["roots"] = calls ? double(roots) / double(calls) : 0.0;
}

template <int D>
void BM_KeyTimeAll(benchmark::State& state) {
  const auto set = pose_set<D>(Method::kUamMid, sampling::Regime::kGeneric);
  const double tau = static_cast<double>(state.range(0)) / 100.0;
  std::int64_t listed = 0, calls = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto all = solve_all_uam_at_tau<D>(set[i], tau);
    if (all) listed += static_cast<std::int64_t>(all->motions.size());
    ++calls;
    benchmark::DoNotOptimize(all);
    if (++i == set.size()) i = 0;
  }
  state.counters["motions"] = calls ? double(listed) / double(calls) : 0.0;
}

template <int D>
void BM_KeyTimeEvaluate(benchmark::State& state) {
  std::vector<ClosedFormMotion<D>> motions;
  for (const auto& poses : pose_set<D>(Method::kUamMid, sampling::Regime::kGeneric))
    if (auto m = solve_uam_at_tau<D>(poses, 0.3)) motions.push_back(*m);
  cycle_with_times(state, motions,
                   [](const ClosedFormMotion<D>& m, double t) { return m.pose(t); });
}

template <int D>
void BM_CeresKeyTimeFit(benchmark::State& state) {
  const double tau = static_cast<double>(state.range(0)) / 100.0;
  const auto set = true_uam_poses<D>(tau);
  int fitted = 0, calls = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto f = reference::fit_at_key_time<D>(set[i], tau);
    fitted += f.ok();
    ++calls;
    benchmark::DoNotOptimize(f);
    if (++i == set.size()) i = 0;
  }
  state.counters["fitted"] = calls ? double(fitted) / calls : 0.0;
}

// Spline inputs: 16 true UAMs (testing/true_uam.hpp) sampled at N random increasing key times,
// range(1) = 0 as they are, 1 with every vertex moved by up to 2% of the first pose's size.
template <int D>
struct SplineInput {
  std::vector<Vertices<D>> poses;
  std::vector<double> keys;
};

template <int D>
std::vector<SplineInput<D>> spline_inputs(int n, bool moved) {
  sampling::ConfigurationSampler<D> sampler(20261217);
  std::vector<SplineInput<D>> out;
  for (int c = 0; c < 16; ++c) {
    const auto truth = testing::sample_uam<D>(sampler);
    SplineInput<D> in{{}, {0.0}};
    for (int i = 1; i < n; ++i) in.keys.push_back(in.keys.back() + sampler.uniform(0.5, 1.5));
    std::vector<double> s;
    for (double t : in.keys) s.push_back(t / in.keys.back());
    in.poses = truth.poses_at(s);
    if (moved) {
      const double size = (in.poses[0].col(1) - in.poses[0].col(0)).norm();
      for (auto& p : in.poses)
        for (int r = 0; r < D; ++r)
          for (int k = 0; k <= D; ++k) p(r, k) += 0.02 * size * sampler.uniform(-1.0, 1.0);
    }
    out.push_back(in);
  }
  return out;
}

template <int D>
void BM_SplineSolve(benchmark::State& state) {
  const auto set = spline_inputs<D>(static_cast<int>(state.range(0)), state.range(1) != 0);
  int solved = 0, calls = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto s = solve_uam_spline<D>(set[i].poses, set[i].keys);
    solved += s.ok();
    ++calls;
    benchmark::DoNotOptimize(s);
    if (++i == set.size()) i = 0;
  }
  state.counters["solved"] = calls ? double(solved) / calls : 0.0;
}

template <int D>
void BM_SplineEvaluate(benchmark::State& state) {
  std::vector<UamSpline<D>> splines;
  for (const auto& in : spline_inputs<D>(8, true))
    if (auto s = solve_uam_spline<D>(in.poses, in.keys)) splines.push_back(*s);
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    const UamSpline<D>& s = splines[i];
    benchmark::DoNotOptimize(s.pose(t * s.key_times().back()));
    t += 0.0137;
    if (t > 1.0) t -= 1.0;
    if (++i == splines.size()) i = 0;
  }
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
BENCHMARK(BM_KeyTimeSpectrum<2>)
    ->Arg(30)
    ->Name("key-times-spectrum/2d")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeyTimeSpectrum<3>)
    ->Arg(30)
    ->Name("key-times-spectrum/3d")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeyTimeAll<2>)->Arg(30)->Name("key-times-all/2d")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeyTimeAll<3>)->Arg(30)->Name("key-times-all/3d")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KeyTimeEvaluate<2>)->Name("key-times-evaluate/2d");
BENCHMARK(BM_KeyTimeEvaluate<3>)->Name("key-times-evaluate/3d");
BENCHMARK(BM_CeresKeyTimeFit<2>)
    ->Arg(30)
    ->Arg(90)
    ->Name("ceres-key-time-fit/2d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CeresKeyTimeFit<3>)
    ->Arg(30)
    ->Arg(90)
    ->Name("ceres-key-time-fit/3d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SplineSolve<2>)
    ->Args({4, 0})
    ->Args({8, 0})
    ->Args({8, 1})
    ->Name("uam-spline-solve/2d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SplineSolve<3>)
    ->Args({4, 0})
    ->Args({8, 0})
    ->Args({8, 1})
    ->Name("uam-spline-solve/3d")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SplineEvaluate<2>)->Name("uam-spline-evaluate/2d");
BENCHMARK(BM_SplineEvaluate<3>)->Name("uam-spline-evaluate/3d");

}  // namespace
}  // namespace uam::bench
