// Fixed-seed benchmark inputs, one set per sampled eigen-regime, so that a slow regime shows in
// its own row instead of hiding in an average.
#pragma once

#include <benchmark/benchmark.h>

#include <vector>

#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/structured_sampling.hpp"

namespace uam::bench {

/// Configurations per input set: enough to cycle through branches, small enough for the cache.
inline constexpr int kSetSize = 64;

/// The poses (2 or 3 by method) of kSetSize configurations of `regime` for which the closed
/// form has a motion (seed fixed per regime and dimension).
template <int D>
std::vector<std::vector<Vertices<D>>> pose_set(Method m, sampling::Regime regime);

/// The same for the structured family in general position (testing/structured_sampling:
/// world-coordinate shears, Jordan blocks, ..., exact and perturbed), of one kind of map.
template <int D>
std::vector<std::vector<Vertices<D>>> structured_pose_set(Method m, sampling::StructuredMap map);

/// Their motions.
template <int D>
std::vector<ClosedFormMotion<D>> motion_set(Method m, sampling::Regime regime);

/// The benchmark loop over a set: each iteration calls f(element, t) on the next element, with
/// t stepping through [0, 1] so that no single time is measured.
template <typename Set, typename F>
void cycle_with_times(benchmark::State& state, const Set& set, F f) {
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    auto r = f(set[i], t);
    benchmark::DoNotOptimize(r);
    if (++i == set.size()) i = 0;
    t = t > 1.0 ? 0.0 : t + 0.0137;
  }
}

/// The regime of a benchmark argument (its index in sampling::all_regimes()).
inline sampling::Regime regime_at(long index) { return sampling::all_regimes().at(index); }

}  // namespace uam::bench
