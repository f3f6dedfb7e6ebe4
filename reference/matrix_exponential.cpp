// Eigen's matrix exponential for the references (matrix_functions.hpp).
#include <unsupported/Eigen/MatrixFunctions>

#include "reference/matrix_functions.hpp"

namespace uam::reference {

Eigen::MatrixXd matrix_exp(const Eigen::MatrixXd& m) { return m.exp(); }
Eigen::MatrixXcd matrix_exp(const Eigen::MatrixXcd& m) { return m.exp(); }

}  // namespace uam::reference
