// Eigen's principal matrix logarithm and square root for the references (matrix_functions.hpp).
#include <unsupported/Eigen/MatrixFunctions>

#include "reference/matrix_functions.hpp"

namespace uam::reference {

Eigen::MatrixXcd matrix_log(const Eigen::MatrixXcd& m) { return m.log(); }
Eigen::MatrixXcd matrix_sqrt(const Eigen::MatrixXcd& m) { return m.sqrt(); }

}  // namespace uam::reference
