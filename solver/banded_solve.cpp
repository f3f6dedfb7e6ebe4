#include "solver/banded_solve.hpp"

#include <algorithm>
#include <utility>

namespace uam {

bool BandedLu::factor(const Eigen::MatrixXd& a, int lower, int upper) {
  const int n = static_cast<int>(a.rows());
  lu_ = a;
  lower_ = lower, upper_ = upper;
  const int width = lower + upper;  // the upper band after row exchanges
  pivots_.assign(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) {
    const int below = std::min(n - 1, k + lower) - k;  // rows under the pivot within the band
    const int right = std::min(n - 1, k + width);
    int pivot = 0;
    lu_.col(k).segment(k, below + 1).cwiseAbs().maxCoeff(&pivot);
    pivot += k;
    pivots_[static_cast<std::size_t>(k)] = pivot;
    if (lu_(pivot, k) == 0.0) return false;
    if (pivot != k)
      for (int j = k; j <= right; ++j) std::swap(lu_(k, j), lu_(pivot, j));
    if (below == 0) continue;
    auto multipliers = lu_.col(k).segment(k + 1, below);
    multipliers /= lu_(k, k);
    for (int j = k + 1; j <= right; ++j)
      if (const double akj = lu_(k, j); akj != 0.0)
        lu_.col(j).segment(k + 1, below) -= akj * multipliers;
  }
  return true;
}

Eigen::VectorXd BandedLu::solve(Eigen::VectorXd b) const {
  const int n = static_cast<int>(lu_.rows());
  for (int k = 0; k < n; ++k) {  // L y = P b
    std::swap(b(k), b(pivots_[static_cast<std::size_t>(k)]));
    const int below = std::min(n - 1, k + lower_) - k;
    if (below > 0) b.segment(k + 1, below) -= b(k) * lu_.col(k).segment(k + 1, below);
  }
  for (int k = n - 1; k >= 0; --k) {  // U x = y, U of band lower + upper
    const int count = std::min(n - 1, k + lower_ + upper_) - k;
    double sum = b(k);
    if (count > 0) sum -= lu_.row(k).segment(k + 1, count).dot(b.segment(k + 1, count));
    b(k) = sum / lu_(k, k);
  }
  return b;
}

std::optional<Eigen::VectorXd> BandedLu::solve_refined(const Eigen::MatrixXd& a,
                                                       const Eigen::VectorXd& b) const {
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd x = solve(b);
  if (!x.allFinite()) return std::nullopt;
  Eigen::VectorXd residual = b;
  for (int j = 0; j < n; ++j) {  // b - A x over the band of each column
    const int first = std::max(0, j - upper_), last = std::min(n - 1, j + lower_);
    residual.segment(first, last - first + 1) -= x(j) * a.col(j).segment(first, last - first + 1);
  }
  x += solve(residual);
  if (!x.allFinite()) return std::nullopt;
  return x;
}

}  // namespace uam
