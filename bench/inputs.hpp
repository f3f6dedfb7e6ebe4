// Fixed-seed benchmark inputs, one set per sampled eigen-regime, so that a slow regime shows in
// its own row instead of hiding in an average.
#pragma once

#include <vector>

#include "experiments/sampling.hpp"
#include "solver/solve.hpp"

namespace uam::bench {

/// Configurations per input set: enough to cycle through branches, small enough for the cache.
inline constexpr int kSetSize = 64;

/// The poses (2 or 3 by method) of kSetSize configurations of `regime` for which the closed
/// form has a motion (seed fixed per regime and dimension).
template <int D>
std::vector<std::vector<Vertices<D>>> pose_set(Method m, sampling::Regime regime);

/// Their motions.
template <int D>
std::vector<Motion<D>> motion_set(Method m, sampling::Regime regime);

/// The regime of a benchmark argument (its index in sampling::all_regimes()).
inline sampling::Regime regime_at(long index) { return sampling::all_regimes().at(index); }

}  // namespace uam::bench
