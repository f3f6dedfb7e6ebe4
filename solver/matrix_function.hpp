// f(X) for a real N x N matrix X (N <= 4) by Newton interpolation on its eigenvalues:
//   f(X) = sum_k f[z_0..z_k] prod_{i<k} (X - z_i I),
// which is exact for any X (Cayley-Hamilton: the interpolant matches f on the spectrum with the
// multiplicities of the characteristic polynomial), in real arithmetic: a conjugate pair first
// gives f[z] I + f[z, conj z] (X - z I) = Re f(z) I + f[z, conj z] (X - Re z I) (MATH.md's
// 2x2 form alpha I + beta (X - tau I)), then (X - z I)(X - conj z I) = (X - Re z)^2 + (Im z)^2.
// No eigenvectors, no Schur form: the only spectral information is the nodes.
#pragma once

#include <array>

#include "solver/divided_differences.hpp"

namespace uam {

template <int N>
class MatrixFunction {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;

  /// Prepares the Newton basis of X; `s` must hold the N eigenvalues of X (spectrum.hpp).
  MatrixFunction(const Matrix& x, const Spectrum& s) : s_(s) {
    const Matrix id = Matrix::Identity();
    basis_[0] = id;
    basis_[1] = x - s.node[0].real() * id;
    int k = 2;
    if (s.has_pair) {
      const double im = s.node[0].imag();
      basis_[2] = basis_[1] * basis_[1] + (im * im) * id;
      k = 3;
    } else {
      basis_[2] = basis_[1] * (x - s.node[1].real() * id);
      k = 3;
    }
    for (; k < N; ++k) basis_[k] = basis_[k - 1] * (x - s.node[k - 1].real() * id);
  }

  /// f(X). Cost: the divided differences of f at the nodes plus N scaled additions.
  Matrix operator()(const Kernel& f) const {
    const std::array<cplx, 4> d = newton_coefficients(f, s_);
    Matrix r = d[0].real() * basis_[0];
    for (int k = 1; k < N; ++k) r += d[k].real() * basis_[k];
    return r;
  }

  const Spectrum& spectrum() const { return s_; }

 private:
  Spectrum s_;
  std::array<Matrix, N> basis_;
};

}  // namespace uam
