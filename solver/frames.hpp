// N world frames of a motion at uniform times, at about one matrix product per frame instead of
// one closed-form evaluation each (solver/frames.cpp):
//   SAM: F(t + c h) = F(t) exp(c h L), re-anchored by a direct evaluation every kSteadyAnchor
//        frames;
//   UAM: within blocks of kBlock frames the three-term recurrence
//        F(t + c h) = 2 F(t) C(c h) - F(t - c h)   (cosh(a + b) + cosh(a - b) = 2 cosh a cosh b),
//        blocks started from the state (F, F') advanced by H = kBlock h with
//        (F, F')(t + H) = (F C(H) + F' S(H), F K S(H) + F' C(H)), re-anchored by a direct
//        evaluation every kAnchorBlocks blocks.
// c = kChains: frame k comes from frame k - c (and k - 2c), so that c independent chains of
// products are in flight at once (one chain's product waits on the one before it).
// Growth: a run of products or of the three-term recurrence over a time T amplifies rounding
// by up to e^(g T) against the frames it computes, g the spread of the motion's growth rates (a
// UAM's decaying mode computed against its growing one; a SAM's directions shrinking at
// different rates). Each run between direct evaluations is held to g T <= kMaxGrowthExponent,
// with g bounded from above by 2 sqrt(|K|_F), so that it amplifies by at most 2 (4 for a
// state's advance and a chain together); frames of a motion that grows by more than that over
// 2c steps are evaluated directly. Without this bound, a 2D uam-mid that shrinks a
// triangle by 1e-6 came out 6e-10 of the scale away from direct evaluation.
// Error: the product chain adds ~eps per step; the three-term recurrence amplifies rounding by
// at most ~k after k steps (its growth factor is the Chebyshev U_k(cos(c h w)) <= k + 1), and
// each chain takes kBlock / c = 32 steps per block, so it stays near 32^2 eps = 2e-13 relative;
// tests/test_frames.cpp holds it to 1e-12 of the configuration's scale against direct
// evaluation, for N up to 10^6. The first and last frames are F(t0) and F(t1) evaluated
// directly.
#pragma once

#include <cstddef>

#include "solver/motion.hpp"

namespace uam {

namespace frames_detail {
inline constexpr std::size_t kChains = 2;
inline constexpr std::size_t kSteadyAnchor = 256;
inline constexpr std::size_t kBlock = 32 * kChains;
inline constexpr std::size_t kAnchorBlocks = 16;  // a direct state every 1024 frames at most
inline constexpr double kMaxGrowthExponent = 0.6931471805599453;  // ln 2
// Frames beyond this many bytes are written around the cache (non-temporal stores): they are
// more than a core's share of a common x86-64 last-level cache, so they would leave it before
// the caller reads them, and such a store skips the read of each line it fills (72 MB of 2D
// frames: 3.5 -> 2.7 ms for the stores alone on the project's VM).
inline constexpr std::size_t kStreamingBytes = std::size_t{8} << 20;
}  // namespace frames_detail

/// t_k = t0 + (t1 - t0) (k / (n - 1)) for n >= 2, both ends exact: the times of uniform_frames
/// (and of Motion::uniform_frames, SolvedMotion::uniform_frames).
inline double uniform_time(std::size_t k, std::size_t n, double t0, double t1) {
  return k + 1 == n ? t1 : t0 + (t1 - t0) * (static_cast<double>(k) / static_cast<double>(n - 1));
}

/// out[k] = F(uniform_time(k, n, t0, t1)) for k < n (out[0] = F(t0) when n == 1).
template <int D>
void uniform_frames(const ClosedFormMotion<D>& m, double t0, double t1, std::size_t n, Hom<D>* out);

extern template void uniform_frames<2>(const ClosedFormMotion<2>&, double, double, std::size_t,
                                       Hom<2>*);
extern template void uniform_frames<3>(const ClosedFormMotion<3>&, double, double, std::size_t,
                                       Hom<3>*);

}  // namespace uam
