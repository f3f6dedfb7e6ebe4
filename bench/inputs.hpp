// Fixed-seed benchmark inputs, one set per sampled eigen-regime, so that a slow regime shows in
// its own row instead of hiding in an average.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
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

/// Configurations in the batch of bench/python_batch.py.
inline constexpr int kPythonBatchSize = 20000;

/// Configuration i of that batch (2D uam-mid: poses at 0, 1/2, 1), from the Weyl sequence
/// v_e = 2 frac(e phi) - 1, phi = (sqrt 5 - 1) / 2, e = 18 i + 1 .. 18 i + 18, which the script
/// computes in the same doubles: p0 = the unit triangle + 0.3 v (6 entries), and the poses at
/// 1/2 and 1 are p0 moved by I + 0.3 v and I + 0.6 v (4 entries each) and shifted by v (2 each).
inline std::vector<Vertices<2>> python_batch_poses(int i) {
  constexpr double kPhi = 0.6180339887498949;
  auto v = [i](int index) {
    const double x = static_cast<double>(18 * i + 1 + index) * kPhi;
    return 2.0 * (x - std::floor(x)) - 1.0;
  };
  Vertices<2> p0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 2; ++c) p0(c, r) = (r == c + 1 ? 1.0 : 0.0) + 0.3 * v(2 * r + c);
  std::vector<Vertices<2>> poses{p0};
  for (int k = 0; k < 2; ++k) {
    const int base = 6 + 6 * k;
    const double spread = 0.3 * (k + 1);
    Vertices<2> moved;
    for (int r = 0; r < 3; ++r)
      for (int j = 0; j < 2; ++j) {
        double q = 0.0;
        for (int c = 0; c < 2; ++c)
          q += p0(c, r) * ((j == c ? 1.0 : 0.0) + spread * v(base + 2 * j + c));
        moved(j, r) = q + v(base + 4 + j);
      }
    poses.push_back(moved);
  }
  return poses;
}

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
