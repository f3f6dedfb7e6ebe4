// uam-spline (solver/uam_spline.hpp), checked without an oracle: poses sampled from one true UAM
// (testing/true_uam.hpp) at random increasing key times give back that UAM; on generic poses
// every pose is met, the velocity is continuous at the joins and each piece has a constant
// local acceleration; world affine maps and time reversal commute with the construction.
// UAM_SPLINE_SAMPLES sets the number of configurations per (N, dimension) (default 40; the
// acceptance run of docs/math.md uses 1000).
#include <gtest/gtest.h>

#include <iostream>

#include "solver/key_times.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "solver/uam_spline.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/true_uam.hpp"

namespace uam {
namespace {

using testing::sample_uam;
using testing::TrueUam;

int samples() { return testing::sample_count("UAM_SPLINE_SAMPLES", 40); }

// N increasing key times from a random start, with gaps of random size summing to about 1.
template <int D>
std::vector<double> random_key_times(sampling::ConfigurationSampler<D>& s, int n) {
  std::vector<double> t{s.uniform(-1.0, 1.0)};
  for (int i = 1; i < n; ++i) t.push_back(t.back() + s.uniform(0.25, 1.75) / (n - 1));
  return t;
}

template <int D>
double frame_gap(const Hom<D>& a, const Hom<D>& b, double scale) {
  return (vertices_of<D>(a) - vertices_of<D>(b)).cwiseAbs().maxCoeff() / scale;
}

template <int D>
void check_reproduction(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  for (int n = 4; n <= 8; ++n) {
    int solved = 0, iterations = 0;
    double worst = 0.0;
    for (int c = 0; c < samples(); ++c) {
      const TrueUam<D> truth = sample_uam<D>(sampler);
      const std::vector<double> keys = random_key_times<D>(sampler, n);
      const double t0 = keys.front(), span = keys.back() - keys.front();
      std::vector<double> s;  // the true UAM's own time, 0 to 1 over the key times
      for (double t : keys) s.push_back((t - t0) / span);
      const auto poses = truth.poses_at(s);
      const auto spline = solve_uam_spline<D>(poses, keys);
      EXPECT_TRUE(spline.ok()) << "N " << n << " case " << c << ": " << spline.failure().message;
      if (!spline) continue;
      ++solved;
      iterations = std::max(iterations, spline->iterations());
      const double scale = configuration_scale<D>(poses);
      for (int j = 0; j <= 20; ++j) {
        const double t = t0 + span * (-0.1 + 1.2 * j / 20.0);
        const double gap = frame_gap<D>(spline->pose(t), truth.frame((t - t0) / span), scale);
        worst = std::max(worst, gap);
        EXPECT_LT(gap, 1e-10) << "D " << D << " N " << n << " case " << c << " t " << t;
      }
    }
    std::cout << "[uam-spline] D=" << D << " N=" << n << ": " << solved << " reproduced, worst "
              << worst << ", at most " << iterations << " iterations\n";
  }
}

TEST(UamSpline, ReproducesTheUamItsPosesCameFromIn2D) {
  check_reproduction<2>(testing::test_seed() + 401);
}
TEST(UamSpline, ReproducesTheUamItsPosesCameFromIn3D) {
  check_reproduction<3>(testing::test_seed() + 402);
}

// Generic poses: those of a true UAM at random key times with every vertex moved by up to 2% of
// the first pose's size (its bounding-box diagonal), so that no single UAM meets them and the
// pieces' accelerations jump.
template <int D>
struct Generic {
  std::vector<Vertices<D>> poses;
  std::vector<double> keys;
};

template <int D>
Generic<D> generic_poses(sampling::ConfigurationSampler<D>& sampler, int n) {
  const TrueUam<D> truth = sample_uam<D>(sampler);
  Generic<D> g;
  g.keys = random_key_times<D>(sampler, n);
  std::vector<double> s;
  for (double t : g.keys) s.push_back((t - g.keys.front()) / (g.keys.back() - g.keys.front()));
  g.poses = truth.poses_at(s);
  const double size =
      configuration_scale<D>({Vertices<D>(g.poses[0].colwise() - g.poses[0].rowwise().mean())});
  for (auto& p : g.poses)
    for (int c = 0; c <= D; ++c)
      for (int r = 0; r < D; ++r) p(r, c) += 0.02 * size * sampler.uniform(-1.0, 1.0);
  return g;
}

// F'' at t on one piece by the sixth-order central difference (test_key_times.cpp's step rule).
template <int D>
Hom<D> second_difference(const UamSpline<D>& m, int piece, double t, double h) {
  constexpr double c[] = {-49.0 / 18.0, 3.0 / 2.0, -3.0 / 20.0, 1.0 / 90.0};
  Hom<D> sum = c[0] * m.piece_pose(piece, t);
  for (int j = 1; j <= 3; ++j)
    sum += c[j] * (m.piece_pose(piece, t + j * h) + m.piece_pose(piece, t - j * h));
  return sum / (h * h);
}

template <int D>
void check_generic(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  for (int n : {3, 4, 6, 8}) {
    int solved = 0;
    double worst_pose = 0.0, worst_join = 0.0, worst_k = 0.0, largest_jump = 0.0;
    for (int c = 0; c < samples(); ++c) {
      const Generic<D> g = generic_poses<D>(sampler, n);
      const auto spline = solve_uam_spline<D>(g.poses, g.keys);
      if (!spline) {
        EXPECT_EQ(spline.failure().reason, Reason::kNotFound) << spline.failure().message;
        continue;
      }
      ++solved;
      const double scale = configuration_scale<D>(g.poses);
      for (int i = 0; i < n; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const double miss =
            (spline->vertices(g.keys[u]) - g.poses[u]).cwiseAbs().maxCoeff() / scale;
        worst_pose = std::max(worst_pose, miss);
        EXPECT_LT(miss, 1e-12) << "D " << D << " N " << n << " case " << c << " pose " << i;
      }
      for (int i = 1; i + 1 < n; ++i) {  // C1: the two pieces' world velocities at t_i
        const double t = g.keys[static_cast<std::size_t>(i)];
        const MotionState<D> left = spline->piece_state(i - 1, t),
                             right = spline->piece_state(i, t);
        const double speed = std::max(left.velocity.cwiseAbs().maxCoeff(), scale);
        const double gap = (left.velocity - right.velocity).cwiseAbs().maxCoeff() / speed;
        worst_join = std::max(worst_join, gap);
        EXPECT_LT(gap, 1e-10) << "D " << D << " N " << n << " case " << c << " join " << i;
      }
      for (int i = 0; i + 1 < n; ++i) {  // F'' = F K_i inside each piece
        const double a = g.keys[static_cast<std::size_t>(i)],
                     b = g.keys[static_cast<std::size_t>(i) + 1];
        const Hom<D> k = spline->local_acceleration(i);
        const double size = std::max(1.0, k.cwiseAbs().maxCoeff());
        for (double f : {0.25, 0.5, 0.75}) {
          const double t = a + f * (b - a);
          const Hom<D> frame = spline->piece_pose(i, t);
          const double gap =
              (second_difference<D>(*spline, i, t, 0.03 / std::sqrt(size)) - frame * k)
                  .cwiseAbs()
                  .maxCoeff() /
              (frame.cwiseAbs().maxCoeff() * size);
          worst_k = std::max(worst_k, gap);
          EXPECT_LT(gap, 1e-9) << "D " << D << " N " << n << " case " << c << " piece " << i;
        }
      }
      largest_jump = std::max(largest_jump, spline->largest_acceleration_jump());
    }
    std::cout << "[uam-spline generic] D=" << D << " N=" << n << ": " << solved << " of "
              << samples() << " solved; worst pose miss " << worst_pose << ", velocity jump "
              << worst_join << ", |F'' - F K| " << worst_k << "; largest acceleration jump "
              << largest_jump << "\n";
    EXPECT_GE(solved, 0.9 * samples()) << "D " << D << " N " << n;
  }
}

TEST(UamSpline, MeetsGenericPosesWithContinuousVelocityIn2D) {
  check_generic<2>(testing::test_seed() + 403);
}
TEST(UamSpline, MeetsGenericPosesWithContinuousVelocityIn3D) {
  check_generic<3>(testing::test_seed() + 404);
}

// A world affine map M (any invertible linear part, any translation) commutes with the spline:
// the spline through M P_i is M times the spline through P_i.
template <int D>
void check_affine_invariance(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int compared = 0;
  for (int c = 0; c < samples(); ++c) {
    const Generic<D> g = generic_poses<D>(sampler, 5);
    Hom<D> map = Hom<D>::Identity();
    for (int r = 0; r < D; ++r) {
      for (int k = 0; k < D; ++k) map(r, k) = (r == k ? 1.5 : 0.0) + sampler.uniform(-0.6, 0.6);
      map(r, D) = sampler.uniform(-20.0, 20.0);
    }
    std::vector<Vertices<D>> mapped;
    for (const auto& p : g.poses) {
      Vertices<D> q = map.template topLeftCorner<D, D>() * p;
      q.colwise() += map.template topRightCorner<D, 1>();
      mapped.push_back(q);
    }
    const auto a = solve_uam_spline<D>(g.poses, g.keys), b = solve_uam_spline<D>(mapped, g.keys);
    EXPECT_EQ(a.ok(), b.ok()) << "D " << D << " case " << c;
    if (!a || !b) continue;
    ++compared;
    const double scale = configuration_scale<D>(mapped);
    for (int j = 0; j <= 16; ++j) {
      const double t = g.keys.front() + (g.keys.back() - g.keys.front()) * (-0.1 + 1.2 * j / 16.0);
      EXPECT_LT(frame_gap<D>(Hom<D>(map * a->pose(t)), b->pose(t), scale), 1e-10)
          << "D " << D << " case " << c << " t " << t;
    }
  }
  EXPECT_GE(compared, 0.9 * samples());
}

TEST(UamSpline, CommutesWithWorldAffineMapsIn2D) {
  check_affine_invariance<2>(testing::test_seed() + 405);
}
TEST(UamSpline, CommutesWithWorldAffineMapsIn3D) {
  check_affine_invariance<3>(testing::test_seed() + 406);
}

// Reversal: the poses in reverse order at key times -t_N-1 < ... < -t_0 give F(-t), and one is
// found exactly when the other is.
template <int D>
void check_reversal(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int compared = 0;
  double worst_of_all = 0.0;
  for (int c = 0; c < samples(); ++c) {
    const Generic<D> g = generic_poses<D>(sampler, 6);
    std::vector<Vertices<D>> back(g.poses.rbegin(), g.poses.rend());
    std::vector<double> keys;
    for (auto it = g.keys.rbegin(); it != g.keys.rend(); ++it) keys.push_back(-*it);
    const auto a = solve_uam_spline<D>(g.poses, g.keys), b = solve_uam_spline<D>(back, keys);
    EXPECT_EQ(a.ok(), b.ok()) << "D " << D << " case " << c;
    if (!a || !b) continue;
    ++compared;
    const double scale = configuration_scale<D>(g.poses);
    double worst = 0.0;
    for (int j = 0; j <= 16; ++j) {
      const double t = g.keys.front() + (g.keys.back() - g.keys.front()) * (-0.1 + 1.2 * j / 16.0);
      worst = std::max(worst, frame_gap<D>(a->pose(t), b->pose(-t), scale));
    }
    EXPECT_LT(worst, 1e-10) << "D " << D << " case " << c;
    worst_of_all = std::max(worst_of_all, worst);
  }
  std::cout << "[uam-spline reversal] D=" << D << ": " << compared << " of " << samples()
            << " solved both ways, frames apart by at most " << worst_of_all << " of the scale\n";
  EXPECT_GE(compared, 0.9 * samples());
}

TEST(UamSpline, ReversedPosesGiveTheReversedMotionIn2D) {
  check_reversal<2>(testing::test_seed() + 407);
}
TEST(UamSpline, ReversedPosesGiveTheReversedMotionIn3D) {
  check_reversal<3>(testing::test_seed() + 408);
}

// Three poses: the UAM at key times (one piece's K for both, no jump) wherever that is found;
// two poses: the SAM.
TEST(UamSpline, IsTheUamAtKeyTimesThroughThreePosesAndTheSamThroughTwo) {
  sampling::ConfigurationSampler<3> sampler(testing::test_seed() + 409);
  int compared = 0, another = 0;
  for (int c = 0; c < samples(); ++c) {
    const Generic<3> g = generic_poses<3>(sampler, 3);
    const double span = g.keys[2] - g.keys[0];
    const auto uam = solve_uam_at_tau<3>(g.poses, (g.keys[1] - g.keys[0]) / span);
    const auto spline = solve_uam_spline<3>(g.poses, g.keys);
    if (!uam) continue;
    ASSERT_TRUE(spline.ok()) << spline.failure().message;
    const double scale = configuration_scale<3>(g.poses);
    // Several real UAMs can meet three poses (docs/math.md, "Every real UAM"): where the spline's
    // start from the key-time UAM converged to another, it must be one of them too (one K for
    // both pieces), and is not compared frame by frame.
    const Hom<3> k_uam = uam->local_acceleration() / (span * span);
    const double k_size = 1.0 + k_uam.cwiseAbs().maxCoeff();
    if ((spline->local_acceleration(0) - k_uam).cwiseAbs().maxCoeff() > 1e-6 * k_size) {
      ++another;
      EXPECT_LT(
          (spline->local_acceleration(1) - spline->local_acceleration(0)).cwiseAbs().maxCoeff(),
          1e-8 * (1.0 + spline->local_acceleration(0).cwiseAbs().maxCoeff()))
          << "case " << c;
      continue;
    }
    ++compared;
    for (double f : {-0.2, 0.1, 0.4, 0.6, 0.9, 1.3})
      EXPECT_LT(frame_gap<3>(spline->pose(g.keys[0] + f * span), uam->pose(f), scale), 1e-10)
          << "case " << c << " at " << f;
    const std::vector<Vertices<3>> ends = {g.poses[0], g.poses[2]};
    const auto sam = solve_closed_form<3>(Method::kSam, ends);
    const auto two = solve_uam_spline<3>(ends, {0.0, 1.0});
    ASSERT_EQ(sam.ok(), two.ok());
    if (sam) {
      for (double t : {-0.5, 0.3, 0.8, 1.5}) EXPECT_EQ(two->vertices(t), sam->vertices(t));
    }
  }
  std::cout << "[uam-spline three poses] " << compared << " of " << samples()
            << " the key-time UAM, " << another << " another real UAM through the poses\n";
  EXPECT_GE(compared, 0.9 * samples());
}

TEST(UamSpline, RejectsTooFewPosesAndBadKeyTimes) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 410);
  const Generic<2> g = generic_poses<2>(sampler, 4);
  for (const std::vector<double>& keys :
       std::vector<std::vector<double>>{{0.0, 1.0, 1.0, 2.0},
                                        {0.0, 2.0, 1.0, 3.0},
                                        {0.0, 1.0, 2.0},
                                        {0.0, 1.0, std::nan(""), 3.0},
                                        {0.0, 1.0, 2.0, HUGE_VAL}}) {
    const auto s = solve_uam_spline<2>(g.poses, keys);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.failure().reason, Reason::kInvalidInput) << s.failure().message;
  }
  const auto one = solve_uam_spline<2>({g.poses[0]}, {});
  ASSERT_FALSE(one.ok());
  EXPECT_EQ(one.failure().reason, Reason::kInvalidInput);
  // Default key times: uniform over [0, 1].
  const auto uniform = solve_uam_spline<2>(g.poses);
  ASSERT_TRUE(uniform.ok()) << uniform.failure().message;
  EXPECT_EQ(uniform->key_times(), (std::vector<double>{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}));
}

}  // namespace
}  // namespace uam
