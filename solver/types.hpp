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

/// Linear DxD block of a homogeneous matrix.
template <int D>
using Lin = Eigen::Matrix<double, D, D>;

}  // namespace uam
