// PencilMotion (pencil_motion.hpp), compiled once for D = 2 and 3.
#include "solver/pencil_motion.hpp"

#include <cmath>

namespace uam {

namespace pencil_detail {

// Coefficients c_k of det(E1 - l E0) = sum_k c_k l^k, each a sum of determinants whose columns
// are taken from E0 (with sign -1) or E1: O(1) data, O(eps) rounding for unit-size edges.
template <int D>
std::array<double, D + 1> characteristic(const Lin<D>& e0, const Lin<D>& e1) {
  std::array<double, D + 1> c{};
  for (int mask = 0; mask < (1 << D); ++mask) {
    Lin<D> m;
    int from0 = 0;
    for (int j = 0; j < D; ++j) {
      const bool zero = (mask >> j) & 1;
      m.col(j) = zero ? e0.col(j) : e1.col(j);
      from0 += zero;
    }
    c[from0] += (from0 % 2 ? -1.0 : 1.0) * m.determinant();
  }
  return c;
}

// Newton's method on the polynomial, from the eigenvalue of G1 (kept while the residual falls).
template <int D>
cplx polish(const std::array<double, D + 1>& c, cplx l) {
  auto eval = [&](cplx z, cplx* dp) {
    cplx p = c[D], d = 0.0;
    for (int k = D - 1; k >= 0; --k) {
      d = d * z + p;
      p = p * z + c[k];
    }
    *dp = d;
    return p;
  };
  cplx dp;
  cplx p = eval(l, &dp);
  for (int it = 0; it < thresholds::kPencilNewtonSteps && dp != cplx(0.0); ++it) {
    const cplx next = l - p / dp;
    cplx dn;
    const cplx pn = eval(next, &dn);
    if (!(std::abs(pn) < std::abs(p))) break;
    l = next, p = pn, dp = dn;
  }
  return l;
}

}  // namespace pencil_detail

template <int D>
std::optional<PencilMotion<D>> PencilMotion<D>::build(const Hom<D>& f0, const Hom<D>& f1,
                                                      bool steady) {
  using CVec = Eigen::Matrix<cplx, D, 1>;
  using CLin = Eigen::Matrix<cplx, D, D>;
  const Lin<D> e0 = f0.template topLeftCorner<D, D>(), e1 = f1.template topLeftCorner<D, D>();
  const Eigen::Matrix<double, D, 1> o0 = f0.template topRightCorner<D, 1>(),
                                    o1 = f1.template topRightCorner<D, 1>();
  // Unit-size edges: the pencil's eigenvectors do not change, its eigenvalues scale by s0 / s1.
  const double s0 = e0.cwiseAbs().maxCoeff(), s1 = e1.cwiseAbs().maxCoeff();
  if (!(s0 > 0) || !(s1 > 0) || !std::isfinite(s0) || !std::isfinite(s1)) return std::nullopt;
  const Lin<D> a = e0 / s0, b = e1 / s1;
  const auto coeff = pencil_detail::characteristic<D>(a, b);
  const Spectrum guess = linear_spectrum<D>(relative_motion<D>(f0, f1));
  PencilMotion m;
  m.steady_ = steady;
  CMat x = CMat::Zero();
  for (int k = 0; k < D; ++k) {
    // Eigenvalue of (b, a) is lambda s0 / s1.
    const cplx mu = pencil_detail::polish<D>(coeff, guess.node[k] * (s0 / s1));
    const cplx lambda = mu * (s1 / s0);
    const CLin n = b.template cast<cplx>() - mu * a.template cast<cplx>();
    CVec v;
    if constexpr (D == 2) {
      const CVec r(n(0, 1), -n(0, 0)), c(-n(1, 1), n(1, 0));
      v = r.cwiseAbs().maxCoeff() >= c.cwiseAbs().maxCoeff() ? r : c;
    } else {
      auto cross = [](const CVec& p, const CVec& q) {  // bilinear: r . v = 0
        return CVec(p(1) * q(2) - p(2) * q(1), p(2) * q(0) - p(0) * q(2),
                    p(0) * q(1) - p(1) * q(0));
      };
      const CVec r0 = n.row(0).transpose(), r1 = n.row(1).transpose(), r2 = n.row(2).transpose();
      v = cross(r0, r1);
      for (const CVec& c : {cross(r0, r2), cross(r1, r2)})
        if (c.cwiseAbs().maxCoeff() > v.cwiseAbs().maxCoeff()) v = c;
    }
    const double size = v.cwiseAbs().maxCoeff();
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    v /= size;
    const double residual = (n * v).cwiseAbs().maxCoeff();
    if (!(residual <= thresholds::kBasisResidual * thresholds::kEps * (1.0 + std::abs(mu))))
      return std::nullopt;
    if (steady ? (lambda.imag() == 0.0 && lambda.real() <= 0.0)
               : (lambda.imag() == 0.0 && lambda.real() <= -1.0))
      return std::nullopt;
    m.lambda_[k] = lambda;
    m.theta_[k] = steady ? std::log(lambda) : std::acosh(lambda);
    x.template block<D, 1>(0, k) = v;
  }
  // The homogeneous eigenvalue 1: x = [z; 1] with (E1 - E0) z = o0 - o1.
  const Eigen::FullPivLU<Lin<D>> lu(e1 - e0);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix<double, D, 1> z = lu.solve(o0 - o1);
  if (!z.allFinite()) return std::nullopt;
  x.template block<D, 1>(0, D) = z.template cast<cplx>();
  x(D, D) = 1.0;
  x.col(D) /= std::max(1.0, z.cwiseAbs().maxCoeff());
  m.lambda_[D] = 1.0;
  m.theta_[D] = 0.0;
  m.x_inv_ = x.inverse();
  if (!m.x_inv_.allFinite()) return std::nullopt;
  const double kappa =
      x.cwiseAbs().rowwise().sum().maxCoeff() * m.x_inv_.cwiseAbs().rowwise().sum().maxCoeff();
  if (!(kappa <= thresholds::kMaxPencilBasisCondition)) return std::nullopt;
  // An inverse to the accuracy its condition allows (a singular X gives garbage, not this).
  if (!((x * m.x_inv_ - CMat::Identity()).cwiseAbs().maxCoeff() <=
        thresholds::kBasisResidual * thresholds::kEps * kappa))
    return std::nullopt;
  for (int i = 0; i <= D; ++i) {
    m.from_f1_[i] = std::abs(m.lambda_[i]) > 1.0;
    m.columns_.col(i) = (m.from_f1_[i] ? f1 : f0).template cast<cplx>() * x.col(i);
  }
  // Both poses reproduced within the accuracy their conditioning allows.
  const double bar = thresholds::kPencilBoundary * thresholds::kEps * frame_condition<D>(f0) *
                     std::max(f0.cwiseAbs().maxCoeff(), f1.cwiseAbs().maxCoeff());
  if (!((m.pose(0.0) - f0).cwiseAbs().maxCoeff() <= bar) ||
      !((m.pose(1.0) - f1).cwiseAbs().maxCoeff() <= bar))
    return std::nullopt;
  return m;
}

template <int D>
Hom<D> PencilMotion<D>::evaluate(double t, int order) const {
  CMat scaled;
  for (int i = 0; i <= D; ++i) {
    const cplx th = theta_[i];
    cplx w;
    if (steady_) {
      w = std::exp(t * th);
      if (order >= 1) w *= th;
      if (order == 2) w *= th;
    } else {
      w = order == 1 ? th * std::sinh(t * th) : std::cosh(t * th);
      if (order == 2) w *= th * th;
    }
    if (from_f1_[i]) w /= lambda_[i];
    scaled.col(i) = columns_.col(i) * w;
  }
  return with_last_row<D>((scaled * x_inv_).real(), order == 0 ? 1.0 : 0.0);
}

template <int D>
MotionState<D> PencilMotion<D>::state(double t) const {
  return MotionState<D>{evaluate(t, 0), evaluate(t, 1), evaluate(t, 2)};
}

template class PencilMotion<2>;
template class PencilMotion<3>;

}  // namespace uam
