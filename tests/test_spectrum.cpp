// Closed-form eigenvalues against Eigen's iterative EigenSolver (an independent method).
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "analysis/iterative_eigenvalues.hpp"
#include "solver/spectrum.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// Eigenvalues of a matrix with well-separated eigenvalues move by ~eps |X| / separation.
constexpr double kSeparatedTolerance = 1e-12;

template <int N>
std::vector<cplx> reference_eigenvalues(const Eigen::Matrix<double, N, N>& x) {
  const Eigen::Matrix<cplx, N, 1> e = iterative_eigenvalues<N>(x);
  std::vector<cplx> v(e.data(), e.data() + N);
  return v;
}

// Largest distance from each node to its nearest unused reference eigenvalue.
double match_error(const Spectrum& s, std::vector<cplx> ref) {
  double worst = 0.0;
  for (int k = 0; k < s.size; ++k) {
    auto it = std::min_element(ref.begin(), ref.end(), [&](cplx a, cplx b) {
      return std::abs(a - s.node[k]) < std::abs(b - s.node[k]);
    });
    worst = std::max(worst, std::abs(*it - s.node[k]));
    ref.erase(it);
  }
  return worst;
}

TEST(Spectrum, Random2x2MatchesEigenSolver) {
  std::mt19937_64 rng(testing::test_seed());
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    Eigen::Matrix2d x;
    x << n(rng), n(rng), n(rng), n(rng);
    const Spectrum s = spectrum_2x2(x);
    ASSERT_EQ(s.size, 2);
    const double sep = std::abs(s.node[0] - s.node[1]);
    if (sep < 1e-3) continue;
    ASSERT_LT(match_error(s, reference_eigenvalues<2>(x)), kSeparatedTolerance / sep * x.norm());
    if (s.has_pair) {
      ASSERT_EQ(s.node[0], std::conj(s.node[1]));
    }
  }
}

TEST(Spectrum, Random3x3MatchesEigenSolver) {
  std::mt19937_64 rng(testing::test_seed() + 1);
  std::normal_distribution<double> n(0.0, 1.0);
  int pairs = 0;
  for (int i = 0; i < 5000; ++i) {
    Eigen::Matrix3d x;
    for (int k = 0; k < 9; ++k) x(k) = n(rng);
    const Spectrum s = spectrum_3x3(x);
    ASSERT_EQ(s.size, 3);
    pairs += s.has_pair;
    double sep = 1e300;
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b) sep = std::min(sep, std::abs(s.node[a] - s.node[b]));
    if (sep < 1e-3) continue;
    ASSERT_LT(match_error(s, reference_eigenvalues<3>(x)), kSeparatedTolerance / sep * x.norm())
        << x;
  }
  EXPECT_GT(pairs, 1000);  // both branches of the cubic are exercised
}

// Repeated eigenvalues: the nodes' symmetric functions (all a matrix function depends on) stay
// exact to rounding even where the nodes themselves are only sqrt(eps) or cbrt(eps) accurate.
TEST(Spectrum, JordanBlocksKeepTheSymmetricFunctions) {
  for (double s : {1.0, 2.0, 0.3, -1.5}) {
    Eigen::Matrix3d j;
    j << s, 1.0, 0.5, 0.0, s, 2.0, 0.0, 0.0, s;  // one 3x3 Jordan block
    const Eigen::Matrix3d q =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Matrix3d x = q * j * q.transpose();
    const Spectrum sp = spectrum_3x3(x);
    cplx e1 = 0.0, e3 = 1.0;
    for (int k = 0; k < 3; ++k) e1 += sp.node[k], e3 *= sp.node[k];
    EXPECT_NEAR(e1.real(), x.trace(), 1e-14 * 3 * (1 + std::abs(s)));
    EXPECT_NEAR(e3.real(), x.determinant(), 1e-13 * (1 + std::abs(s * s * s)));
    EXPECT_LT(std::abs(e1.imag()) + std::abs(e3.imag()), 1e-13);
  }
}

// A turn by pi - delta about any axis: its pair cos(pi - delta) +- i sin(delta) keeps the
// relative accuracy of sin(delta) (that the cubic's coefficients alone would lose entirely).
TEST(Spectrum, NearHalfTurnKeepsTheImaginaryPartRelativelyAccurate) {
  for (double delta : {1e-3, 1e-5, 1.7453292519943295e-06, 1e-7}) {
    const double angle = std::numbers::pi - delta;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(angle, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
    const Spectrum s = spectrum_3x3(r);
    ASSERT_TRUE(s.has_pair);
    EXPECT_NEAR(s.node[0].imag() / std::sin(angle), 1.0, 1e-8) << delta;
    EXPECT_NEAR(s.node[2].real(), 1.0, 1e-15);
  }
}

TEST(Spectrum, HomogeneousSpectrumAddsTheCorner) {
  Eigen::Matrix3d g;
  g << 2, 1, 5, 0, 3, 7, 0, 0, 1;
  const Spectrum s = homogeneous_spectrum<2>(g);
  ASSERT_EQ(s.size, 3);
  EXPECT_EQ(s.node[2], cplx(1.0));
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// A nearly nilpotent 2x2 block (the log of a shear seen from a triangle's frame): det is
// rounding alone, and the second eigenvalue once came out as det / q = 38.4 (|X| = 38.4) instead
// of ~0, so that exp(t L) was interpolated on the wrong nodes and the SAM missed P1 by 6.5e15.
// Both eigenvalues must be within sqrt(eps) |X| of 0, and sum to the trace.
TEST(Spectrum, NearlyNilpotent2x2HasBothEigenvaluesNearZero) {
  Eigen::Matrix2d l;
  l << -12.05454545454541, -3.7818181818181684, 38.4238636363635, 12.054545454545412;
  const Spectrum s = spectrum_2x2(l);
  const double size = l.cwiseAbs().maxCoeff();
  for (int k = 0; k < 2; ++k) EXPECT_LE(std::abs(s.node[k]), 1e-7 * size) << s.node[k];
  EXPECT_LE(std::abs(s.node[0] + s.node[1] - l.trace()), 1e-14 * size);
  // Rotated shears of every direction and size: the same.
  for (double angle = 0.1; angle < 3.1; angle += 0.37)
    for (double amount : {1e-3, 1.0, 1e3}) {
      const Eigen::Matrix2d r = Eigen::Rotation2Dd(angle).toRotationMatrix();
      Eigen::Matrix2d n;
      n << 0.0, amount, 0.0, 0.0;
      const Eigen::Matrix2d x = r * n * r.transpose();
      const Spectrum t = spectrum_2x2(x);
      for (int k = 0; k < 2; ++k)
        EXPECT_LE(std::abs(t.node[k]), 1e-7 * amount) << angle << " " << amount;
    }
}

// A rank-one nilpotent N in a general 3x3 frame (a shear): the cubic scatters the triple
// eigenvalue 1 of I + N by ~eps^(1/3) |N|, and Newton interpolation on the scattered nodes lost
// ~1e-9 of log(I + N) = N. Merged (merged_clusters) the nodes give (M - c)^3 = N^3 ~ 0 and log
// is exact to rounding; for three well separated eigenvalues nothing is merged.
TEST(Spectrum, ScatteredTripleEigenvalueOfAShearIsMerged) {
  std::mt19937_64 rng(testing::test_seed());
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3d e;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) e(i, j) = normal(rng);
    const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d n = d.unitOrthogonal();
    const Eigen::Matrix3d shear = Eigen::Matrix3d::Identity() + 2.0 * d * n.transpose();
    const Eigen::Matrix3d m = e.inverse() * shear * e;
    const Spectrum s = merged_clusters(m, spectrum_3x3(m));
    const Eigen::Matrix3d residual = (m - s.node[0].real() * Eigen::Matrix3d::Identity()) *
                                     (m - s.node[1].real() * Eigen::Matrix3d::Identity()) *
                                     (m - s.node[2].real() * Eigen::Matrix3d::Identity());
    EXPECT_FALSE(s.has_pair);
    EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-12 * std::pow(m.cwiseAbs().maxCoeff(), 3))
        << trial;
  }
  Eigen::Matrix3d distinct = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  const Spectrum s = merged_clusters(distinct, spectrum_3x3(distinct));
  EXPECT_NE(s.node[0], s.node[1]);
  EXPECT_NE(s.node[1], s.node[2]);
}

}  // namespace
}  // namespace uam
