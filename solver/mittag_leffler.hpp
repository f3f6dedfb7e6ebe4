// The Mittag-Leffler functions F_n(x) = E_n(x) = sum_j x^j / (n j)! behind the order-n motions
// from rest, A(t) = F_n(t^n M) (docs/math.md, "Order-n motions from rest"): F_1 = exp,
// F_2(x) = cosh(sqrt x), and for every n the sum over the n-th roots of unity w^k,
//   F_n(x) = (1/n) sum_k exp(w^k y),  y^n = x  (any n-th root: the sum does not depend on it),
// with the inverse on its principal branch and the kernels the solver lifts to matrices.
#pragma once

#include <optional>

#include "solver/kernels.hpp"

namespace uam::mittag_leffler {

/// The orders the solver takes (1: the SAM, 2: the UAM from rest).
inline constexpr int kMinOrder = 1;
inline constexpr int kMaxOrder = 6;

/// F_n(x) and its first two derivatives in x.
struct Derivatives {
  cplx value, first, second;
};
/// Cost: about 80 / n terms of the power series while |x|^(1/n) <= kSeriesReach, else n complex
/// exponentials. Real for real x.
Derivatives derivatives(int n, cplx x);

/// The first critical point x_c < 0 of F_n on the negative axis and its value lambda_c = F_n(x_c),
/// a local minimum: the end of the principal inverse's branch cut (-inf, lambda_c] (docs/math.md,
/// "Order-n motions from rest"). n = 1 has none: exp decreases to its asymptotic value 0, which
/// ends the log's cut (x = -inf, lambda = 0).
struct CriticalPoint {
  double x, value;
};
CriticalPoint first_critical_point(int n);

/// The principal inverse F_n^-1(z): the continuation of the local inverse at F_n(0) = 1 along
/// the segment [1, z]. F_n' has only real negative zeros (n >= 2), so it exists for every z off
/// the cut (-inf, lambda_c], and is real on (lambda_c, inf); nothing on the cut.
std::optional<cplx> principal_inverse(int n, cplx z);

/// For a real z <= lambda_c and n >= 3 (where F_n's oscillations on the negative axis grow without
/// bound, so that every real z is a value): the real root x of F_n(x) = z nearest 0, and the
/// distance from z to the nearer critical value that ends the monotone piece of F_n holding x
/// (the radius of the local inverse there). Nothing for n <= 2 (exp > 0, |cos| <= 1) or z off the
/// cut, or where no such root is within double range.
struct RealRoot {
  double x, reach;
};
std::optional<RealRoot> nearest_real_root(int n, double z);

/// d^m/dt^m F_n(t^n u), m = 0, 1, 2: entire in u, the motion A(t) = F_n(t^n M) and its first two
/// time derivatives at the eigenvalues u of M; (1/n) sum_k (w^k r)^m exp(w^k t r), r^n = u.
/// For -n < m < 0 the same sum is the m-fold antiderivative c_-m(t; u) = sum_j t^(n j - m) u^j /
/// (n j - m)!, the solution of c^(n) = c u with c^(k)(0) = 1 at k = -m and 0 otherwise: the
/// motions with free initial derivatives are sums of these (docs/math.md).
class MittagLefflerKernel final : public Kernel {
 public:
  MittagLefflerKernel(int n, double t, int m) : n_(n), t_(t), m_(m) {}
  cplx value(cplx u) const override;
  double cluster_radius(cplx u) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;

 private:
  int n_;
  double t_;
  int m_;
};

/// F_n^-1 on its principal branch, cut (-inf, lambda_c] (n = 1: log, cut (-inf, 0]). With
/// `continued`, a real z on the cut takes its nearest_real_root instead (n >= 3), so that a real
/// matrix with a real eigenvalue there still has a real generator M (docs/math.md, "Order-n
/// motions from rest").
class MittagLefflerInverseKernel final : public Kernel {
 public:
  MittagLefflerInverseKernel(int n, bool continued) : n_(n), continued_(continued) {}
  cplx value(cplx z) const override;
  double cluster_radius(cplx z) const override;
  TaylorCentre centre(cplx mean, double spread) const override;
  void taylor(cplx c, int order, cplx* out) const override;
  void taylor_in_units(cplx c, int order, double unit, cplx* out) const override;

 private:
  bool on_continued_branch(cplx z) const;
  int n_;
  bool continued_;
};

}  // namespace uam::mittag_leffler
