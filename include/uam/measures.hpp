// Measures of a motion over [0, 1] (docs/measures.md): its local acceleration K(t) = F^-1 F''
// (constant for a SAM and a UAM) and unsteadiness W' (zero for a SAM), each vertex's arc length,
// speed, curvature and cusps, the simplex's signed volume and its flips, and how far the motion
// is from rigid and from a similarity. The same numbers as `uam compare` and `uam view`.
#pragma once

#include <string>
#include <uam/engine.hpp>
#include <vector>

namespace uam {

/// Samples per smooth piece of a motion (midpoints of equal cells): the midpoint rule then
/// integrates to O(1/n^2), ~1e-5 relative for n = 200 on the motions of the experiments.
inline constexpr int kDefaultSamplesPerPiece = 200;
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

/// The measures of `motion` (2D or 3D, any method but the matfun solver's) from F, F', F'' at
/// samples_per_piece midpoints of each smooth piece of [0, 1]: analytic derivatives where the
/// motion has them, else central differences with Richardson extrapolation. Fails with
/// invalid-input for the matfun solver or samples_per_piece < 1.
Result<MotionMeasures> measure(const SolvedMotion& motion,
                               int samples_per_piece = kDefaultSamplesPerPiece);

/// The measures as one JSON object, by name (the fields of compare.json): local_acceleration_*,
/// unsteadiness_*, vertices, volumes, rigidity and similarity, analytic_derivatives; numbers
/// that are not finite as "inf", "-inf" or "nan".
std::string measures_to_json(const MotionMeasures& measures);

}  // namespace uam
