// Measures of a motion F(t), t in [0, 1] (any motion behind comparison/any_motion.hpp), from
// F, F', F'' at sample times inside each smooth piece (derivatives analytic where the motion
// has them, else central differences with Richardson extrapolation and step control):
//   local acceleration K(t) = F^-1 F'' (= A^-1 A''): constant for a SAM (L^2) and a UAM (K);
//     reported as its worst and integrated deviation |K(t) - mean K|_F;
//   unsteadiness (Rossignac & Vinacua): the change of the local velocity W = F^-1 F',
//     W' = F^-1 F'' - W^2; zero exactly for a SAM; reported as worst and integrated |W'|_F;
//   per vertex: arc length, peak speed, curvature extremes |v x a| / |v|^3, and cusps (the
//     velocity reverses at a speed minimum: the speed passes through zero);
//   per pose: the signed area (2D) / volume (3D) of the simplex and its sign changes (flips);
//     rigidity and similarity of the world motion M(t) = E(t) E0^-1 of the linear parts:
//     |M^T M - I|_F and |M^T M / (tr(M^T M) / D) - I|_F, worst over t.
#pragma once

#include <string>
#include <uam/measures.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

/// A speed minimum is a cusp when the velocity reverses across it and the speed there is below
/// this fraction of the vertex's mean speed (a reversal at full speed is a sampling artefact).
inline constexpr double kCuspSpeedFraction = 0.05;
/// A local minimum of |signed volume| below this fraction of its largest value is counted as the
/// pose passing through (or touching) zero volume: sampled at n points a simple zero leaves
/// |V| ~ |V'| / (2n), far below it, while a pose that merely narrows stays above.
inline constexpr double kNearZeroVolumeFraction = 1e-2;

/// F(t), F'(t), F''(t) on the piece that holds t: analytic, or by finite differences.
template <int D>
MotionState<D> world_state(const AnyMotion<D>& motion, double t, bool allow_analytic = true);

template <int D>
MotionMeasures measure_motion(const AnyMotion<D>& motion,
                              int samples_per_piece = kDefaultSamplesPerPiece,
                              bool allow_analytic = true);

}  // namespace uam
