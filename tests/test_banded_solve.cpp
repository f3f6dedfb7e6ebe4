// The band solver (solver/banded_solve.hpp) against Eigen's dense LU with partial pivoting, on
// random band matrices and on saddle-point systems of the uam-spline's shape (a zero block on
// the diagonal, so that every pivot there needs a row exchange), and its refusal of a singular
// matrix.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "solver/banded_solve.hpp"

namespace uam {
namespace {

Eigen::MatrixXd random_band(std::mt19937_64& rng, int n, int lower, int upper) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = std::max(0, j - upper); i <= std::min(n - 1, j + lower); ++i)
      a(i, j) = normal(rng);
  return a;
}

// [[S, B^T], [B, 0]] (S symmetric m x m blocks on a path, B couples neighbours), interleaved
// as x_0, y_0, x_1, y_1, ..., x_n-1: the uam-spline's KKT system with blocks of size m.
Eigen::MatrixXd saddle_point(std::mt19937_64& rng, int pieces, int m) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const int size = (2 * pieces - 1) * m;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
  const auto block = [&](int i, int j) { return a.block(i * m, j * m, m, m); };
  for (int i = 0; i < pieces; ++i) {
    Eigen::MatrixXd s = Eigen::MatrixXd::NullaryExpr(m, m, [&] { return normal(rng); });
    block(2 * i, 2 * i) = s + s.transpose();
    if (i + 1 < pieces) {
      block(2 * i, 2 * i + 2) = -Eigen::MatrixXd::Identity(m, m);
      block(2 * i + 2, 2 * i) = -Eigen::MatrixXd::Identity(m, m);
      for (int side : {0, 2}) {
        const Eigen::MatrixXd b = Eigen::MatrixXd::NullaryExpr(m, m, [&] { return normal(rng); });
        block(2 * i + 1, 2 * i + side) = b;
        block(2 * i + side, 2 * i + 1) = b.transpose();
      }
    }
  }
  return a;
}

double relative_gap(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  return (x - y).cwiseAbs().maxCoeff() / y.cwiseAbs().maxCoeff();
}

TEST(BandedSolve, AgreesWithDenseLuOnRandomBandMatrices) {
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0;
  for (int sample = 0; sample < 300; ++sample) {
    const int n = 5 + sample % 60, lower = sample % 7, upper = (sample / 7) % 9;
    const Eigen::MatrixXd a = random_band(rng, n, lower, upper);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Eigen::PartialPivLU<Eigen::MatrixXd> dense(a);
    const double condition = dense.rcond() > 0.0 ? 1.0 / dense.rcond() : HUGE_VAL;
    if (!(condition < 1e8)) continue;
    BandedLu lu;
    ASSERT_TRUE(lu.factor(a, lower, upper)) << "sample " << sample;
    const auto x = lu.solve_refined(a, b);
    ASSERT_TRUE(x.has_value()) << "sample " << sample;
    const double gap = relative_gap(*x, dense.solve(b));
    worst = std::max(worst, gap / condition);
    EXPECT_LT(gap, 1e-15 * condition * n) << "sample " << sample << " n " << n;
    EXPECT_LT(relative_gap(lu.solve(b), dense.solve(b)), 1e-14 * condition * n) << sample;
  }
  std::cout << "[banded] worst gap to dense LU / condition: " << worst << "\n";
}

TEST(BandedSolve, SolvesSaddlePointSystemsOfTheSplinesShape) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int m : {6, 12})
    for (int pieces : {2, 3, 7}) {
      for (int sample = 0; sample < 20; ++sample) {
        const Eigen::MatrixXd a = saddle_point(rng, pieces, m);
        const Eigen::VectorXd b =
            Eigen::VectorXd::NullaryExpr(a.rows(), [&] { return normal(rng); });
        BandedLu lu;
        ASSERT_TRUE(lu.factor(a, 2 * m, 2 * m));
        const auto x = lu.solve_refined(a, b);
        ASSERT_TRUE(x.has_value());
        const Eigen::PartialPivLU<Eigen::MatrixXd> dense(a);
        const double condition = 1.0 / dense.rcond();
        EXPECT_LT(relative_gap(*x, dense.solve(b)), 1e-15 * condition * double(a.rows()))
            << "m " << m << " pieces " << pieces << " sample " << sample;
        EXPECT_LT((a * *x - b).cwiseAbs().maxCoeff(),
                  1e-12 * (a.cwiseAbs().maxCoeff() + 1.0) * x->cwiseAbs().maxCoeff());
      }
    }
}

TEST(BandedSolve, RefusesASingularMatrix) {
  std::mt19937_64 rng(3);
  Eigen::MatrixXd a = random_band(rng, 12, 2, 3);
  a.col(5).setZero();
  BandedLu lu;
  EXPECT_FALSE(lu.factor(a, 2, 3));
}

}  // namespace
}  // namespace uam
