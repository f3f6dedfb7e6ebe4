// Batch: existence classification and solving for 10^6 configurations (a pool of 4096 mixed
// regimes and methods, each solved anew), on one thread and on all cores.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench/inputs.hpp"
#include "parallel/parallel_for.hpp"

namespace uam::bench {
namespace {

constexpr std::int64_t kBatch = 1000000;
constexpr Method kMethods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};

template <int D>
struct Pool {
  std::vector<Method> methods;
  std::vector<std::vector<Vertices<D>>> poses;
};

template <int D>
const Pool<D>& pool() {
  static const Pool<D> p = [] {
    Pool<D> out;
    sampling::ConfigurationSampler<D> sampler(4242u + D);
    const auto& regimes = sampling::all_regimes();
    for (int i = 0; i < 4096; ++i) {
      const auto c = sampler.sample(regimes[i % regimes.size()]);
      const Method m = kMethods[(i / regimes.size()) % 3];
      out.methods.push_back(m);
      out.poses.push_back(m == Method::kUamMid ? std::vector<Vertices<D>>{c.p0, c.pm, c.p1}
                                               : std::vector<Vertices<D>>{c.p0, c.p1});
    }
    return out;
  }();
  return p;
}

template <int D, bool kSolve>
void BM_Batch(benchmark::State& state) {
  const Pool<D>& p = pool<D>();
  const int threads = worker_count(static_cast<int>(state.range(0)));
  // Items of kItem solves: the loop's hand-out cost stays small beside the solves.
  constexpr std::int64_t kItem = 256;
  for (auto _ : state) {
    std::vector<std::int64_t> exist(static_cast<std::size_t>(threads), 0);
    parallel_for((kBatch + kItem - 1) / kItem, threads, [&](std::int64_t item, int worker) {
      std::int64_t local = 0;
      for (std::int64_t i = item * kItem; i < std::min(kBatch, (item + 1) * kItem); ++i) {
        const std::size_t k = static_cast<std::size_t>(i) % p.poses.size();
        if constexpr (kSolve) {
          local += solve_closed_form<D>(p.methods[k], p.poses[k]).ok();
        } else {
          local += !classify<D>(p.methods[k], p.poses[k]).has_value();
        }
      }
      exist[static_cast<std::size_t>(worker)] += local;
    });
    benchmark::DoNotOptimize(exist.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * kBatch);
  state.SetLabel(std::to_string(threads) + " threads");
}

BENCHMARK(BM_Batch<2, false>)
    ->Arg(1)
    ->Arg(0)
    ->Name("batch-classify/2d")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Batch<3, false>)
    ->Arg(1)
    ->Arg(0)
    ->Name("batch-classify/3d")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Batch<2, true>)
    ->Arg(1)
    ->Arg(0)
    ->Name("batch-solve/2d")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Batch<3, true>)
    ->Arg(1)
    ->Arg(0)
    ->Name("batch-solve/3d")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace uam::bench

BENCHMARK_MAIN();
