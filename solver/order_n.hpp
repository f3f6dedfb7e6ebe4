// Order-n motions from rest (docs/math.md, "Order-n motions from rest"; the thesis's ch. 6,
// "Generalization of ideas"): constant n-th local derivative, A^(n) = A M, from A(0) = I with
// A^(k)(0) = 0 for 0 < k < n, through A(1) = G1 = F0^-1 F1. Then
//   A(t) = F_n(t^n M),  M = F_n^-1(G1),  F_n(x) = sum_j x^j / (n j)!  (mittag_leffler.hpp),
// n = 1 the SAM (F_1 = exp) and n = 2 the UAM from rest (F_2 = cosh sqrt). M is the primary
// function of G1 on the principal branch of F_n^-1, whose cut is (-inf, lambda_c(n)]; for n >= 3
// a real eigenvalue on the cut takes the real root nearest 0 instead, so that a real M exists for
// every G1 whose eigenvalues on the cut are simple there (docs/math.md).
#pragma once

#include <optional>

#include "solver/matrix_function.hpp"
#include "solver/pose.hpp"
#include "solver/types.hpp"

namespace uam {

template <int D>
class OrderNMotion {
 public:
  /// The motion X F_n(t^n M_X) R: M_X the generator in the frame X of the solve, F0 = X R
  /// (R = I when solved in F0 itself; docs/math.md, "Solving in the rigid frame").
  OrderNMotion(int order, const Hom<D>& x, const Hom<D>& r, const Hom<D>& m_x, bool principal);

  int order() const { return n_; }
  /// Whether every eigenvalue took the principal branch of F_n^-1.
  bool principal() const { return principal_; }
  /// M = A^-1 A^(n), constant, in the first pose's frame (corner 0).
  const Hom<D>& local_derivative() const { return m_; }
  /// F0, the frame of the first pose.
  Hom<D> world_from_local0() const { return x_ * r_; }

  /// A(t), A'(t), A''(t) relative to the first pose.
  MotionState<D> relative_state(double t) const;
  /// The world frame F(t) = F0 A(t) and its first two derivatives.
  MotionState<D> state(double t) const;
  Hom<D> pose(double t) const;

 private:
  // d^m/dt^m F_n(t^n M_X), m = 0, 1, 2 (the kernels of mittag_leffler.hpp).
  Hom<D> own(double t, int m) const;

  int n_;
  Hom<D> x_, r_, r_inv_, m_;
  HomogeneousFunction<D> generator_;  // functions of M_X
  bool principal_;
};

/// The order-n motion from rest through p0 and p1 (1 <= order <= mittag_leffler::kMaxOrder),
/// returned only once it meets both poses: within thresholds::kPoseResidual eps of their scale,
/// or else, solved again in the rigid frame of the first pose, the closer of the two within the
/// bound their conditioning allows (as solve_principal, solve.hpp). Fails with degenerate-pose,
/// no-real-solution (n <= 2: an eigenvalue of G1 on the cut, naming it), ill-conditioned (with the
/// residual) or invalid-input (beyond double range).
template <int D>
Result<OrderNMotion<D>> solve_order_n_rest(int order, const Vertices<D>& p0, const Vertices<D>& p1);

extern template class OrderNMotion<2>;
extern template class OrderNMotion<3>;

}  // namespace uam
