// Fixed-size types shared by the solver: poses, homogeneous frames and motions in D = 2 or 3.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace uam {

using cplx = std::complex<double>;

/// |Re z| + |Im z|: within sqrt 2 of |z|, without its hypot (sizes, bounds and series reach).
inline double l1_size(cplx z) { return std::abs(z.real()) + std::abs(z.imag()); }

/// Homogeneous (D+1)x(D+1) matrix: an affine frame or a relative motion
/// [[linear, translation], [0, corner]] (corner 1 for frames and motions, 0 for velocities).
template <int D>
using Hom = Eigen::Matrix<double, D + 1, D + 1>;

/// Linear DxD block of a homogeneous matrix.
template <int D>
using Lin = Eigen::Matrix<double, D, D>;

/// A pose: D+1 vertices in R^D, one per column (a triangle in 2D, a tetrahedron in 3D).
template <int D>
using Vertices = Eigen::Matrix<double, D, D + 1>;

}  // namespace uam
