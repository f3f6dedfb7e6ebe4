// HomogeneousFunction's forms for several kernels against one kernel at a time: the same
// doubles, on homogeneous matrices in world coordinates (a shear along a random direction of a
// random pose's frame, generic, and near-confluent), where one real cluster shares its offsets
// and where the general divided differences or the deflated 3D form take over.
#include <gtest/gtest.h>

#include <random>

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
  const Lin<D> frame = Lin<D>::Identity() + random_matrix<D>(rng, 0.3);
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
        const Lin<D> frame = Lin<D>::Identity() + random_matrix<D>(rng, 0.3);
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

}  // namespace
}  // namespace uam
