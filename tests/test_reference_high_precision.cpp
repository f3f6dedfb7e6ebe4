// The closed form against the high-precision reference (reference/high_precision.hpp), which
// solves the defining equations at 128 bits (kDefaultPrecisionBits): the ground truth for the
// closed form's accuracy.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "analysis/conditioning.hpp"
#include "reference/high_precision.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/structured_sampling.hpp"

namespace uam {
namespace {

// The issue's bar for the double-precision closed form against exact answers, relative to the
// configuration's scale (sampling::scale_of).
constexpr double kGroundTruthAgreement = 1e-13;
// The times compared: the poses and inside [0, 1] at the bar; outside it, where a motion
// reaches G1^-1/2 and beyond, the bar times the condition number of the relative motions
// (rounding the poses moves a small eigenvalue of G1 by eps |G1|, a relative change of
// eps kappa, which any double-precision answer inherits).
constexpr double kInside[] = {0.25, 0.5, 0.7, 1.0};
constexpr double kOutside[] = {-0.5, 1.5};

template <int D>
double relative_condition(const std::vector<Vertices<D>>& poses) {
  const Hom<D> f0 = *world_from_local<D>(poses[0], "p0");
  double kappa = 1.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Eigen::MatrixXd g =
        (f0.inverse() * *world_from_local<D>(poses[i], "p")).template topLeftCorner<D, D>();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(g);
    kappa = std::max(kappa, svd.singularValues()(0) / svd.singularValues()(D - 1));
  }
  return kappa;
}

struct Tally {
  int motions = 0, absent = 0;
  double worst = 0.0;
};

// Solves `count` configurations of a regime with each method and compares vertices.
template <int D>
Tally compare_regime(sampling::Regime regime, int count, unsigned seed, double tolerance) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  Tally tally;
  for (int i = 0; i < count; ++i) {
    const auto c = sampler.sample(regime);
    for (int k = 0; k < 3; ++k) {
      std::vector<Vertices<D>> poses = {c.p0, c.p1};
      if (k == 2) poses = {c.p0, c.pm, c.p1};
      const auto ours = solve_closed_form<D>(methods[k], poses);
      const std::vector<reference::DynamicMatrix> dyn(poses.begin(), poses.end());
      const auto truth = reference::high_precision_solve(methods[k], dyn);
      EXPECT_TRUE(truth || truth.failure().reason != Reason::kIllConditioned)
          << sampling::regime_name(regime) << " #" << i << ": " << truth.failure().message;
      if (!ours || !truth) {
        EXPECT_EQ(ours.ok(), truth.ok()) << sampling::regime_name(regime) << " #" << i;
        ++tally.absent;
        continue;
      }
      ++tally.motions;
      const double scale = sampling::scale_of<D>(poses);
      const double kappa = relative_condition<D>(poses);
      for (double t : {kInside[0], kInside[1], kInside[2], kInside[3], kOutside[0], kOutside[1]}) {
        const double bar = t < 0.0 || t > 1.0 ? tolerance * kappa : tolerance;
        // Relative to the larger of the poses' scale and the true vertices at t (outside
        // [0, 1] a motion may grow past its poses).
        const auto exact = truth->vertices(t);
        const double err = (ours->vertices(t) - exact).cwiseAbs().maxCoeff() /
                           std::max(scale, exact.cwiseAbs().maxCoeff());
        tally.worst = std::max(tally.worst, err / (bar / tolerance));
        EXPECT_LT(err, bar) << sampling::regime_name(regime) << " #" << i << " "
                            << method_name(methods[k]) << " t=" << t;
      }
    }
  }
  std::cout << "[mpfr] " << D << "D " << sampling::regime_name(regime) << ": " << tally.motions
            << " motions (" << tally.absent << " without a real one), worst error "
            << "(outside [0, 1]: per unit condition number) " << tally.worst << "\n";
  return tally;
}

TEST(ReferenceHighPrecision, ClosedFormMatchesOnGenericConfigurations2D) {
  const int n = testing::sample_count("UAM_HIGH_PRECISION_SAMPLES", 500);
  const Tally t = compare_regime<2>(sampling::Regime::kGeneric, n, testing::test_seed() + 51,
                                    kGroundTruthAgreement);
  EXPECT_GT(t.motions, 2 * n);  // several methods per configuration, most of them existing
}
TEST(ReferenceHighPrecision, ClosedFormMatchesOnGenericConfigurations3D) {
  const int n = testing::sample_count("UAM_HIGH_PRECISION_SAMPLES", 500);
  const Tally t = compare_regime<3>(sampling::Regime::kGeneric, n, testing::test_seed() + 52,
                                    kGroundTruthAgreement);
  EXPECT_GT(t.motions, 2 * n);  // several methods per configuration, most of them existing
}

// Near-confluent and structured spectra, where the closed form switches to Taylor series of its
// divided differences: clustered eigenvalues near the identity, Jordan blocks (shears),
// repeated eigenvalues (uniform scalings), pure translations, rotations, similarities, and
// poses of size 1e-6 or 1e6. UAM_HIGH_PRECISION_REGIME_SAMPLES sets the configurations per
// regime and dimension (default 25).
TEST(ReferenceHighPrecision, ClosedFormMatchesOnConfluentAndStructuredSpectra) {
  using sampling::Regime;
  unsigned seed = testing::test_seed() + 53;
  const int n = testing::sample_count("UAM_HIGH_PRECISION_REGIME_SAMPLES", 25);
  for (Regime r :
       {Regime::kNearIdentity, Regime::kShear, Regime::kUniformScaling, Regime::kTranslation,
        Regime::kRotation, Regime::kRotationScaling, Regime::kScaleExtremes}) {
    compare_regime<2>(r, n, ++seed, kGroundTruthAgreement);
    compare_regime<3>(r, n, ++seed, kGroundTruthAgreement);
  }
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// The structured family in general position (testing/structured_sampling.hpp): 200
// configurations per dimension and method, across every kind of map, dyadic and arbitrary,
// exact and perturbed. The closed form agrees with the 128-bit reference within 1e-13 kappa
// (kappa: the relative motions' condition, relative_condition) at every compared time, or
// declines as ill-conditioned; kappa includes the distance of the eigenvalues of G1 or c to the
// method's cut (cut_condition, analysis/conditioning.hpp). Existence agrees except for maps on a
// branch cut (half turns, reflections, Jordan blocks at a negative eigenvalue), where rounding the
// poses decides it.
template <int D>
void compare_structured(unsigned seed) {
  sampling::StructuredSampler<D> sampler(seed);
  const auto& maps = sampling::all_structured_maps();
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  constexpr int kCount = 200;
  for (int k = 0; k < 3; ++k) {
    int motions = 0, declined = 0;
    double worst = 0.0;
    for (int i = 0; i < kCount; ++i) {
      const auto map = maps[static_cast<std::size_t>(i) % maps.size()];
      const auto c = sampler.sample(map, (i / 10) % 2 == 0, (i / 20) % 2 == 1);
      std::vector<Vertices<D>> poses = {c.p0, c.p1};
      if (k == 2) poses = {c.p0, c.pm, c.p1};
      const std::string where = std::string(method_name(methods[k])) + " " +
                                sampling::structured_map_name(map) + " #" + std::to_string(i);
      const auto ours = solve_closed_form<D>(methods[k], poses);
      if (!ours && ours.failure().reason == Reason::kIllConditioned) {
        ++declined;
        continue;
      }
      const std::vector<reference::DynamicMatrix> dyn(poses.begin(), poses.end());
      const auto truth = reference::high_precision_solve(methods[k], dyn);
      const bool on_cut = map == sampling::StructuredMap::kHalfTurn ||
                          map == sampling::StructuredMap::kReflection ||
                          map == sampling::StructuredMap::kJordan;
      if (!ours || !truth) {
        if (!on_cut) {
          EXPECT_EQ(ours.ok(), truth.ok())
              << D << "D " << where << " " << (truth ? "" : truth.failure().message);
        }
        continue;
      }
      ++motions;
      const double scale = sampling::scale_of<D>(poses);
      const double kappa = relative_condition<D>(poses) * cut_condition<D>(methods[k], poses);
      for (double t : {kInside[0], kInside[1], kInside[2], kInside[3], kOutside[0], kOutside[1]}) {
        const auto exact = truth->vertices(t);
        const double err = (ours->vertices(t) - exact).cwiseAbs().maxCoeff() /
                           std::max(scale, exact.cwiseAbs().maxCoeff());
        worst = std::max(worst, err / kappa);
        EXPECT_LT(err, kGroundTruthAgreement * kappa) << D << "D " << where << " t=" << t;
      }
    }
    std::cout << "[mpfr] " << D << "D structured " << method_name(methods[k]) << ": " << motions
              << " motions, " << declined << " declined, worst error per unit kappa " << worst
              << "\n";
    EXPECT_GT(motions, kCount / 2);
    EXPECT_LE(declined, kCount / 100);
  }
}

TEST(ReferenceHighPrecision, ClosedFormMatchesOnTheStructuredFamily2D) {
  compare_structured<2>(testing::test_seed() + 61);
}
TEST(ReferenceHighPrecision, ClosedFormMatchesOnTheStructuredFamily3D) {
  compare_structured<3>(testing::test_seed() + 62);
}

}  // namespace
}  // namespace uam
