// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K of any homogeneous K, with their
// Frechet derivatives, by Taylor series and doubling (docs/math.md, "Key times"): entire
// functions of K, so no square root of K is formed. The Newton solvers of key_times.hpp and
// uam_spline.hpp take their Jacobians from these derivatives.
#pragma once

#include <vector>

#include "solver/pose.hpp"
#include "solver/thresholds.hpp"
#include "solver/types.hpp"

namespace uam {

constexpr int kUnknowns(int d) { return d * (d + 1); }

// E_j = scale e_a e_b^T, the direction of unknown j = a (D + 1) + b.
template <int D>
inline Hom<D> unit_direction(int j, double scale) {
  Hom<D> e = Hom<D>::Zero();
  e(j / (D + 1), j % (D + 1)) = scale;
  return e;
}

// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K, and (cosh_sinhc_derivatives) their
// Frechet derivatives L_C(K, E_j), L_S(K, E_j) in the directions E_j = scale e_a e_b^T of the
// unknowns j = a (D + 1) + b (K's top D rows, the order of unknowns_of).
template <int D>
struct CoshSinhc {
  Hom<D> c, s;
  std::vector<Hom<D>> dc, ds;
};

/// C(t), S(t) of a homogeneous K (last row zero), entire in K, by Taylor series and doubling
/// (cosh_sinh_series.cpp, compiled for D = 2 and 3); no derivatives.
template <int D>
CoshSinhc<D> cosh_sinhc(const Hom<D>& k, double t);

/// The same with the Frechet derivatives in the directions E_j = scale e_a e_b^T.
template <int D>
CoshSinhc<D> cosh_sinhc_derivatives(const Hom<D>& k, double t, double scale = 1.0);

// The unknowns: K's top D rows, row by row.
template <int D>
inline Eigen::Matrix<double, kUnknowns(D), 1> unknowns_of(const Hom<D>& m) {
  Eigen::Matrix<double, kUnknowns(D), 1> u;
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= D; ++c) u(r * (D + 1) + c) = m(r, c);
  return u;
}

template <int D>
inline Hom<D> matrix_of(const Eigen::Matrix<double, kUnknowns(D), 1>& u) {
  Hom<D> m = Hom<D>::Zero();
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= D; ++c) m(r, c) = u(r * (D + 1) + c);
  return m;
}

/// The pose miss a motion found by Newton's method on these series may leave, relative to the
/// configuration's scale: kConditionedResidual eps times the largest cond_F(E) of its frames
/// (at least 1), never beyond kMaxPoseResidual (solve.cpp's bound without the branch-cut
/// factor, which has no meaning without a square root of K).
template <int D>
inline double newton_pose_bound(const std::vector<Hom<D>>& frames) {
  double kappa = 1.0;
  for (const Hom<D>& f : frames) kappa = std::max(kappa, frame_condition<D>(f));
  return std::min(thresholds::kConditionedResidual * thresholds::kEps * kappa,
                  thresholds::kMaxPoseResidual);
}

}  // namespace uam
