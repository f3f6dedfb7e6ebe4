// The Ceres fit (reference/least_squares.hpp): recovery of the closed form's K and V from the
// parabola start, and multistart finding several real UAMs through the same poses; at key times,
// agreement with solver/key_times.hpp's Newton solve, and both confirmed by the ODE reference.
#include <gtest/gtest.h>

#include <iostream>
#include <numbers>

#include "reference/least_squares.hpp"
#include "reference/ode.hpp"
#include "solver/key_times.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/true_uam.hpp"

namespace uam {
namespace {

// The issue's recovery bar for K and V, relative to their size.
constexpr double kRecovered = 1e-8;
// The issue's recovery rate on generic configurations.
constexpr double kRecoveryRate = 0.95;

template <int D>
void recovery(Method method, unsigned seed, int count) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int attempted = 0, recovered = 0;
  for (int i = 0; i < count; ++i) {
    const auto c = sampler.sample(sampling::Regime::kGeneric);
    std::vector<Vertices<D>> poses = {c.p0, c.p1};
    if (method == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
    const auto closed = solve_closed_form<D>(method, poses);
    if (!closed) continue;
    ++attempted;
    const auto fit = reference::fit_motion<D>(method, poses);
    const Hom<D>& k = closed->local_acceleration();
    const Hom<D>& v = closed->initial_velocity();
    // Reported with its cause: no convergence (Ceres's message), or another real UAM through
    // the same poses (converged, confirmed by the ODE path, different K).
    std::string cause = fit ? "" : fit.failure().message;
    if (fit) {
      const double err =
          std::max((fit->k - k).cwiseAbs().maxCoeff() / (1 + k.cwiseAbs().maxCoeff()),
                   (fit->v - v).cwiseAbs().maxCoeff() / (1 + v.cwiseAbs().maxCoeff()));
      if (err <= kRecovered) {
        ++recovered;
        continue;
      }
      const auto path = reference::integrate_motion<D>(fit->k, fit->v, {1.0}, {});
      const Hom<D> g1 = closed->relative_pose(1.0);
      cause = "converged to another solution (|K - K_closed| = " + std::to_string(err) +
              ", ODE misfit " + std::to_string((path[0] - g1).cwiseAbs().maxCoeff()) + ")";
    }
    std::cout << "[ceres] " << D << "D " << method_name(method) << " #" << i
              << " not recovered: " << cause << "\n";
  }
  const double rate = double(recovered) / attempted;
  std::cout << "[ceres] " << D << "D " << method_name(method) << ": recovered " << recovered
            << " of " << attempted << " (" << 100 * rate << "%)\n";
  EXPECT_GE(rate, kRecoveryRate);
  EXPECT_GE(attempted, count * 9 / 10);
}

TEST(ReferenceLeastSquares, RecoversUamMidFromTheParabolaStart2D) {
  recovery<2>(Method::kUamMid, testing::test_seed() + 61, 200);
}
TEST(ReferenceLeastSquares, RecoversUamMidFromTheParabolaStart3D) {
  recovery<3>(Method::kUamMid, testing::test_seed() + 62, 100);
}
TEST(ReferenceLeastSquares, RecoversUamRestFromTheParabolaStart2D) {
  recovery<2>(Method::kUamRest, testing::test_seed() + 63, 200);
}
TEST(ReferenceLeastSquares, RecoversUamRestFromTheParabolaStart3D) {
  recovery<3>(Method::kUamRest, testing::test_seed() + 64, 100);
}

// A rotation-dominated configuration: the triangle turns by 100 degrees and back to 60 at the
// intermediate pose, so c has complex eigenvalues and other branches of arccosh give further
// real UAMs (docs/math.md). Multistart must find at least two, each confirmed by the ODE path.
TEST(ReferenceLeastSquares, MultistartFindsSeveralUamsThroughTheSamePoses) {
  auto turned = [](double degrees, double stretch) {
    const double a = degrees * std::numbers::pi / 180.0;
    Eigen::Matrix2d r;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return sampling::affine<2>(stretch * r, Eigen::Vector2d(0.3 * stretch, -0.1));
  };
  const Vertices<2> p0 = (Vertices<2>() << 0, 1, 0.2, 0, 0, 0.9).finished();
  const Vertices<2> pm = sampling::moved<2>(p0, turned(60, 1.1));
  const Vertices<2> p1 = sampling::moved<2>(p0, turned(100, 1.2));
  const auto branches =
      reference::multistart<2>(Method::kUamMid, {p0, pm, p1}, 200, testing::test_seed() + 65);
  ASSERT_GE(branches.size(), 2u);
  for (const auto& b : branches) {
    std::cout << "[ceres] branch |K| = " << b.fit.k.norm() << ", found by " << b.found
              << " starts, pose misfit " << b.fit.misfit << ", ODE misfit " << b.ode_misfit << "\n";
    EXPECT_LT(b.ode_misfit, 1e-9);
  }
  // The smallest is the principal branch, the closed form's.
  const auto closed = solve_closed_form<2>(Method::kUamMid, {p0, pm, p1});
  ASSERT_TRUE(closed.ok());
  EXPECT_LT((branches[0].fit.k - closed->local_acceleration()).cwiseAbs().maxCoeff(), 1e-8);
}

// UAM_KEY_TIME_FIT_SAMPLES sets their number (else UAM_KEY_TIME_SAMPLES, else 60).
int key_time_samples() {
  return testing::sample_count("UAM_KEY_TIME_FIT_SAMPLES",
                               testing::sample_count("UAM_KEY_TIME_SAMPLES", 60));
}

// uam-mid at key times (0, tau, 1) on poses of true UAMs (testing/true_uam.hpp): the Ceres fit
// from its own parabola start and the Newton solve agree on K and V within 1e-8 where the fit
// converges to the same branch; a fit on another branch must still meet the poses, and every
// Newton answer is confirmed by integrating its ODE (reference/ode.hpp) to s = tau and 1.
template <int D>
void key_time_agreement(double tau, unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int solved = 0, fitted = 0, agreed = 0, other_branch = 0;
  double worst = 0.0, worst_ode = 0.0;
  for (int i = 0; i < key_time_samples(); ++i) {
    const auto truth = testing::sample_uam<D>(sampler);
    const auto poses = truth.poses(tau);
    const auto motion = solve_uam_at_tau<D>(poses, tau);
    if (!motion) continue;
    ++solved;
    const Hom<D> k = motion->local_acceleration(), v = motion->initial_velocity();
    const Hom<D> ga = motion->relative_pose(tau), gb = motion->relative_pose(1.0);
    const auto path = reference::integrate_motion<D>(k, v, {tau, 1.0}, {});
    const double ode =
        std::max((path[0] - ga).cwiseAbs().maxCoeff(), (path[1] - gb).cwiseAbs().maxCoeff()) /
        std::max(1.0, gb.cwiseAbs().maxCoeff());
    worst_ode = std::max(worst_ode, ode);
    EXPECT_LT(ode, 1e-9) << D << "D tau " << tau << " #" << i;
    const auto fit = reference::fit_at_key_time<D>(poses, tau);
    if (!fit) continue;
    ++fitted;
    const double err = std::max((fit->k - k).cwiseAbs().maxCoeff() / (1 + k.cwiseAbs().maxCoeff()),
                                (fit->v - v).cwiseAbs().maxCoeff() / (1 + v.cwiseAbs().maxCoeff()));
    if (err <= kRecovered) {
      ++agreed;
      worst = std::max(worst, err);
      continue;
    }
    ++other_branch;  // converged, so within kFitConverged of the poses: another real UAM
    EXPECT_LE(fit->misfit, 1e-9) << D << "D tau " << tau << " #" << i;
  }
  std::cout << "[ceres key times] " << D << "D tau " << tau << ": " << solved << " solved, "
            << fitted << " fitted, " << agreed << " agree (worst " << worst << "), " << other_branch
            << " on another branch; worst ODE misfit " << worst_ode << "\n";
  EXPECT_GE(agreed, 0.8 * fitted) << D << "D tau " << tau;
}

TEST(ReferenceLeastSquares, AgreesWithTheKeyTimeSolve2D) {
  for (double tau : {0.1, 0.3, 0.7, 0.9}) key_time_agreement<2>(tau, testing::test_seed() + 501);
}
TEST(ReferenceLeastSquares, AgreesWithTheKeyTimeSolve3D) {
  for (double tau : {0.1, 0.3, 0.7, 0.9}) key_time_agreement<3>(tau, testing::test_seed() + 502);
}

// At tau = 1/2 the key-time fit is the uam-mid fit.
TEST(ReferenceLeastSquares, KeyTimeFitAtOneHalfIsTheMidpointFit) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 503);
  for (int i = 0; i < 10; ++i) {
    const auto poses = testing::sample_uam<2>(sampler).poses(0.5);
    const auto a = reference::fit_motion<2>(Method::kUamMid, poses);
    const auto b = reference::fit_at_key_time<2>(poses, 0.5);
    ASSERT_EQ(a.ok(), b.ok());
    if (a) {
      EXPECT_EQ(a->k, b->k);
      EXPECT_EQ(a->v, b->v);
    }
  }
  const auto poses = testing::sample_uam<2>(sampler).poses(0.3);
  EXPECT_FALSE(reference::fit_at_key_time<2>(poses, 1.0).ok());
}

}  // namespace
}  // namespace uam
