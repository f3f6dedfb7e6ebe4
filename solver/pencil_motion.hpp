// The SAM and the UAM from rest of a nearly flat first pose, from the eigen-decomposition of the
// pencil (F1, F0) instead of G1 = F0^-1 F1.
//
// When P0 is nearly flat (normalised volume h), G1 has entries ~1/h and is far from normal: its
// small eigenvalues, computed from G1, carry an absolute error ~eps/h, and log G1 (norm ~1e4 at
// h = 4e-8) loses digits that exp(log G1) cannot win back, so F0 A(1) missed F1 by ~eps/h^2
// (docs/reliability.md). The generalized eigenvalues of F1 x = lambda F0 x are the eigenvalues
// of G1, but the characteristic polynomial det(E1 - lambda E0) has coefficients formed from O(1)
// data (mixed determinants of the edge columns), so Newton's method on it gives the O(1)
// eigenvalues to O(eps). With X the eigenvectors (F1 x_i = lambda_i F0 x_i),
//   F(t) = sum_i F0 x_i f_t(lambda_i) (X^-1)_i,     f_t(l) = l^t (SAM), cosh(t arccosh l) (rest),
// and for |lambda_i| > 1 the column F0 x_i f_t(lambda_i) is formed as F1 x_i f_t(lambda_i) /
// lambda_i: F0 x_i is small (the flat direction) and would carry eps / h relative error, F1 x_i
// is not. Used only when X is conditioned well enough (thresholds::kMaxPencilBasisCondition) and
// both poses are reproduced; otherwise the motion keeps the divided-difference path.
#pragma once

#include <complex>
#include <optional>

#include "solver/pose.hpp"
#include "solver/spectrum.hpp"
#include "solver/thresholds.hpp"
#include "solver/types.hpp"

namespace uam {

template <int D>
class PencilMotion {
 public:
  using CMat = Eigen::Matrix<cplx, D + 1, D + 1>;

  /// The motion from F0 to F1: steady (F(t) = F0 G1^t) or from rest (F0 cosh(t arccosh G1)).
  /// Nothing when an eigenvalue lies on the method's cut, the eigenvectors are ill conditioned
  /// (repeated eigenvalues, Jordan blocks, an eigenvalue near the homogeneous 1), or the result
  /// misses a pose by more than kPencilBoundary eps cond(F0) of its size.
  static std::optional<PencilMotion> build(const Hom<D>& f0, const Hom<D>& f1, bool steady);

  /// World frame F(t) and its derivatives.
  MotionState<D> state(double t) const;
  Hom<D> pose(double t) const { return evaluate(t, 0); }

 private:
  // Sum over i of column_i * w_i^(order)(t) * row_i of X^-1 (order: 0 pose, 1 velocity, 2
  // acceleration).
  Hom<D> evaluate(double t, int order) const;

  std::array<cplx, D + 1> theta_{};  // log lambda (SAM) or arccosh lambda (rest)
  std::array<cplx, D + 1> lambda_{};
  std::array<bool, D + 1> from_f1_{};  // column formed from F1 (|lambda| > 1)
  CMat columns_, x_inv_;
  bool steady_ = true;
};

extern template class PencilMotion<2>;
extern template class PencilMotion<3>;

}  // namespace uam
