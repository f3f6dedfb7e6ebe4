#include "analysis/iterative_eigenvalues.hpp"

#include <Eigen/Eigenvalues>

namespace uam {

template <int D>
Eigen::Matrix<std::complex<double>, D, 1> iterative_eigenvalues(
    const Eigen::Matrix<double, D, D>& m) {
  return Eigen::EigenSolver<Eigen::Matrix<double, D, D>>(m, false).eigenvalues();
}

template Eigen::Matrix<std::complex<double>, 2, 1> iterative_eigenvalues<2>(
    const Eigen::Matrix<double, 2, 2>&);
template Eigen::Matrix<std::complex<double>, 3, 1> iterative_eigenvalues<3>(
    const Eigen::Matrix<double, 3, 3>&);

}  // namespace uam
