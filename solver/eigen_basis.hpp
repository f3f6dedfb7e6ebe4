// The eigenvectors of a homogeneous X = [[M, t], [0, c]] (G1 or c with corner 1, L or K with
// corner 0) in closed form, for f(X) = P f(Lambda) P^-1 where they are well conditioned: one
// scalar function value per eigenvalue (pair) instead of divided differences.
//   eigenvalue lambda of M:  [v; 0] with v from (M - lambda I): in 2D the larger of
//                            (m01, lambda - m00) and (lambda - m11, m10); in 3D the largest
//                            cross product of two rows;
//   the corner c:            [-(M - c I)^-1 t; 1].
// Accepted only when every residual is at rounding level and kappa(P) is small
// (thresholds.hpp); otherwise the caller keeps the divided-difference path.
#pragma once

#include <optional>

#include "solver/kernels.hpp"
#include "solver/spectrum.hpp"
#include "solver/thresholds.hpp"

namespace uam {

template <int D>
struct EigenBasis {
  using CMat = Eigen::Matrix<cplx, D + 1, D + 1>;
  CMat p, p_inv;                  // X = P diag(value) P^-1
  std::array<cplx, D + 1> value;  // value[D]: the corner
  bool pair = false;              // value[1] = conj value[0], column 1 = conj column 0
};

template <int D>
std::optional<EigenBasis<D>> eigen_basis(const Hom<D>& x, const Spectrum& s) {
  using CMat = typename EigenBasis<D>::CMat;
  using CVec = Eigen::Matrix<cplx, D, 1>;
  const Lin<D> m = x.template topLeftCorner<D, D>();
  const double x_norm = x.cwiseAbs().rowwise().sum().maxCoeff();
  if (!(x_norm > 0.0) || !std::isfinite(x_norm)) return std::nullopt;
  EigenBasis<D> b;
  b.pair = s.has_pair;
  b.p = CMat::Zero();
  for (int k = 0; k < D; ++k) {
    const cplx lambda = s.node[k];
    const Eigen::Matrix<cplx, D, D> n =
        m.template cast<cplx>() - lambda * Eigen::Matrix<cplx, D, D>::Identity();
    CVec v;
    if constexpr (D == 2) {
      const CVec a(n(0, 1), -n(0, 0)), c(-n(1, 1), n(1, 0));
      v = a.cwiseAbs().maxCoeff() >= c.cwiseAbs().maxCoeff() ? a : c;
    } else {
      // The bilinear cross product (Eigen's cross() conjugates complex vectors): r . v = 0.
      auto cross = [](const CVec& a, const CVec& c) {
        return CVec(a(1) * c(2) - a(2) * c(1), a(2) * c(0) - a(0) * c(2),
                    a(0) * c(1) - a(1) * c(0));
      };
      const CVec r0 = n.row(0).transpose(), r1 = n.row(1).transpose(), r2 = n.row(2).transpose();
      const CVec c01 = cross(r0, r1), c02 = cross(r0, r2), c12 = cross(r1, r2);
      v = c01;
      if (c02.cwiseAbs().maxCoeff() > v.cwiseAbs().maxCoeff()) v = c02;
      if (c12.cwiseAbs().maxCoeff() > v.cwiseAbs().maxCoeff()) v = c12;
    }
    const double size = v.cwiseAbs().maxCoeff();
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    v /= size;
    const double residual = (m.template cast<cplx>() * v - lambda * v).cwiseAbs().maxCoeff();
    if (!(residual <= thresholds::kBasisResidual * thresholds::kEps * x_norm)) return std::nullopt;
    b.p.template block<D, 1>(0, k) = v;
    b.value[k] = lambda;
  }
  // The corner's eigenvector [-(M - c I)^-1 t; 1].
  const Eigen::FullPivLU<Lin<D>> lu(m - x(D, D) * Lin<D>::Identity());
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix<double, D, 1> u = -lu.solve(x.template topRightCorner<D, 1>());
  if (!u.allFinite()) return std::nullopt;
  b.p.template block<D, 1>(0, D) = u.template cast<cplx>();
  b.p(D, D) = 1.0;
  b.p.col(D) /= std::max(1.0, u.cwiseAbs().maxCoeff());  // unit columns: kappa is scale-aware
  b.value[D] = x(D, D);
  b.p_inv = b.p.inverse();
  // A repeated eigenvalue can give the same eigenvector twice: P is singular and its computed
  // inverse non-finite (whose NaNs a max would skip) or not an inverse at all.
  if (!b.p_inv.allFinite()) return std::nullopt;
  if (!((b.p * b.p_inv - CMat::Identity()).cwiseAbs().maxCoeff() <= 1e-12)) return std::nullopt;
  const double kappa =
      b.p.cwiseAbs().rowwise().sum().maxCoeff() * b.p_inv.cwiseAbs().rowwise().sum().maxCoeff();
  if (!(kappa <= thresholds::kMaxBasisCondition)) return std::nullopt;
  return b;
}

/// Re(P diag(f(lambda)) P^-1) with the last row exactly [0 .. 0, f(corner)]: f(X) on the
/// basis (the principal branch where f has one; the caller has checked the cut).
template <int D>
Hom<D> apply(const EigenBasis<D>& b, const Kernel& f) {
  typename EigenBasis<D>::CMat m;
  for (int i = 0; i <= D; ++i) m.col(i) = b.p.col(i) * f.value(b.value[i]);
  Hom<D> r = (m * b.p_inv).real();
  r.row(D).setZero();
  r(D, D) = f.value(b.value[D]).real();
  return r;
}

}  // namespace uam
