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
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

/// Samples per smooth piece of a motion (midpoints of equal cells): the midpoint rule then
/// integrates to O(1/n^2), ~1e-5 relative for n = 200 on the motions of the experiments.
inline constexpr int kDefaultSamplesPerPiece = 200;
/// A speed minimum is a cusp when the velocity reverses across it and the speed there is below
/// this fraction of the vertex's mean speed (a reversal at full speed is a sampling artefact).
inline constexpr double kCuspSpeedFraction = 0.05;
/// A local minimum of |signed volume| below this fraction of its largest value is counted as the
/// pose passing through (or touching) zero volume: sampled at n points a simple zero leaves
/// |V| ~ |V'| / (2n), far below it, while a pose that merely narrows stays above.
inline constexpr double kNearZeroVolumeFraction = 1e-2;

struct VertexMeasures {
  double arc_length = 0.0;
  double peak_speed = 0.0;
  double min_curvature = 0.0, max_curvature = 0.0;  // over samples away from cusps
  int cusps = 0;
  std::vector<double> cusp_times;
};

struct MotionMeasures {
  std::string method;
  bool analytic = false;  // derivatives in closed form (else finite differences)
  int samples = 0;
  double accel_mean_norm = 0.0;           // |mean K|_F
  double accel_deviation_max = 0.0;       // max_t |K(t) - mean K|_F
  double accel_deviation_integral = 0.0;  // int_0^1 |K(t) - mean K|_F dt
  double unsteadiness_max = 0.0;          // max_t |W'(t)|_F
  double unsteadiness_integral = 0.0;     // int_0^1 |W'(t)|_F dt
  std::vector<VertexMeasures> vertices;
  double min_signed_volume = 0.0, max_signed_volume = 0.0;
  int volume_sign_changes = 0;  // flips
  int volume_zero_touches = 0;  // near-zero minima of |volume| (sign changes and touches)
  double rigidity_deviation = 0.0, similarity_deviation = 0.0;
  bool finite = true;  // every sampled F, F', F'' finite
};

/// F(t), F'(t), F''(t) on the piece that holds t: analytic, or by finite differences.
template <int D>
MotionState<D> world_state(const AnyMotion<D>& motion, double t, bool allow_analytic = true);

template <int D>
MotionMeasures measure_motion(const AnyMotion<D>& motion,
                              int samples_per_piece = kDefaultSamplesPerPiece,
                              bool allow_analytic = true);

}  // namespace uam
