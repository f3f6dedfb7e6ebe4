// Order-n motions from rest (docs/math.md, "Order-n motions from rest"; the thesis's ch. 6,
// "Generalization of ideas"): constant n-th local derivative, A^(n) = A M, from A(0) = I with
// A^(k)(0) = 0 for 0 < k < n, through A(1) = G1 = F0^-1 F1. Then
//   A(t) = F_n(t^n M),  M = F_n^-1(G1),  F_n(x) = sum_j x^j / (n j)!  (mittag_leffler.hpp),
// n = 1 the SAM (F_1 = exp) and n = 2 the UAM from rest (F_2 = cosh sqrt). M is the primary
// function of G1 on the principal branch of F_n^-1, whose cut is (-inf, lambda_c(n)]; for n >= 3
// a real eigenvalue on the cut takes the real root nearest 0 instead, so that a real M exists for
// every G1 whose eigenvalues on the cut are simple there (docs/math.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "solver/matrix_function.hpp"
#include "solver/pose.hpp"
#include "solver/types.hpp"

namespace uam {

template <int D>
class OrderNMotion {
 public:
  /// The motion X A_X(t) R, A_X(t) = F_n(t^n M_X) + sum_k D_k c_k(t; M_X) with D_k = A_X^(k)(0),
  /// k = 1 .. n - 1 (`initial`; empty: from rest), M_X the generator in the frame X of the
  /// solve, F0 = X R (R = I when solved in F0 itself; docs/math.md, "Solving in the rigid
  /// frame").
  OrderNMotion(int order, const Hom<D>& x, const Hom<D>& r, const Hom<D>& m_x, bool principal,
               std::vector<Hom<D>> initial = {});

  int order() const { return n_; }
  /// Whether every eigenvalue took the principal branch of F_n^-1.
  bool principal() const { return principal_; }
  /// M = A^-1 A^(n), constant, in the first pose's frame (corner 0).
  const Hom<D>& local_derivative() const { return m_; }
  /// A^(k)(0), k = 1 .. n - 1, relative to the first pose (empty: from rest).
  std::vector<Hom<D>> initial_derivatives() const;
  /// F0, the frame of the first pose.
  Hom<D> world_from_local0() const { return x_ * r_; }

  /// A(t), A'(t), A''(t) relative to the first pose.
  MotionState<D> relative_state(double t) const;
  /// The world frame F(t) = F0 A(t) and its first two derivatives.
  MotionState<D> state(double t) const;
  Hom<D> pose(double t) const;

 private:
  // d^m/dt^m A_X(t), m = 0, 1, 2 (the kernels of mittag_leffler.hpp).
  Hom<D> own(double t, int m) const;

  int n_;
  Hom<D> x_, r_, r_inv_, m_;
  HomogeneousFunction<D> generator_;  // functions of M_X
  bool principal_;
  std::vector<Hom<D>> initial_;  // D_k in the frame X
};

/// max |P(t) - P_t| / scale at t = 0 and 1 (infinity where a vertex is not finite).
template <int D>
double pose_residual_at_ends(const OrderNMotion<D>& motion, const Vertices<D>& p0,
                             const Vertices<D>& p1, double scale);

/// The integral over [0, 1] of |A^(n)(t)|_F^2 = |A(t) M|_F^2 in the first pose's frame (Simpson's
/// rule, 32 intervals): the size of the motion's n-th derivative, which orders a list of motions.
template <int D>
double derivative_measure(const OrderNMotion<D>& motion);

/// The order-n motion from rest through p0 and p1 (1 <= order <= mittag_leffler::kMaxOrder),
/// returned only once it meets both poses: within thresholds::kPoseResidual eps of their scale,
/// or else, solved again in the rigid frame of the first pose, the closer of the two within the
/// bound their conditioning allows (as solve_principal, solve.hpp). Fails with degenerate-pose,
/// no-real-solution (n <= 2: an eigenvalue of G1 on the cut, naming it), ill-conditioned (with the
/// residual) or invalid-input (beyond double range).
template <int D>
Result<OrderNMotion<D>> solve_order_n_rest(int order, const Vertices<D>& p0, const Vertices<D>& p1);

/// The order-3 motion through four poses at increasing times t0 < t1 < t2 < t3 (by default
/// 0, 1/3, 2/3, 1), with free initial velocity and acceleration, read in normalised time
/// s = (t - t0) / (t3 - t0) (docs/math.md, "Through n + 1 poses"): M from damped Newton on what
/// the last pose is missed by, V and W following linearly from the middle two; seeded by the
/// cubic through the poses (its third derivative), by the motion from rest through P0 and P3,
/// and by M = 0, in that order. Returned only once it meets all four poses; not-found where no
/// seed converges (no proof says that no real motion exists).
template <int D>
Result<OrderNMotion<D>> solve_order_3_through_four(const std::vector<Vertices<D>>& poses,
                                                   std::array<double, 4> times = {0.0, 1.0 / 3.0,
                                                                                  2.0 / 3.0, 1.0});

/// One motion of solve_all_order_3_through_four's list.
template <int D>
struct OrderThreeListed {
  OrderNMotion<D> motion;
  double measure = 0.0;     // the integral over normalised time of |A'''|_F^2, first pose's frame
  bool is_default = false;  // the motion solve_order_3_through_four returns
};

template <int D>
struct OrderThreeList {
  std::vector<OrderThreeListed<D>> motions;  // in increasing measure; empty: none found
  std::string searched;                      // the seeds, and that the list may be incomplete
};

/// Every order-3 motion through the four poses that Newton reaches from the default's seeds and
/// from random moves of the cubic's seed (fixed random seed), distinct by M, each checked as
/// solve_order_3_through_four checks its answer. The list may lack real motions (`searched`);
/// it fails only on the poses (invalid-input, degenerate-pose).
template <int D>
Result<OrderThreeList<D>> solve_all_order_3_through_four(const std::vector<Vertices<D>>& poses,
                                                         std::array<double, 4> times = {
                                                             0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0});

extern template class OrderNMotion<2>;
extern template class OrderNMotion<3>;

}  // namespace uam
