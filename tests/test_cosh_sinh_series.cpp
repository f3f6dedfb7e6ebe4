// The series of solver/cosh_sinh_series.hpp against Eigen's matrix exponential (Pade with
// scaling and squaring, unsupported/Eigen/MatrixFunctions), an independent algorithm:
//   exp(t [[0, I], [K, 0]]) = [[C(t), S(t)], [K S(t), C(t)]],
// and the Frechet derivatives in E from the block-triangular identity on that companion matrix,
//   exp([[M, dM], [0, M]]) = [[exp(M), L_exp(M, dM)], [0, exp(M)]],  dM = t [[0, 0], [E, 0]],
// whose top-right block holds L_C(K, E) and L_S(K, E) in the same places.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "reference/matrix_functions.hpp"
#include "solver/cosh_sinh_series.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// Both sides round at a small multiple of eps times the doublings' (resp. squarings')
// amplification; 1e-12 of each matrix's largest entry is over 5x the worst seen on 20 seeds
// (1.8e-13; most seeds stay below 7e-14).
constexpr double kSeriesAgreement = 1e-12;

double relative_gap(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& reference) {
  return (ours - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
}

template <int D>
void series_against_matrix_exponential(unsigned seed) {
  constexpr int n = D + 1;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0;
  for (double size : {1e-3, 0.3, 1.0, 10.0, 100.0}) {
    for (int sample = 0; sample < 20; ++sample) {
      Hom<D> k = Hom<D>::Zero();
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < n; ++c) k(r, c) = normal(rng);
      k *= size / k.cwiseAbs().rowwise().sum().maxCoeff();
      for (double t : {0.37, 1.0}) {
        const CoshSinhc<D> values = cosh_sinhc<D>(k, t);
        const CoshSinhc<D> with = cosh_sinhc_derivatives<D>(k, t, 2.5);
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2 * n, 2 * n);
        m.topRightCorner(n, n).setIdentity();
        m.bottomLeftCorner(n, n) = k;
        const Eigen::MatrixXd e = reference::matrix_exp(Eigen::MatrixXd(t * m));
        for (const CoshSinhc<D>* r : {&values, &with}) {
          worst = std::max({worst, relative_gap(r->c, e.topLeftCorner(n, n)),
                            relative_gap(r->s, e.topRightCorner(n, n))});
          EXPECT_LT(relative_gap(r->c, e.topLeftCorner(n, n)), kSeriesAgreement) << size;
          EXPECT_LT(relative_gap(r->s, e.topRightCorner(n, n)), kSeriesAgreement) << size;
        }
        EXPECT_TRUE(values.dc.empty() && values.ds.empty());
        ASSERT_EQ(with.dc.size(), static_cast<std::size_t>(kUnknowns(D)));
        for (int j = 0; j < kUnknowns(D); ++j) {
          Eigen::MatrixXd block = Eigen::MatrixXd::Zero(4 * n, 4 * n);
          block.topLeftCorner(2 * n, 2 * n) = t * m;
          block.bottomRightCorner(2 * n, 2 * n) = t * m;
          block.block(n, 2 * n, n, n) = t * unit_direction<D>(j, 2.5);
          const Eigen::MatrixXd frechet = reference::matrix_exp(block).topRightCorner(2 * n, 2 * n);
          const auto u = static_cast<std::size_t>(j);
          const double gap_c = relative_gap(with.dc[u], frechet.topLeftCorner(n, n)),
                       gap_s = relative_gap(with.ds[u], frechet.topRightCorner(n, n));
          worst = std::max({worst, gap_c, gap_s});
          EXPECT_LT(gap_c, kSeriesAgreement) << "|K| " << size << " t " << t << " unknown " << j;
          EXPECT_LT(gap_s, kSeriesAgreement) << "|K| " << size << " t " << t << " unknown " << j;
        }
      }
    }
  }
  std::cout << "[cosh-sinh series] " << D << "D: worst gap to the matrix exponential " << worst
            << "\n";
}

TEST(CoshSinhSeries, MatchesTheMatrixExponentialWithItsFrechetDerivatives2D) {
  series_against_matrix_exponential<2>(testing::test_seed() + 91);
}

TEST(CoshSinhSeries, MatchesTheMatrixExponentialWithItsFrechetDerivatives3D) {
  series_against_matrix_exponential<3>(testing::test_seed() + 92);
}

}  // namespace
}  // namespace uam
