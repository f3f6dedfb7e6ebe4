// Fixed-size types shared by the solver: poses, homogeneous frames and motions in D = 2 or 3.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <uam/uam.hpp>

namespace uam {

using cplx = std::complex<double>;

/// |Re z| + |Im z|: within sqrt 2 of |z|, without its hypot (sizes, bounds and series reach).
inline double l1_size(cplx z) { return std::abs(z.real()) + std::abs(z.imag()); }

/// Homogeneous (D+1)x(D+1) matrix (uam.hpp): a frame or relative motion (corner 1), or a
/// velocity (corner 0).
template <int D>
using Hom = Homogeneous<D>;

/// m with its last row set to exactly [0 .. 0, corner], clearing the rounding that products
/// leave there (corner 1 for frames and motions, 0 for velocities and accelerations).
template <int D>
Hom<D> with_last_row(Hom<D> m, double corner) {
  m.row(D).setZero();
  m(D, D) = corner;
  return m;
}

/// Linear DxD block of a homogeneous matrix.
template <int D>
using Lin = Eigen::Matrix<double, D, D>;

}  // namespace uam
