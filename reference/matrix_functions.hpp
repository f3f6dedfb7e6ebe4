// Eigen's unsupported MatrixFunctions on dynamic matrices (Schur-Parlett: the exponential by
// scaling and squaring of a Pade approximant, the principal logarithm and square root by the
// Schur form), as the references use them. Compiled once each, in matrix_exponential.cpp and
// matrix_logarithm.cpp: every instantiation costs 8 to 18 s at -O3, once per file that names it
// (docs/building.md).
#pragma once

#include <Eigen/Core>

namespace uam::reference {

/// exp(m).
Eigen::MatrixXd matrix_exp(const Eigen::MatrixXd& m);
Eigen::MatrixXcd matrix_exp(const Eigen::MatrixXcd& m);

/// The principal logarithm of m (no eigenvalue on (-inf, 0]).
Eigen::MatrixXcd matrix_log(const Eigen::MatrixXcd& m);

/// The principal square root of m (no eigenvalue on (-inf, 0)).
Eigen::MatrixXcd matrix_sqrt(const Eigen::MatrixXcd& m);

}  // namespace uam::reference
