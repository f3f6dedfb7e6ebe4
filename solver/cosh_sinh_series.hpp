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

namespace detail {

// C(t), S(t) of a homogeneous K (last row zero), entire in K: their Taylor series in
// Y = (t / 2^m)^2 K with |Y|_inf <= 1 (kKeyTimeTaylorTerms terms: the remainder is below
// 1 / (2 n)! < 1e-24) by Horner's rule, then m doublings C(2h) = 2 C(h)^2 - I,
// S(2h) = 2 S(h) C(h). The derivatives follow each step by the product rule (dY = h^2 E_j),
// which is the block-triangular identity f([[K, E], [0, K]]) = [[f(K), L_f(K, E)], [0, f(K)]]
// carried out block by block. Two structures make them cheap: E_j M is row b of M moved to
// row a, and Y and every derivative have a zero last row, so that only their top D rows are
// multiplied.
template <int D>
inline CoshSinhc<D> cosh_sinhc(const Hom<D>& k, double t, bool derivatives, double scale) {
  const double size = t * t * k.cwiseAbs().rowwise().sum().maxCoeff();
  int doublings = 0;
  double h = t;
  while (size > std::ldexp(1.0, 2 * doublings) && doublings < thresholds::kKeyTimeMaxDoublings) {
    ++doublings;
    h *= 0.5;
  }
  const Hom<D> y = h * h * k, identity = Hom<D>::Identity();
  const auto y_top = y.template topRows<D>();
  const std::size_t n = derivatives ? static_cast<std::size_t>(kUnknowns(D)) : 0;
  const double dy = h * h * scale;
  CoshSinhc<D> r{identity, identity, std::vector<Hom<D>>(n, Hom<D>::Zero()),
                 std::vector<Hom<D>>(n, Hom<D>::Zero())};
  // Horner in Y: C = sum Y^k / (2k)!, S / h = sum Y^k / (2k + 1)!.
  for (int j = thresholds::kKeyTimeTaylorTerms; j >= 1; --j) {
    const double to_c = 1.0 / double((2 * j) * (2 * j - 1)),
                 to_s = 1.0 / double((2 * j + 1) * (2 * j));
    for (std::size_t i = 0; i < n; ++i) {
      const int a = static_cast<int>(i) / (D + 1), b = static_cast<int>(i) % (D + 1);
      Hom<D>& dc = r.dc[i];
      Hom<D>& ds = r.ds[i];
      dc.template topRows<D>() = (y_top * dc).eval();
      ds.template topRows<D>() = (y_top * ds).eval();
      dc.row(a) += dy * r.c.row(b);
      ds.row(a) += dy * r.s.row(b);
      dc *= to_c;
      ds *= to_s;
    }
    r.c.template topRows<D>() = (identity.template topRows<D>() + y_top * r.c * to_c).eval();
    r.s.template topRows<D>() = (identity.template topRows<D>() + y_top * r.s * to_s).eval();
  }
  r.s *= h;
  for (std::size_t i = 0; i < n; ++i) r.ds[i] *= h;
  for (int m = 0; m < doublings; ++m) {
    for (std::size_t i = 0; i < n; ++i) {
      const Hom<D> dc = r.dc[i];
      r.dc[i].template topRows<D>() =
          2.0 * (dc.template topRows<D>() * r.c + r.c.template topRows<D>() * dc);
      r.ds[i].template topRows<D>() =
          2.0 * (r.ds[i].template topRows<D>() * r.c + r.s.template topRows<D>() * dc);
    }
    r.s = 2.0 * r.s * r.c;
    r.c = 2.0 * r.c * r.c - identity;
  }
  return r;
}

}  // namespace detail

template <int D>
inline CoshSinhc<D> cosh_sinhc(const Hom<D>& k, double t) {
  return detail::cosh_sinhc<D>(k, t, false, 0.0);
}

template <int D>
inline CoshSinhc<D> cosh_sinhc_derivatives(const Hom<D>& k, double t, double scale = 1.0) {
  return detail::cosh_sinhc<D>(k, t, true, scale);
}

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
