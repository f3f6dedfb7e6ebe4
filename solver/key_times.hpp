// The UAM through three poses at key times of the caller's choosing (docs/math.md, "Key
// times"). With t normalised to s = (t - t0) / (t2 - t0) the poses are met at s = 0, tau and 1,
// tau = (t1 - t0) / (t2 - t0). There is no doubling formula off tau = 1/2: K is found by Newton's
// method on
//   F(K) = C(tau) + V(K) S(tau) - Ga = 0,   V(K) = (Gb - C(1)) S(1)^-1,
// Ga = F0^-1 F1, Gb = F0^-1 F2, C(t) = cosh(t sqrt K), S(t) = sinh(t sqrt K) / sqrt K, continued
// in tau from the closed form at tau = 1/2 (solve.hpp's uam-mid).
#pragma once

#include <array>
#include <vector>

#include "solver/branches.hpp"
#include "solver/motion.hpp"

namespace uam {

/// The UAM A'' = A K through poses[0..2] at s = 0, tau, 1 (0 < tau < 1), in normalised time:
/// evaluate it at s = (t - t0) / (t2 - t0). At tau = 1/2 it is solve_closed_form(kUamMid), the
/// same motion. Elsewhere it is the solution on the branch continued from that closed form
/// (where several real UAMs meet the poses, the one connected to the principal tau = 1/2
/// motion), else from the UAM from rest or the SAM through the ends, else the least measure
/// (acceleration_energy) of every real UAM solve_all_uam_at_tau lists. It fails
/// with degenerate-pose or invalid-input as the closed form does, kNotFound where no
/// continuation reaches tau (no proof covers non-existence off tau = 1/2), and kIllConditioned
/// where the motion found misses its poses.
template <int D>
Result<ClosedFormMotion<D>> solve_uam_at_tau(const std::vector<Vertices<D>>& poses, double tau);

/// Every real UAM through the poses at tau whose K has its eigenvalues within the default branch
/// bound (|Im sqrt K| <= 2 (pi + thresholds::kBranchBound), the turns of the tau = 1/2 listing)
/// and an eigenbasis of condition at most kMaxBranchBasisCondition, from the roots of det T
/// (key_time_spectrum.hpp), with those the continuations from the principal motion reach, each
/// meeting its poses within their conditioning, in increasing measure; the default is
/// solve_uam_at_tau's motion (else the least measure). `complete` says whether the argument
/// principle confirmed every root; where not, the continuations from every other branch are
/// added. At tau = 1/2 it is solve_all_closed_form(kUamMid). Fails as solve_uam_at_tau does,
/// with kNotFound where nothing is reached.
template <int D>
Result<BranchSet<D>> solve_all_uam_at_tau(const std::vector<Vertices<D>>& poses, double tau);

/// tau = (t1 - t0) / (t2 - t0) of three increasing key times.
inline double key_time_fraction(const std::array<double, 3>& t) {
  return (t[1] - t[0]) / (t[2] - t[0]);
}

}  // namespace uam
