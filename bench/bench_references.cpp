// The same answers through the independent references (reference/): Eigen MatrixFunctions,
// the MPFR path (a few cases), Boost.Odeint at rtol 1e-12 reaching t = 1, the Ceres fit, and
// the thesis's printed formulas (2D), each next to the closed form in the same run.
#include <benchmark/benchmark.h>

#include "bench/inputs.hpp"
#include "reference/high_precision.hpp"
#include "reference/least_squares.hpp"
#include "reference/matfun.hpp"
#include "reference/ode.hpp"
#include "reference/thesis.hpp"

namespace uam::bench {
namespace {

constexpr Method kMethods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};

template <int D>
std::vector<std::vector<reference::DynamicMatrix>> dynamic_set(Method m) {
  std::vector<std::vector<reference::DynamicMatrix>> out;
  for (const auto& poses : pose_set<D>(m, sampling::Regime::kGeneric))
    out.emplace_back(poses.begin(), poses.end());
  return out;
}

template <int D>
void BM_MatfunSolve(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const auto set = dynamic_set<D>(kMethods[m]);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = reference::matfun_solve(kMethods[m], set[i]);
    benchmark::DoNotOptimize(r);
    if (++i == set.size()) i = 0;
  }
  state.SetLabel(method_name(kMethods[m]));
}

template <int D>
void BM_MatfunEvaluate(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  std::vector<reference::MatfunMotion> motions;
  for (const auto& poses : dynamic_set<D>(kMethods[m]))
    if (auto r = reference::matfun_solve(kMethods[m], poses)) motions.push_back(*r);
  cycle_with_times(state, motions, [](const reference::MatfunMotion& mm, double t) {
    return reference::DynamicMatrix(mm.relative_pose(t));
  });
  state.SetLabel(method_name(kMethods[m]));
}

template <int D>
void BM_MpfrSolve(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const auto set = dynamic_set<D>(kMethods[m]);
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = reference::high_precision_solve(kMethods[m], set[i]);
    benchmark::DoNotOptimize(r);
    if (++i == 4) i = 0;  // a few cases: each solve is milliseconds
  }
  state.SetLabel(method_name(kMethods[m]));
}

// odeint from the closed form's K and V to t = 1 at rtol = atol = 1e-12: the cost of one pose
// by integration, to compare with evaluate/.. at the same t.
template <int D>
void BM_OdeintToOne(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const auto set = motion_set<D>(kMethods[m], sampling::Regime::kGeneric);
  reference::OdeOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-12;
  std::size_t i = 0;
  for (auto _ : state) {
    auto path = reference::integrate_motion<D>(set[i].local_acceleration(),
                                               set[i].initial_velocity(), {1.0}, options);
    benchmark::DoNotOptimize(path);
    if (++i == set.size()) i = 0;
  }
  state.SetLabel(method_name(kMethods[m]));
}

// The closed form at t = 1, the counterpart of odeint/... The time is hidden from the optimizer
// (DoNotOptimize): a literal 1.0 let the compiler fold uam-mid's exact R(1/2) = 1, R(0) = 0
// into the loop, a shortcut no caller with a run-time t gets.
template <int D>
void BM_EvaluateAtOne(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const auto set = motion_set<D>(kMethods[m], sampling::Regime::kGeneric);
  std::size_t i = 0;
  double t = 1.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    auto a = set[i].relative_pose(t);
    benchmark::DoNotOptimize(a);
    if (++i == set.size()) i = 0;
  }
  state.SetLabel(method_name(kMethods[m]));
}

template <int D>
void BM_CeresFit(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const auto set = pose_set<D>(kMethods[m], sampling::Regime::kGeneric);
  std::size_t i = 0;
  for (auto _ : state) {
    auto fit = reference::fit_motion<D>(kMethods[m], set[i]);
    benchmark::DoNotOptimize(fit);
    if (++i == set.size()) i = 0;
  }
  state.SetLabel(method_name(kMethods[m]));
}

void BM_ThesisCase1Solve(benchmark::State& state) {
  const auto set = pose_set<2>(Method::kUamRest, sampling::Regime::kGeneric);
  std::size_t i = 0;
  for (auto _ : state) {
    reference::ThesisCase1 t(set[i][0], set[i][1]);
    benchmark::DoNotOptimize(t);
    if (++i == set.size()) i = 0;
  }
}

void BM_ThesisCase2Solve(benchmark::State& state) {
  const auto set = pose_set<2>(Method::kUamMid, sampling::Regime::kGeneric);
  std::size_t i = 0;
  for (auto _ : state) {
    reference::ThesisCase2 t(set[i][0], set[i][1], set[i][2], reference::Printing::kCorrected);
    benchmark::DoNotOptimize(t);
    if (++i == set.size()) i = 0;
  }
}

void BM_ThesisCase2Evaluate(benchmark::State& state) {
  std::vector<reference::ThesisCase2> set;
  for (const auto& p : pose_set<2>(Method::kUamMid, sampling::Regime::kGeneric))
    set.emplace_back(p[0], p[1], p[2], reference::Printing::kCorrected);
  cycle_with_times(state, set,
                   [](const reference::ThesisCase2& c, double t) { return c.relative_pose(t); });
}

BENCHMARK(BM_MatfunSolve<2>)->DenseRange(0, 2)->Name("matfun-solve/2d");
BENCHMARK(BM_MatfunSolve<3>)->DenseRange(0, 2)->Name("matfun-solve/3d");
BENCHMARK(BM_MatfunEvaluate<2>)->DenseRange(0, 2)->Name("matfun-evaluate/2d");
BENCHMARK(BM_MatfunEvaluate<3>)->DenseRange(0, 2)->Name("matfun-evaluate/3d");
BENCHMARK(BM_MpfrSolve<2>)->Arg(2)->Name("mpfr-solve/2d")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MpfrSolve<3>)->Arg(2)->Name("mpfr-solve/3d")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OdeintToOne<2>)->DenseRange(0, 2)->Name("odeint-to-1/2d");
BENCHMARK(BM_OdeintToOne<3>)->DenseRange(0, 2)->Name("odeint-to-1/3d");
BENCHMARK(BM_EvaluateAtOne<2>)->DenseRange(0, 2)->Name("evaluate-at-1/2d");
BENCHMARK(BM_EvaluateAtOne<3>)->DenseRange(0, 2)->Name("evaluate-at-1/3d");
BENCHMARK(BM_CeresFit<2>)->DenseRange(1, 2)->Name("ceres-fit/2d")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CeresFit<3>)->DenseRange(1, 2)->Name("ceres-fit/3d")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ThesisCase1Solve)->Name("thesis-solve/2d/uam-rest");
BENCHMARK(BM_ThesisCase2Solve)->Name("thesis-solve/2d/uam-mid");
BENCHMARK(BM_ThesisCase2Evaluate)->Name("thesis-evaluate/2d/uam-mid");

}  // namespace
}  // namespace uam::bench
