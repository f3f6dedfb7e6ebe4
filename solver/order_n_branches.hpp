// Every real order-n motion from rest through two poses within a root bound (docs/math.md,
// "Order-n motions from rest: other real roots"), n >= 3: the motion from rest is A(t) =
// F_n(t^n M) for any M with F_n(M) = G1, and M is real wherever each real eigenvalue of G1 takes
// a real root of F_n(x) = lambda and each conjugate pair conjugate roots. From n = 3 on F_n
// oscillates without bound on the negative axis, so a real lambda has a real root in every
// oscillation: the list takes each real root with |x|^(1/n) <= kOrderRootBound.
#pragma once

#include <string>
#include <vector>

#include "solver/order_n.hpp"

namespace uam {

/// The roots searched: |x|^(1/n) <= this, 6 pi: for n = 3 the real roots lie ~ 2 pi / sqrt 3
/// apart in |x|^(1/3), so about five per real eigenvalue.
inline constexpr double kOrderRootBound = 6.0 * 3.14159265358979323846;

template <int D>
struct OrderNListed {
  OrderNMotion<D> motion;
  std::vector<double> roots;  // the real root taken at each simple real eigenvalue, in order
  double measure = 0.0;       // the integral over [0, 1] of |A^(n)|_F^2, first pose's frame
  bool is_default = false;    // the motion solve_order_n_rest returns
};

template <int D>
struct OrderNList {
  std::vector<OrderNListed<D>> motions;  // in increasing measure
  bool complete = false;                 // every root within the bound, for every eigenvalue
  std::string searched;
};

/// The list for order >= 3, each motion checked at its poses as solve_order_n_rest checks its
/// answer. Complex eigenvalues keep their principal root, and eigenvalues that are repeated (or
/// at 1, the corner's) keep theirs, so the list is complete only where every eigenvalue of G1's
/// linear part is real and simple and away from 1. Fails as solve_order_n_rest does, and with
/// invalid-input for order < 3.
template <int D>
Result<OrderNList<D>> solve_all_order_n_rest(int order, const Vertices<D>& p0,
                                             const Vertices<D>& p1);

}  // namespace uam
