// Eigenvalues of real 2x2 and 3x3 matrices in closed form (trace / discriminant, cubic).
#pragma once

#include <array>

#include "solver/types.hpp"

namespace uam {

/// Eigenvalues ("nodes") of a real matrix, at most four, closed under conjugation and
/// ordered with a complex pair first: {z, conj z, reals...}; in 3D with three real eigenvalues
/// the most isolated one comes last. Multiple eigenvalues repeat.
struct Spectrum {
  std::array<cplx, 4> node{};
  int size = 0;
  bool has_pair = false;  // node[0], node[1] are a complex-conjugate pair (Im node[0] > 0)
  // 3x3 only: node[2] is well separated from node[0], node[1], and `deflation` = [v, u1, u2] is
  // orthonormal with v its unit eigenvector: Q^T X Q = [[node[2], w^T], [0, B]] with node[0],
  // node[1] the eigenvalues of the 2x2 block B.
  bool deflated = false;
  Eigen::Matrix3d deflation;

  void push_real(double x) { node[size++] = cplx(x, 0.0); }
};

/// Eigenvalues of a real 2x2 matrix X: tau +- sqrt(Delta), tau = tr X / 2,
/// Delta = ((x00 - x11) / 2)^2 + x01 x10 (= tau^2 - det X without its cancellation; docs/math.md).
/// A real pair is formed as q = tau + sign(tau) sqrt(Delta) and det X / q, so neither root
/// suffers cancellation. Cost: one square root.
Spectrum spectrum_2x2(const Eigen::Matrix2d& x);

/// Eigenvalues of a real 3x3 matrix: one real root mu of the characteristic cubic of
/// X - (tr X / 3) I (trigonometric / Cardano form, the most isolated root when all three are
/// real, polished by Newton); then, when mu is well separated, the other two as eigenvalues of
/// the 2x2 block on the orthogonal complement of mu's eigenvector (a cross product of two rows
/// of X - mu I), else from the deflated quadratic, whose sum and product are accurate even when
/// those two are (nearly) equal. Cost: a cube root or acos + cos, two square roots.
Spectrum spectrum_3x3(const Eigen::Matrix3d& x);

/// The spectrum s of M (its first 2 or 3 nodes; any further node, a homogeneous corner, is
/// kept), with a cluster of nearly equal eigenvalues replaced by its mean (tr / 2 or tr / 3 of
/// the block it belongs to) where that makes M satisfy its interpolation nodes better. Newton
/// interpolation on nodes z_i errs by f[z_0, .., z_n, M] prod_i (M - z_i I) (matrix_function.hpp):
/// the computed eigenvalues of a nearly defective M (a shear, a Jordan block) scatter by
/// (eps |M|^m)^(1 / m) around a multiple eigenvalue of multiplicity m (1e-8 for m = 2, 6e-6 for
/// m = 3, relative), and with them the product, while at their mean it is (M - c)^m, which a
/// (nearly) nilpotent M - c makes rounding-small. Both products are formed and the smaller
/// decides (docs/math.md, "Merging a scattered multiple eigenvalue"). Tried only for nodes
/// closer than thresholds::kMergeSpread |M|.
Spectrum merged_clusters(const Eigen::Matrix2d& m, const Spectrum& s);
Spectrum merged_clusters(const Eigen::Matrix3d& m, const Spectrum& s);

/// Spectrum of the linear part of a homogeneous matrix (D = 2 or 3).
template <int D>
Spectrum linear_spectrum(const Hom<D>& m) {
  if constexpr (D == 2) {
    return spectrum_2x2(m.template topLeftCorner<2, 2>());
  } else {
    return spectrum_3x3(m.template topLeftCorner<3, 3>());
  }
}

/// Spectrum of a homogeneous matrix: its linear spectrum plus the corner entry.
template <int D>
Spectrum homogeneous_spectrum(const Hom<D>& m) {
  Spectrum s = linear_spectrum<D>(m);
  s.push_real(m(D, D));
  return s;
}

}  // namespace uam
