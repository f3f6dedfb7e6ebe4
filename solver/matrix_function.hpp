// f(X) for a homogeneous (D+1)x(D+1) matrix X = [[M, t], [0, c]] (D = 2, 3), in closed form:
//   f(X) = [[f(M), g(M) t], [0, f(c)]],  g(x) = f[x, c] = (f(x) - f(c)) / (x - c)
// (docs/math.md, divided-difference structure of homogeneous matrices), with f(M) and g(M) by
// Newton interpolation on the eigenvalues z_0..z_{D-1} of M:
//   f(M) = sum_k f[z_0..z_k] P_k,  g(M) = sum_k f[z_0..z_k, c] P_k,  P_k = prod_{i<k} (M - z_i I),
// exact for any M (Cayley-Hamilton: the interpolant matches f on the spectrum with the
// multiplicities of the characteristic polynomial). Real arithmetic: a conjugate pair first
// gives f[z] I + f[z, conj z] (M - z I) = Re f(z) I + f[z, conj z] (M - Re z I) (docs/math.md's
// 2x2 form alpha I + beta (M - tau I)), then (M - z I)(M - conj z I) = (M - Re z)^2 + (Im z)^2.
// Keeping the translation out of the products avoids forming (X - z_0)(X - z_1) in full, whose
// linear block cancels to rounding of size |M|^2 (ruinous when |M| is large).
// In 3D, when one real eigenvalue mu is well separated (Spectrum::deflated), the Newton products
// would cancel for a widely spread, non-normal M (a nearly flat pose stretched to a round one);
// there M is first brought to Q^T M Q = [[mu, w^T], [0, B]] by the orthonormal basis of the
// spectrum, and f of the block-triangular homogeneous matrix [[mu, w^T, s1], [0, B, s2],
// [0, 0, c]] is assembled from divided differences along its block paths (the Parlett
// recurrence in closed form):
//   f(T)_12 = w^T f[mu, B],  f(T)_23 = f[B, c] s2,  f(T)_13 = f[mu, c] s1 + w^T f[mu, B, c] s2,
// each f[.., B, ..] a function of the 2x2 block B by the 2x2 Newton form above.
// No Schur form is computed: the only spectral information is the nodes and, when deflated,
// one eigenvector in closed form.
// A generator (K or L: corner c = 0) whose eigenvalues all lie in the series of f about 0 (a
// shear, or any generator at small enough t) is taken by that series in the power basis:
//   f(X) = sum_k a_k X^k,  f(M) = sum_k a_k M^k,  g(M) = sum_(k >= 1) a_k M^(k-1),
// with M^k reduced to p_k M^2 + q_k M + r_k I (D = 3; p_k M + r_k I for D = 2) by M's
// characteristic polynomial on the nodes, x^D = e_1 x^(D-1) - e_2 x^(D-2) + e_3 x^(D-3)
// (Cayley-Hamilton): the same interpolant and the same truncated series as the Newton form
// above, in real arithmetic for a conjugate pair too (docs/math.md, "Generators near zero").
#pragma once

// The member functions are compiled once, in matrix_function.cpp, for D = 2 and 3.

#include <array>
#include <span>

#include "solver/divided_differences.hpp"

namespace uam {

template <int D>
class HomogeneousFunction {
 public:
  /// Prepares the Newton basis of the linear block M of X; `s` must hold the D eigenvalues of M
  /// followed by the corner c (homogeneous_spectrum in spectrum.hpp).
  HomogeneousFunction(const Hom<D>& x, const Spectrum& s);

  /// f(X). Cost: 2D + 1 divided differences of f at the nodes and a few D x D operations.
  Hom<D> operator()(const Kernel& f) const;

  /// f(X), g(X) (and h(X), k(X)): the same matrices as operator() one kernel at a time. Where
  /// the kernels have the same clusters (Kernel::same_clusters), the grouping of the nodes, the
  /// series' centres and the offsets are built once for all of them (one_real_cluster, or
  /// DividedDifferences with several kernels); otherwise each kernel is taken on its own.
  std::array<Hom<D>, 2> operator()(const Kernel& f, const Kernel& g) const;
  std::array<Hom<D>, 4> operator()(const Kernel& f, const Kernel& g, const Kernel& h,
                                   const Kernel& k) const;

  const Spectrum& spectrum() const { return s_; }

 private:
  // Nodes: 0, 1 (the block B), 2 (mu), 3 (the corner c); bit k of a subset: node k.
  Hom<D> deflated(DividedDifferences& dd, int kernel) const;
  // f(X) for kernel `kernel` of dd, deflated or not.
  Hom<D> from_differences(DividedDifferences& dd, int kernel) const;
  // f(X) from f's Newton coefficients on the nodes (the non-deflated form).
  Hom<D> assembled(const HomogeneousDifferences& h) const;
  template <std::size_t N>
  std::array<Hom<D>, N> several(const std::array<const Kernel*, N>& kernels) const;
  // f(X) for each kernel (all with kernels[0]'s clusters) by the series about 0 in the power
  // basis (above), where every node lies in one cluster with the corner 0 and that series'
  // coefficients are real; false elsewhere (out is then unspecified).
  bool about_zero(std::span<const Kernel* const> kernels, Hom<D>* out) const;

  Hom<D> x_;
  Spectrum s_;
  std::array<Lin<D>, D> basis_;
  // Deflated 3D form (Spectrum::deflated): Q^T M Q = [[mu, w^T], [0, B]], Q^T t.
  Eigen::RowVector2d w_;
  Eigen::Matrix2d b_, b_basis_;
  Eigen::Vector3d shifted_translation_;
  // For about_zero: the largest |node| where the corner is 0 and the spectrum not deflated
  // (else -1); e_1..e_D of the nodes (the characteristic polynomial); M^2 (D = 3).
  double zero_reach_ = -1.0;
  std::array<double, D> invariant_{};
  Lin<D> m_squared_ = Lin<D>::Zero();
};

extern template class HomogeneousFunction<2>;
extern template class HomogeneousFunction<3>;

}  // namespace uam
