// The eigenbasis in closed form (eigen_basis.hpp), compiled once for D = 2 and 3.
#include "solver/eigen_basis.hpp"

#include <algorithm>
#include <cmath>

namespace uam {

template <int D>
double basis_condition(const EigenBasis<D>& b) {
  return l1_abs(b.q).rowwise().sum().maxCoeff() * l1_abs(b.q_inv).rowwise().sum().maxCoeff();
}

namespace {

// The 2x2 case in real arithmetic: a complex pair needs one eigenvector v (the other is conj
// v), a real pair two real ones; Q^-1 = [[q11, -q01], [-q10, q00]] / det Q. A singular or
// nearly singular Q (a repeated eigenvector) has det Q = 0 or a kappa beyond the bar.
std::optional<EigenBasis<2>> eigen_basis_2x2(const Lin<2>& m, const Spectrum& s,
                                             double residual_bar, double max_condition) {
  EigenBasis<2> b;
  b.pair = s.has_pair;
  // The larger of the candidates (m01, lambda - m00) and (lambda - m11, m10), both orthogonal
  // to a row of M - lambda I, at unit L1 size; nothing if both vanish or overflow.
  auto eigenvector = [&](cplx lambda) -> std::optional<Eigen::Vector2cd> {
    const cplx a0 = m(0, 1), a1 = lambda - m(0, 0), c0 = lambda - m(1, 1), c1 = m(1, 0);
    const double size_a = std::max(l1_size(a0), l1_size(a1)),
                 size_c = std::max(l1_size(c0), l1_size(c1));
    const double size = std::max(size_a, size_c);
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    const double scale = 1.0 / size;  // any scale will do: within rounding of unit L1 size
    const cplx v0 = (size_a >= size_c ? a0 : c0) * scale, v1 = (size_a >= size_c ? a1 : c1) * scale;
    // The residual (M - lambda I) v, with M real: each product by a real entry is two.
    const cplx r0 = m(0, 0) * v0 + m(0, 1) * v1 - lambda * v0;
    const cplx r1 = m(1, 0) * v0 + m(1, 1) * v1 - lambda * v1;
    if (!(std::max(l1_size(r0), l1_size(r1)) <= residual_bar)) return std::nullopt;
    return Eigen::Vector2cd(v0, v1);
  };
  const auto v0 = eigenvector(s.node[0]);
  if (!v0) return std::nullopt;
  b.value[0] = s.node[0];
  b.q.col(0) = *v0;
  if (b.pair) {
    b.value[1] = std::conj(s.node[0]);
    b.q.col(1) = v0->conjugate();
  } else {
    const auto v1 = eigenvector(s.node[1]);
    if (!v1) return std::nullopt;
    b.value[1] = s.node[1];
    b.q.col(1) = *v1;
  }
  const cplx det = b.q(0, 0) * b.q(1, 1) - b.q(0, 1) * b.q(1, 0);
  const double det_size = det.real() * det.real() + det.imag() * det.imag();  // no hypot
  if (!(det_size > 0.0) || !std::isfinite(det_size)) return std::nullopt;
  const cplx inv_det = std::conj(det) / det_size;  // |det| <= 2: det_size cannot overflow
  b.q_inv << b.q(1, 1), -b.q(0, 1), -b.q(1, 0), b.q(0, 0);
  b.q_inv *= inv_det;
  if (!b.q_inv.allFinite()) return std::nullopt;
  if (!(basis_condition<2>(b) <= max_condition)) return std::nullopt;
  return b;
}

// The 3x3 case with a deflated spectrum: U^T M U = [[mu, w^T], [0, B]] (U = s.deflation, mu =
// node 2). The eigenvectors of B (its nodes 0, 1) come from the 2x2 closed form and lift to
// U [w^T u / (lambda - mu), u]; mu's is U's first column. Unlike cross products of the rows of
// M - lambda I, which are all small when B has two nearly equal eigenvalues (a turn near a half
// turn: M - lambda I nearly of rank one), this keeps a backward-stable pair of eigenvectors.
std::optional<EigenBasis<3>> deflated_eigen_basis(const Lin<3>& m, const Spectrum& s,
                                                  double residual_bar, double max_condition) {
  using CVec = EigenBasis<3>::CVec;
  const Eigen::Matrix<double, 3, 2> u = s.deflation.rightCols<2>();
  const Eigen::Matrix2d block = u.transpose() * m * u;
  const Eigen::RowVector2d w = s.deflation.col(0).transpose() * m * u;
  const double mu = s.node[2].real();
  Spectrum inner;
  inner.node[0] = s.node[0];
  inner.node[1] = s.node[1];
  inner.size = 2;
  inner.has_pair = s.has_pair;
  const auto b2 = eigen_basis_2x2(block, inner, residual_bar, max_condition);
  if (!b2) return std::nullopt;
  EigenBasis<3> b;
  b.pair = s.has_pair;
  for (int k = 0; k < 2; ++k) {
    const cplx lambda = b2->value[k];
    const Eigen::Vector2cd uk = b2->q.col(k);
    const cplx x = (w.cast<cplx>() * uk)(0) * hyperbolic::reciprocal(lambda - mu);
    CVec v = s.deflation.cast<cplx>() * CVec(x, uk(0), uk(1));
    const double size = l1_abs(v).maxCoeff();
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    b.q.col(k) = v / size;
    b.value[k] = lambda;
  }
  b.q.col(2) = s.deflation.col(0).cast<cplx>();
  b.value[2] = s.node[2];
  const EigenBasis<3>::CLin mc = m.cast<cplx>();
  for (int k = 0; k < 3; ++k)
    if (!(l1_abs(CVec((mc - b.value[k] * EigenBasis<3>::CLin::Identity()) * b.q.col(k)))
              .maxCoeff() <= residual_bar))
      return std::nullopt;
  b.q_inv = b.q.inverse();
  if (!b.q_inv.allFinite()) return std::nullopt;
  if (!(basis_condition<3>(b) <= max_condition)) return std::nullopt;
  return b;
}

// The 3x3 case: each eigenvector the largest cross product of two rows of M - lambda I.
std::optional<EigenBasis<3>> eigen_basis_3x3(const Lin<3>& m, const Spectrum& s,
                                             double residual_bar, double max_condition) {
  using CLin = EigenBasis<3>::CLin;
  using CVec = EigenBasis<3>::CVec;
  if (s.deflated)
    if (auto b = deflated_eigen_basis(m, s, residual_bar, max_condition)) return b;
  EigenBasis<3> b;
  b.pair = s.has_pair;
  const CLin mc = m.cast<cplx>();
  // The bilinear cross product (Eigen's cross() conjugates complex vectors): r . v = 0.
  auto cross = [](const CVec& a, const CVec& c) {
    return CVec(a(1) * c(2) - a(2) * c(1), a(2) * c(0) - a(0) * c(2), a(0) * c(1) - a(1) * c(0));
  };
  for (int k = 0; k < 3; ++k) {
    const cplx lambda = s.node[k];
    const CLin n = mc - lambda * CLin::Identity();
    const CVec r0 = n.row(0).transpose(), r1 = n.row(1).transpose(), r2 = n.row(2).transpose();
    const CVec c01 = cross(r0, r1), c02 = cross(r0, r2), c12 = cross(r1, r2);
    CVec v = c01;
    if (l1_abs(c02).maxCoeff() > l1_abs(v).maxCoeff()) v = c02;
    if (l1_abs(c12).maxCoeff() > l1_abs(v).maxCoeff()) v = c12;
    const double size = l1_abs(v).maxCoeff();
    if (!(size > 0.0) || !std::isfinite(size)) return std::nullopt;
    v /= size;
    if (!(l1_abs(CVec(n * v)).maxCoeff() <= residual_bar)) return std::nullopt;
    b.q.col(k) = v;
    b.value[k] = lambda;
  }
  b.q_inv = b.q.inverse();
  // A repeated eigenvalue can give the same eigenvector twice: Q is singular and its computed
  // inverse non-finite (whose NaNs a max would skip) or huge. Once kappa(Q) <= 64 the cofactor
  // inverse is an inverse to ~kappa eps (|Q Q^-1 - I| ~ 1e-14), so kappa is the only test left.
  if (!b.q_inv.allFinite()) return std::nullopt;
  if (!(basis_condition<3>(b) <= max_condition)) return std::nullopt;
  return b;
}

}  // namespace

template <int D>
std::optional<EigenBasis<D>> eigen_basis(const Lin<D>& m, const Spectrum& s, double max_condition) {
  using CLin = typename EigenBasis<D>::CLin;
  const double m_norm = m.cwiseAbs().rowwise().sum().maxCoeff();
  if (!(m_norm > 0.0) || !std::isfinite(m_norm)) return std::nullopt;
  const double residual_bar = thresholds::kBasisResidual * thresholds::kEps * m_norm;
  // Nearly scalar M (a similarity's c, a pure translation's G1): any basis is an eigenbasis of
  // the scalar matrix tau I within rounding of M.
  const double tau = m.trace() / D;
  if ((m - tau * Lin<D>::Identity()).cwiseAbs().rowwise().sum().maxCoeff() <= residual_bar) {
    EigenBasis<D> b;
    b.q = b.q_inv = CLin::Identity();
    b.value.fill(tau);
    return b;
  }
  if constexpr (D == 2) {
    return eigen_basis_2x2(m, s, residual_bar, max_condition);
  } else {
    return eigen_basis_3x3(m, s, residual_bar, max_condition);
  }
}

template std::optional<EigenBasis<2>> eigen_basis<2>(const Lin<2>&, const Spectrum&, double);
template std::optional<EigenBasis<3>> eigen_basis<3>(const Lin<3>&, const Spectrum&, double);
template double basis_condition<2>(const EigenBasis<2>&);
template double basis_condition<3>(const EigenBasis<3>&);

}  // namespace uam
