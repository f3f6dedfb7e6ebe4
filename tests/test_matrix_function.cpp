// HomogeneousFunction's forms for several kernels against one kernel at a time: the same
// doubles, on homogeneous matrices in world coordinates (a shear along a random direction of a
// random pose's frame, generic, and near-confluent), where one real cluster shares its offsets
// and where the general divided differences or the deflated 3D form take over.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "solver/matrix_function.hpp"
#include "solver/spectrum.hpp"

namespace uam {
namespace {

template <int D>
Lin<D> random_matrix(std::mt19937_64& rng, double scale) {
  std::normal_distribution<double> normal;
  Lin<D> m;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) m(i, j) = scale * normal(rng);
  return m;
}

// I + 0.3 N(0, 1) per entry: a random frame, well conditioned.
template <int D>
Lin<D> random_frame(std::mt19937_64& rng) {
  return Lin<D>::Identity() + random_matrix<D>(rng, 0.3);
}

// F (c I + s u v^T) F^-1, u perpendicular to v: one eigenvalue c of multiplicity D, defective,
// in a random frame F.
template <int D>
Lin<D> sheared(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix<double, D, 1> u, v;
  for (int i = 0; i < D; ++i) u(i) = normal(rng), v(i) = normal(rng);
  u.normalize();
  v -= v.dot(u) * u;
  v.normalize();
  const Lin<D> frame = random_frame<D>(rng);
  const Lin<D> shear = 0.4 * normal(rng) * Lin<D>::Identity() + normal(rng) * u * v.transpose();
  return frame * shear * frame.inverse();
}

template <int D>
void expect_same_matrices_as_one_at_a_time(int seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> time(0.0, 1.0);
  int shared = 0;
  for (int trial = 0; trial < 600; ++trial) {
    Lin<D> m;
    switch (trial % 5) {
      case 0:
        m = sheared<D>(rng);
        break;
      case 1:
        m = random_matrix<D>(rng, 1.0);
        break;
      case 2:
        m = Lin<D>::Identity() * normal(rng) + random_matrix<D>(rng, 1e-7);
        break;
      case 3:  // about -pi^2, a quarter of the way to R's first pole: one series about 0
        m = -9.87 * Lin<D>::Identity() + random_matrix<D>(rng, 1e-3);
        break;
      default: {  // two eigenvalues clustered, one apart: the deflated 3D form
        Lin<D> d = Lin<D>::Identity() * 0.3;
        d(0, 1) = normal(rng);
        d(D - 1, D - 1) = 2.5;
        const Lin<D> frame = random_frame<D>(rng);
        m = frame * d * frame.inverse();
      }
    }
    Hom<D> x = Hom<D>::Zero();
    x.template topLeftCorner<D, D>() = m;
    for (int i = 0; i < D; ++i) x(i, D) = normal(rng);
    x(D, D) = trial % 2 == 0 ? m.trace() / D : 0.0;
    const HomogeneousFunction<D> f(x, homogeneous_spectrum<D>(x));
    const double t = time(rng);
    const double t0 = t <= 0.5 ? t : t - 0.5, t1 = t <= 0.5 ? t - 0.5 : t - 1.0;
    const SinhRatioKernel r0(t0, 0.5, false), r1(t1, 0.5, false), dr0(t0, 0.5, true),
        dr1(t1, 0.5, true);
    const Kernel* kernels[] = {&r0, &r1, &dr0, &dr1};
    HomogeneousDifferences h[4];
    if (!f.spectrum().deflated && one_real_cluster(kernels, f.spectrum(), h)) ++shared;
    const auto two = f(r0, r1);
    const auto four = f(r0, r1, dr0, dr1);
    const Hom<D> alone[] = {f(r0), f(r1), f(dr0), f(dr1)};
    for (int i = 0; i < 4; ++i) {
      if (i < 2) {
        ASSERT_EQ(two[i], alone[i]) << "trial " << trial << " kernel " << i;
      }
      ASSERT_EQ(four[i], alone[i]) << "trial " << trial << " kernel " << i;
    }
  }
  // The shears and the near-confluent matrices take one real cluster; the others do not.
  EXPECT_GT(shared, 150);
  EXPECT_LT(shared, 480);
}

TEST(HomogeneousFunction, SeveralKernelsGiveTheMatricesOfOneAtATime2D) {
  expect_same_matrices_as_one_at_a_time<2>(21);
}

TEST(HomogeneousFunction, SeveralKernelsGiveTheMatricesOfOneAtATime3D) {
  expect_same_matrices_as_one_at_a_time<3>(22);
}

// f(X) = sum_k a_k X^k in quadruple precision, from the kernel's own Taylor coefficients about
// 0 (exact closed forms there) out to where the terms fall below 1e-40 of the largest: an
// oracle that shares neither the power basis' reduction by the characteristic polynomial nor
// the spectrum.
template <int D>
Hom<D> quad_series(const Hom<D>& x, const Kernel& f) {
  using Quad = __float128;
  constexpr int n = D + 1;
  constexpr int kOrder = 400;
  std::vector<cplx> a(kOrder + 1);
  f.taylor(cplx(0.0), kOrder, a.data());
  Quad power[n][n], sum[n][n], next[n][n];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) power[i][j] = i == j ? 1 : 0, sum[i][j] = 0;
  Quad largest = 0;
  for (int k = 0; k <= kOrder; ++k) {
    Quad size = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Quad term = static_cast<Quad>(a[k].real()) * power[i][j];
        sum[i][j] += term;
        size = std::max(size, term < 0 ? -term : term);
      }
    largest = std::max(largest, size);
    if (k > 8 && size < 1e-40 * largest) break;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        next[i][j] = 0;
        for (int l = 0; l < n; ++l) next[i][j] += power[i][l] * static_cast<Quad>(x(l, j));
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) power[i][j] = next[i][j];
  }
  Hom<D> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out(i, j) = static_cast<double>(sum[i][j]);
  return out;
}

// Generators (corner 0) whose eigenvalues lie near 0 or within |t^2 u| <= 1, in world
// coordinates: a shear along a random direction in a random frame, alone (nilpotent) and with
// a uniform scaling, a small rotation (a conjugate pair) and a small random matrix. These take
// the series about 0 in the power basis; each of cosh(t sqrt X), sinh(t sqrt X) / sqrt X and
// exp(t X) is held to a few eps of (1 + |M|)^2, the size of the basis I, M, M^2 it sums in.
template <int D>
void expect_generators_near_zero_match_quad_series(int seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> time(0.0, 1.0), unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 400; ++trial) {
    Lin<D> m;
    switch (trial % 4) {
      case 0:
        m = sheared<D>(rng);
        m -= (m.trace() / D) * Lin<D>::Identity();  // nilpotent up to rounding
        break;
      case 1:
        m = sheared<D>(rng);  // a multiple eigenvalue 0.4 N(0, 1) away from 0
        break;
      case 2: {
        Lin<D> r = Lin<D>::Zero();
        const double w = 0.5 * unit(rng);
        r(0, 1) = -w, r(1, 0) = w;
        const Lin<D> frame = random_frame<D>(rng);
        m = frame * r * frame.inverse();
        break;
      }
      default:
        m = random_matrix<D>(rng, 1e-3);
    }
    Hom<D> x = Hom<D>::Zero();
    x.template topLeftCorner<D, D>() = m;
    for (int i = 0; i < D; ++i) x(i, D) = normal(rng);
    const HomogeneousFunction<D> f(x, homogeneous_spectrum<D>(x));
    const double t = time(rng);
    const CoshSqrtKernel c(t);
    const SinhcSqrtKernel s(t);
    const ExpKernel e(t);
    const double size = 1.0 + m.cwiseAbs().maxCoeff();
    for (const Kernel* k : {static_cast<const Kernel*>(&c), static_cast<const Kernel*>(&s),
                            static_cast<const Kernel*>(&e)}) {
      const Hom<D> got = f(*k), want = quad_series<D>(x, *k);
      const double error = (got - want).cwiseAbs().maxCoeff() /
                           (thresholds::kEps * size * size * (1.0 + want.cwiseAbs().maxCoeff()));
      worst = std::max(worst, error);
      ASSERT_LE(error, 16.0) << "trial " << trial << " t " << t << "\n" << x;
    }
  }
  std::printf("worst error: %.3g eps (1 + |M|)^2 (1 + |f(X)|)\n", worst);
}

TEST(HomogeneousFunction, GeneratorsNearZeroMatchTheirQuadPrecisionSeries2D) {
  expect_generators_near_zero_match_quad_series<2>(31);
}

TEST(HomogeneousFunction, GeneratorsNearZeroMatchTheirQuadPrecisionSeries3D) {
  expect_generators_near_zero_match_quad_series<3>(32);
}

}  // namespace
}  // namespace uam
