// The eigenvectors of the linear block M of a homogeneous X = [[M, x], [0, corner]] in closed
// form, for functions of X through one scalar function value per eigenvalue (pair):
//   f(X) = [[Q f(Lambda) Q^-1, Q f[Lambda, corner] Q^-1 x], [0, f(corner)]]
// (docs/math.md, divided-difference structure of homogeneous matrices; hyperbolic.hpp's Lifted
// pairs). Only M's eigenvectors enter, so an eigenvalue of M near the corner (a motion that
// nearly fixes a direction) costs nothing in conditioning.
//   eigenvalue lambda of M:  v from the rows of (M - lambda I): in 2D the larger of
//                            (m01, lambda - m00) and (lambda - m11, m10) (one per conjugate
//                            pair, Q^-1 in closed form); in 3D the largest cross product of
//                            two rows;
//   M = tau I up to rounding: Q = I (f(M) = f(tau) I for a matrix within
//                            kBasisResidual eps |M| of M).
// Accepted only when every residual is at rounding level and kappa(Q) is small (thresholds.hpp);
// otherwise the caller keeps the divided-difference path.
#pragma once

#include <array>
#include <optional>

#include "solver/hyperbolic.hpp"
#include "solver/spectrum.hpp"
#include "solver/thresholds.hpp"

namespace uam {

// |re| + |im| entrywise (within sqrt 2 of the modulus, without its hypot).
template <class M>
auto l1_abs(const M& m) {
  return m.real().cwiseAbs() + m.imag().cwiseAbs();
}

template <int D>
struct EigenBasis {
  using CLin = Eigen::Matrix<cplx, D, D>;
  using CVec = Eigen::Matrix<cplx, D, 1>;
  CLin q, q_inv;                // M = Q diag(value) Q^-1
  std::array<cplx, D> value{};  // the eigenvalues of M
  bool pair = false;            // value[1] = conj value[0], column 1 = conj column 0
};

/// The eigenbasis of the DxD block M, given its eigenvalues (the first D nodes of s), or nothing
/// where the residuals are beyond the bar above or kappa(Q) beyond max_condition (eigen_basis.cpp,
/// compiled for D = 2 and 3).
template <int D>
std::optional<EigenBasis<D>> eigen_basis(const Lin<D>& m, const Spectrum& s,
                                         double max_condition = thresholds::kMaxBasisCondition);

/// kappa(Q) = |Q| |Q^-1| in the infinity norm of the entries' |re| + |im| (at most twice the true
/// one).
template <int D>
double basis_condition(const EigenBasis<D>& b);

extern template std::optional<EigenBasis<2>> eigen_basis<2>(const Lin<2>&, const Spectrum&, double);
extern template std::optional<EigenBasis<3>> eigen_basis<3>(const Lin<3>&, const Spectrum&, double);
extern template double basis_condition<2>(const EigenBasis<2>&);
extern template double basis_condition<3>(const EigenBasis<3>&);

/// f of a homogeneous matrix X = [[M, x], [0, corner]] on the basis, as its spectral sum
///   f(X) = [[sum_i f(k_i) E_i, sum_i f[k_i, corner] t_i], [0, f(corner)]],
///   E_i = q_i p_i^T (q_i: column i of Q, p_i: row i of Q^-1),  t_i = q_i y_i,  y = Q^-1 x,
/// kept as real and imaginary parts, so that one evaluation is a few real multiply-adds per
/// eigenvalue; a conjugate pair contributes 2 Re(f(k_0) E_0) and its second member is skipped.
/// With a left factor G = [[G_l, g], [0, 1]] it is G f(X) (E_i -> G_l E_i, t_i -> G_l t_i and
/// f(corner) g added to the last column), at the cost of f(X) alone.
template <int D>
class SpectralSum {
 public:
  SpectralSum(const EigenBasis<D>& b, const typename EigenBasis<D>::CVec& y,
              const Hom<D>& left = Hom<D>::Identity())
      : corner_column_(left.template topRightCorner<D, 1>()) {
    const Eigen::Matrix<cplx, D, D> left_q = left.template topLeftCorner<D, D>() * b.q;
    for (int i = 0; i < D; ++i) {
      if (i == 1 && b.pair) continue;
      const double weight = i == 0 && b.pair ? 2.0 : 1.0;
      const Eigen::Matrix<cplx, D, D> e = weight * left_q.col(i) * b.q_inv.row(i);
      const Eigen::Matrix<cplx, D, 1> t = weight * left_q.col(i) * y(i);
      Term& term = terms_[count_++];
      term.eigenvalue = i;
      term.e_re = e.real();
      term.e_im = e.imag();
      term.t_re = t.real();
      term.t_im = t.imag();
    }
  }

  /// Eigenvalue indices whose Lifted pair operator() reads.
  int size() const { return count_; }
  int eigenvalue(int term) const { return terms_[term].eigenvalue; }

  /// A homogeneous matrix summed in its DxD and Dx1 blocks and written once (hom()):
  /// accumulating in the (D+1)x(D+1) matrix itself, whose columns start at odd offsets, made
  /// each packet load wait on the stores before it.
  struct Parts {
    Lin<D> linear = Lin<D>::Zero();
    Eigen::Matrix<double, D, 1> column = Eigen::Matrix<double, D, 1>::Zero();
    double corner = 0.0;
    Hom<D> hom() const {
      Hom<D> r;
      r.template topLeftCorner<D, D>() = linear;
      r.template topRightCorner<D, 1>() = column;
      return with_last_row<D>(r, corner);
    }
  };

  /// p += sign f(X), f[i] = {f(k_i), f[k_i, corner]} (read only at the terms' eigenvalues).
  void add_to(Parts* p, const std::array<hyperbolic::Lifted, D>& f, double corner,
              double sign = 1.0) const {
    p->column += (sign * corner) * corner_column_;
    p->corner += sign * corner;
    for (int j = 0; j < count_; ++j) {
      const Term& term = terms_[j];
      const hyperbolic::Lifted& v = f[term.eigenvalue];
      const cplx value = sign * v.value, over_node = sign * v.over_node;
      p->linear += value.real() * term.e_re - value.imag() * term.e_im;
      p->column += over_node.real() * term.t_re - over_node.imag() * term.t_im;
    }
  }

  /// f(X) from f[i] = {f(k_i), f[k_i, corner]}.
  Hom<D> operator()(const std::array<hyperbolic::Lifted, D>& f, double corner) const {
    Parts p;
    add_to(&p, f, corner);
    return p.hom();
  }

 private:
  struct Term {
    int eigenvalue = 0;
    Lin<D> e_re, e_im;
    Eigen::Matrix<double, D, 1> t_re, t_im;
  };
  std::array<Term, D> terms_{};
  int count_ = 0;
  Eigen::Matrix<double, D, 1> corner_column_;  // g of the left factor
};

}  // namespace uam
