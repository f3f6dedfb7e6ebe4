// The eigenvalues of a small real matrix by Eigen's iterative EigenSolver (Hessenberg reduction
// and shifted QR), independent of the solver's closed-form spectrum (solver/spectrum.hpp): what
// the tests, the conditioning of a configuration and the crosscheck compare it with. Compiled
// once, in iterative_eigenvalues.cpp, for 2x2 and 3x3: each instantiation of EigenSolver costs
// about 17 s at -O3, once per file that names it (docs/building.md).
#pragma once

#include <Eigen/Core>
#include <complex>

namespace uam {

/// The D eigenvalues of m, in EigenSolver's order (a conjugate pair adjacent, positive imaginary
/// part first); real eigenvalues have imaginary part exactly 0.
template <int D>
Eigen::Matrix<std::complex<double>, D, 1> iterative_eigenvalues(
    const Eigen::Matrix<double, D, D>& m);

extern template Eigen::Matrix<std::complex<double>, 2, 1> iterative_eigenvalues<2>(
    const Eigen::Matrix<double, 2, 2>&);
extern template Eigen::Matrix<std::complex<double>, 3, 1> iterative_eigenvalues<3>(
    const Eigen::Matrix<double, 3, 3>&);

}  // namespace uam
