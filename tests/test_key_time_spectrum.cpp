// The roots of det T(lambda), T = sigma_1 M1 - sigma_tau M2 - sigma_{1-tau} I
// (solver/key_time_spectrum.hpp), checked against answers that need no oracle: the eigenvalues
// of the K a true UAM was sampled from (testing/true_uam.hpp, frames from Eigen's exponential)
// are roots, and the argument principle's count is met; at tau = 1/2 the roots are
// (2 arccosh x)^2 for the eigenvalues x of M1^-1 (M2 + I) / 2 (the doubling formula); at a
// rational tau = p / q, T vanishes at mu = i pi q m whatever the poses.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <numbers>

#include "solver/key_time_spectrum.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/true_uam.hpp"

namespace uam {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTurn = 10.0 * kPi;  // the default key-time bound (key_times.cpp)

template <int D>
bool is_root(const KeyTimeSpectrum<D>& s, cplx lambda) {
  for (const auto& r : s.roots)
    for (cplx l : {r.lambda, std::conj(r.lambda)})
      if (std::abs(l - lambda) <= 1e-7 * (1.0 + std::abs(lambda))) return true;
  return false;
}

template <int D>
void check_generating_eigenvalues(bool turning, unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const int n = testing::sample_count("UAM_SPECTRUM_SAMPLES", 100);
  int roots_found = 0, counted = 0;
  for (double tau : {0.05, 0.3, 0.61, 0.95})
    for (int i = 0; i < n; ++i) {
      const testing::TrueUam<D> truth =
          turning ? testing::sample_turning_uam<D>(sampler, 4.0 * kPi, false)
                  : testing::sample_uam<D>(sampler);
      const Linear<D> m1 = truth.relative(tau).template topLeftCorner<D, D>(),
                      m2 = truth.relative(1.0).template topLeftCorner<D, D>();
      const KeyTimeSpectrum<D> s = key_time_spectrum<D>(m1, m2, tau, kTurn);
      const Linear<D> k = truth.k.template topLeftCorner<D, D>();
      const Eigen::Matrix<cplx, D, 1> eigenvalues = k.eigenvalues();
      bool all = true;
      for (int j = 0; j < D; ++j) all = all && is_root<D>(s, eigenvalues(j));
      roots_found += all;
      counted += s.count >= 0 && s.found == s.count;
      // Each root's null vector is one: |T(lambda) p| at the rounding of T's entries.
      for (const auto& r : s.roots) {
        const cplx mu = std::sqrt(r.lambda);
        const auto sig = [&](double t) { return std::sinh(t * mu) / mu; };
        const Eigen::Matrix<cplx, D, D> t = sig(1.0) * m1.template cast<cplx>() -
                                            sig(tau) * m2.template cast<cplx>() -
                                            sig(1.0 - tau) * Eigen::Matrix<cplx, D, D>::Identity();
        EXPECT_LE((t * r.p).norm(), 1e-9 * t.norm()) << "lambda " << r.lambda;
      }
    }
  std::cout << "[spectrum] D=" << D << (turning ? " turning" : "")
            << ": the generating eigenvalues are roots in " << roots_found << " of " << 4 * n
            << ", every counted root found in " << counted << "\n";
  EXPECT_GE(roots_found, 0.99 * 4 * n);
  EXPECT_GE(counted, 0.99 * 4 * n);
}

TEST(KeyTimeSpectrum, HoldsTheGeneratingEigenvaluesIn2D) {
  check_generating_eigenvalues<2>(false, testing::test_seed() + 801);
  check_generating_eigenvalues<2>(true, testing::test_seed() + 802);
}
TEST(KeyTimeSpectrum, HoldsTheGeneratingEigenvaluesIn3D) {
  check_generating_eigenvalues<3>(false, testing::test_seed() + 803);
  check_generating_eigenvalues<3>(true, testing::test_seed() + 804);
}

// At tau = 1/2, T = sigma_{1/2} (2 cosh(mu / 2) M1 - M2 - I): its roots are the principal
// (2 arccosh x)^2 of the doubling formula (and mu = 2 pi i m, where T = 0).
TEST(KeyTimeSpectrum, AtOneHalfIsTheDoublingFormula) {
  sampling::ConfigurationSampler<3> sampler(testing::test_seed() + 805);
  for (int i = 0; i < 50; ++i) {
    const testing::TrueUam<3> truth = testing::sample_uam<3>(sampler);
    const Linear<3> m1 = truth.relative(0.5).topLeftCorner<3, 3>(),
                    m2 = truth.relative(1.0).topLeftCorner<3, 3>();
    const KeyTimeSpectrum<3> s = key_time_spectrum<3>(m1, m2, 0.5, kTurn);
    const Eigen::Matrix<cplx, 3, 1> x =
        (m1.inverse() * (m2 + Linear<3>::Identity()) / 2.0).eigenvalues();
    for (int j = 0; j < 3; ++j) {
      const cplx mu = 2.0 * std::acosh(x(j));
      if (std::abs(std::sinh(mu)) < 1e-3 || mu.real() > s.max_stretch) continue;
      EXPECT_TRUE(is_root<3>(s, mu * mu)) << "x " << x(j) << " case " << i;
    }
    // mu = 2 pi i m, m = 1..5, T = 0: counted with multiplicity 3, not listed.
    EXPECT_EQ(s.undetermined, 15) << "case " << i;
  }
}

// A rational tau = 3 / 10: T = 0 at mu = 10 pi i (sinh of mu, of 0.3 mu and of 0.7 mu all 0),
// a root of multiplicity D whatever the poses, counted and not listed; the count still closes.
TEST(KeyTimeSpectrum, ARationalTauHasRootsWhateverThePoses) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 806);
  for (int i = 0; i < 50; ++i) {
    const testing::TrueUam<2> truth = testing::sample_uam<2>(sampler);
    const KeyTimeSpectrum<2> s =
        key_time_spectrum<2>(truth.relative(0.3).topLeftCorner<2, 2>(),
                             truth.relative(1.0).topLeftCorner<2, 2>(), 0.3, kTurn);
    EXPECT_EQ(s.undetermined, 2) << "case " << i;
    EXPECT_EQ(s.found, s.count) << "case " << i;
  }
}

}  // namespace
}  // namespace uam
