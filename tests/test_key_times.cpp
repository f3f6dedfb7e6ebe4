// uam-mid at key times (solver/key_times.hpp) on poses sampled from true UAMs in world
// coordinates (testing/true_uam.hpp) at s = 0, tau, 1. Every answer needs no oracle: the poses are
// met, and A^-1 A'' = K by finite differences. UAM_KEY_TIME_SAMPLES sets the number of
// configurations per (tau, dimension) (default 200; the acceptance run of docs/math.md uses 10000).
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "solver/branches.hpp"
#include "solver/key_times.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/true_uam.hpp"

namespace uam {
namespace {

int samples() { return testing::sample_count("UAM_KEY_TIME_SAMPLES", 200); }

using testing::sample_uam;
using testing::TrueUam;

// A''(t) by the sixth-order central difference of A at step h: truncation ~ (h^2 |K|)^3 |A K| /
// 560 and rounding ~ 6 delta M / h^2 (delta ~ 1e-15, the evaluation's error relative to its
// largest intermediate M, below); with h = 0.03 / sqrt(max(1, |K|)) both are below 1e-11 M |K|.
template <int D>
Hom<D> second_difference(const ClosedFormMotion<D>& m, double t, double h) {
  constexpr double c[] = {-49.0 / 18.0, 3.0 / 2.0, -3.0 / 20.0, 1.0 / 90.0};
  Hom<D> sum = c[0] * m.relative_pose(t);
  for (int j = 1; j <= 3; ++j)
    sum += c[j] * (m.relative_pose(t + j * h) + m.relative_pose(t - j * h));
  return sum / (h * h);
}

template <int D>
void check_key_times(double tau, unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const int n = samples();
  int solved = 0, same_k = 0;
  double worst_miss = 0.0, worst_k = 0.0;
  for (int i = 0; i < n; ++i) {
    const TrueUam<D> truth = sample_uam<D>(sampler);
    const auto poses = truth.poses(tau);
    const auto motion = solve_uam_at_tau<D>(poses, tau);
    if (!motion) {
      EXPECT_EQ(motion.failure().reason, Reason::kNotFound) << motion.failure().message;
      continue;
    }
    ++solved;
    const double scale = configuration_scale<D>(poses);
    const double s[] = {0.0, tau, 1.0};
    for (int p = 0; p < 3; ++p) {
      const double miss =
          (motion->vertices(s[p]) - poses[static_cast<std::size_t>(p)]).cwiseAbs().maxCoeff() /
          scale;
      worst_miss = std::max(worst_miss, miss);
      EXPECT_LT(miss, 1e-12) << "D " << D << " tau " << tau << " case " << i << " pose " << p;
    }
    // A'' = A K (constant local acceleration A^-1 A'' = K) by finite differences, relative to
    // M |K| with M = max(|A|, |C|, |V| |S|), the largest intermediate of A = C + V S, whose
    // rounding the differences amplify. Multiplying by A^-1 instead would amplify it by cond(A),
    // unbounded where a motion flips.
    const Hom<D> k = motion->local_acceleration();
    const double size = std::max(1.0, k.cwiseAbs().maxCoeff());
    const double h = 0.03 / std::sqrt(size);
    for (double t : {-0.3, 0.2, tau, 0.8, 1.2}) {
      const Hom<D> a = motion->relative_pose(t);
      const double intermediate =
          std::max({a.cwiseAbs().maxCoeff(), motion->cosh_part(t).cwiseAbs().maxCoeff(),
                    motion->initial_velocity().cwiseAbs().maxCoeff() *
                        motion->sinhc_part(t).cwiseAbs().maxCoeff()});
      const double gap = (second_difference<D>(*motion, t, h) - a * k).cwiseAbs().maxCoeff() /
                         (intermediate * size);
      worst_k = std::max(worst_k, gap);
      EXPECT_LT(gap, 1e-10) << "D " << D << " tau " << tau << " case " << i << " t " << t;
    }
    same_k += (k - truth.k).cwiseAbs().maxCoeff() < 1e-8 * size;
  }
  std::cout << "[key-times] D=" << D << " tau=" << tau << ": " << solved << " of " << n
            << " solved (" << same_k << " with the generating K), worst pose miss " << worst_miss
            << ", worst |A'' - A K| / (M |K|) " << worst_k << "\n";
  // Every configuration has a real UAM (the generating one); the branches from known motions
  // reach one on all but a few (docs/math.md, "Key times").
  EXPECT_GE(solved, 0.95 * n) << "D " << D << " tau " << tau;
}

TEST(KeyTimes, MeetThePosesWithConstantLocalAccelerationIn2D) {
  for (double tau : {0.1, 0.3, 0.7, 0.9}) check_key_times<2>(tau, testing::test_seed() + 301);
}

TEST(KeyTimes, MeetThePosesWithConstantLocalAccelerationIn3D) {
  for (double tau : {0.1, 0.3, 0.7, 0.9}) check_key_times<3>(tau, testing::test_seed() + 302);
}

// At tau = 1/2 the key-time solve is the closed form itself: the same motion, bit for bit.
TEST(KeyTimes, AreTheClosedFormAtOneHalf) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 303);
  for (int i = 0; i < 50; ++i) {
    const auto poses = sample_uam<2>(sampler).poses(0.5);
    const auto closed = solve_closed_form<2>(Method::kUamMid, poses);
    const auto keyed = solve_uam_at_tau<2>(poses, 0.5);
    ASSERT_EQ(closed.ok(), keyed.ok());
    if (!closed) continue;
    for (double t : {-0.5, 0.25, 0.5, 0.75, 1.5})
      EXPECT_EQ(closed->vertices(t), keyed->vertices(t));
  }
}

// Near tau = 1/2 the solution moves continuously from the closed form's.
TEST(KeyTimes, ContinueTheClosedFormNearOneHalf) {
  sampling::ConfigurationSampler<3> sampler(testing::test_seed() + 304);
  for (int i = 0; i < 30; ++i) {
    const TrueUam<3> truth = sample_uam<3>(sampler);
    const auto poses = truth.poses(0.5);
    const auto closed = solve_closed_form<3>(Method::kUamMid, poses);
    if (!closed) continue;
    // The same poses, the middle one declared at 1/2 + 1e-7: K moves by O(1e-7).
    const auto keyed = solve_uam_at_tau<3>(poses, 0.5 + 1e-7);
    ASSERT_TRUE(keyed.ok()) << keyed.failure().message;
    const double size = std::max(1.0, closed->local_acceleration().cwiseAbs().maxCoeff());
    EXPECT_LT((keyed->local_acceleration() - closed->local_acceleration()).cwiseAbs().maxCoeff(),
              1e-4 * size);
  }
}

// Where no path from a known motion reaches tau, the answer is the least measure among the
// motions from the spectrum (and the other seeds), found without polishing the blocks whose lower
// bounds on the measure exceed the least found (key_times.cpp, spectrum_branches): the same
// motion, bit for bit, as the default of the listing, which polishes every block. Cases 14 and 32
// of this seed (the inputs of the benchmark key-times-solve/3d/30) take that path.
TEST(KeyTimes, TheLeastMeasureSearchChoosesTheListingsDefault) {
  sampling::ConfigurationSampler<3> sampler(20261223);
  for (int i = 0; i < 33; ++i) {
    const auto poses = sample_uam<3>(sampler).poses(0.3);
    const auto chosen = solve_uam_at_tau<3>(poses, 0.3);
    const auto all = solve_all_uam_at_tau<3>(poses, 0.3);
    ASSERT_EQ(chosen.ok(), all.ok()) << "case " << i;
    if (!chosen) continue;
    int defaults = 0;
    for (const BranchMotion<3>& b : all->motions)
      if (b.is_default) {
        ++defaults;
        EXPECT_EQ(b.motion.vertices(0.3), chosen->vertices(0.3)) << "case " << i;
      }
    EXPECT_EQ(defaults, 1) << "case " << i;
  }
}

TEST(KeyTimes, RejectAMiddleTimeOutsideTheEnds) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 305);
  const auto poses = sample_uam<2>(sampler).poses(0.3);
  for (double tau : {0.0, 1.0, -0.2, 1.5, std::nan("")}) {
    const auto m = solve_uam_at_tau<2>(poses, tau);
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.failure().reason, Reason::kInvalidInput);
  }
}

}  // namespace
}  // namespace uam
