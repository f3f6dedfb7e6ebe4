// Every real UAM through the poses (solver/branches.hpp) against one principal solve on the same
// generic inputs: solve_all lists up to 125 branches in 3D, each built on the eigenbasis and
// checked at its poses, and integrates each one's measure (24 evaluations of A'').
#include <benchmark/benchmark.h>

#include "bench/inputs.hpp"
#include "solver/branches.hpp"
#include "solver/solve.hpp"

namespace uam::bench {
namespace {

constexpr Method kUams[] = {Method::kUamRest, Method::kUamMid};

template <int D, bool kAll>
void BM_Branches(benchmark::State& state) {
  const Method method = kUams[state.range(0)];
  const auto set = pose_set<D>(method, sampling::Regime::kGeneric);
  std::size_t i = 0;
  std::int64_t listed = 0;
  for (auto _ : state) {
    if constexpr (kAll) {
      auto all = solve_all_closed_form<D>(method, set[i]);
      if (all) listed += static_cast<std::int64_t>(all->motions.size());
      benchmark::DoNotOptimize(all);
    } else {
      auto one = solve_closed_form<D>(method, set[i]);
      benchmark::DoNotOptimize(one);
    }
    if (++i == set.size()) i = 0;
  }
  if (kAll)
    state.counters["motions_per_solve"] =
        benchmark::Counter(static_cast<double>(listed) / static_cast<double>(state.iterations()));
  state.SetLabel(std::string(method_name(method)) + " generic");
}

BENCHMARK(BM_Branches<2, false>)->DenseRange(0, 1)->Name("branches-principal/2d");
BENCHMARK(BM_Branches<2, true>)->DenseRange(0, 1)->Name("branches-all/2d");
BENCHMARK(BM_Branches<3, false>)->DenseRange(0, 1)->Name("branches-principal/3d");
BENCHMARK(BM_Branches<3, true>)->DenseRange(0, 1)->Name("branches-all/3d");

}  // namespace
}  // namespace uam::bench
