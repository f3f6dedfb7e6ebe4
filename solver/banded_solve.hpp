// Gaussian elimination with partial pivoting on a band matrix, restricted to the band: the
// entries outside it are zero and stay zero (row exchanges widen the upper band to kl + ku), so
// the pivots are those of dense partial pivoting, at a cost of N kl (kl + ku) rather than N^3 / 3.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace uam {

/// The LU factors of a band matrix A (N x N in dense storage, A(i, j) = 0 where i - j > lower
/// or j - i > upper), with the row exchanges of partial pivoting. Its storage is reused by the
/// next factorisation of the same size.
class BandedLu {
 public:
  /// False where a pivot column is zero (A singular).
  bool factor(const Eigen::MatrixXd& a, int lower, int upper);
  /// A^-1 b from the factors.
  Eigen::VectorXd solve(Eigen::VectorXd b) const;
  /// A^-1 b with one step of iterative refinement on the residual b - A x (`a` the matrix
  /// factored), so that the answer is as accurate as the factors allow, about cond(A) eps, not
  /// that times the growth of the elimination; nothing where it is not finite.
  std::optional<Eigen::VectorXd> solve_refined(const Eigen::MatrixXd& a,
                                               const Eigen::VectorXd& b) const;

 private:
  Eigen::MatrixXd lu_;
  std::vector<int> pivots_;
  int lower_ = 0, upper_ = 0;
};

}  // namespace uam
