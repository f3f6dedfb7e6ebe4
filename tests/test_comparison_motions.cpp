// The comparison motions (comparison/): each reaches its poses at its knot times, reproduces
// the SAM where the construction says it must, and fails with a reason where it cannot exist.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "comparison/catalog.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// Boundary poses of double-precision constructions on well-shaped poses of unit size.
constexpr double kPoseTolerance = 1e-12;

template <int D>
double pose_error(const Hom<D>& f, const Vertices<D>& p) {
  return (vertices_of<D>(f) - p).cwiseAbs().maxCoeff();
}

template <int D>
std::vector<Vertices<D>> random_poses(sampling::ConfigurationSampler<D>& s, int n) {
  // Consecutive poses a moderate affinity apart, so that every SAM between neighbours exists.
  std::vector<Vertices<D>> p{s.random_pose()};
  for (int i = 1; i < n; ++i) {
    const Hom<D> g =
        sampling::affine<D>(s.rotation(s.uniform(-1.0, 1.0)) * s.perturbed_identity(0.2),
                            Eigen::Matrix<double, D, 1>::Random());
    p.push_back(vertices_of<D>(Hom<D>(g * *world_from_local<D>(p.back(), "P"))));
  }
  return p;
}

template <class T>
class ComparisonMotions : public ::testing::Test {};
using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(ComparisonMotions, Dimensions);

// UAM_COMPARISON_TRIALS sets the number of random trials of every motion (default 50).
TYPED_TEST(ComparisonMotions, EveryMotionReachesItsPosesAtItsTimes) {
  constexpr int D = TypeParam::value;
  sampling::ConfigurationSampler<D> s(testing::test_seed() + 31 * D);
  int splines_not_found = 0;
  const int trials = testing::sample_count("UAM_COMPARISON_TRIALS", 50);
  for (int trial = 0; trial < trials; ++trial) {
    for (const MotionKind& kind : motion_kinds()) {
      const int n = kind.max_poses < 0 ? kind.min_poses + 2 : kind.min_poses;
      const auto poses = random_poses<D>(s, n);
      const auto m = make_motion<D>(kind.name, poses);
      // alexa needs real logarithms of the world frames themselves, which random poses lack.
      if (!m && kind.name == "alexa" && m.failure().reason == Reason::kNoRealSolution) continue;
      // uam-spline's search for its C1 spline may end without one on these large steps (3 of
      // the 100 seeded trials); each such answer is not-found (no proof), and they stay rare.
      if (!m && kind.name == "uam-spline" && m.failure().reason == Reason::kNotFound) {
        ++splines_not_found;
        continue;
      }
      ASSERT_TRUE(m.ok()) << kind.name << ": " << m.failure().message;
      for (int i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / (n - 1);
        EXPECT_LT(pose_error<D>((*m)->pose(t), poses[i]), kPoseTolerance)
            << kind.name << " pose " << i << " trial " << trial;
      }
      for (double t : {0.1, 0.37, 0.5, 0.81})
        EXPECT_TRUE((*m)->pose(t).allFinite()) << kind.name << " t = " << t;
    }
  }
  EXPECT_LE(splines_not_found, std::max(1, trials / 10));
}

// Poses on one SAM, P_i = SAM(i / (n - 1)): bisam's construction and the four-point
// subdivision reproduce that SAM (as their linear analogues reproduce a line).
TYPED_TEST(ComparisonMotions, SplinesOfPosesOnOneSamAreThatSam) {
  constexpr int D = TypeParam::value;
  sampling::ConfigurationSampler<D> s(testing::test_seed() + 37 * D);
  for (int trial = 0; trial < 20; ++trial) {
    const auto ends = random_poses<D>(s, 2);
    const auto sam = unchecked_sam<D>(ends[0], ends[1]);
    ASSERT_TRUE(sam.ok());
    for (const std::string name : {"bisam", "polysam-four-point", "polysam"}) {
      const int n = name == "bisam" ? 3 : 5;
      std::vector<Vertices<D>> poses;
      for (int i = 0; i < n; ++i) poses.push_back(sam->vertices(static_cast<double>(i) / (n - 1)));
      const auto m = make_motion<D>(name, poses);
      ASSERT_TRUE(m.ok()) << name;
      for (double t : {0.05, 0.3, 0.5, 0.66, 0.97})
        EXPECT_LT(((*m)->pose(t) - sam->pose(t)).cwiseAbs().maxCoeff(), 1e-11)
            << name << " t = " << t << " trial " << trial;
    }
  }
}

TYPED_TEST(ComparisonMotions, ClosedFormsBehindTheInterfaceAreTheSolversMotions) {
  constexpr int D = TypeParam::value;
  sampling::ConfigurationSampler<D> s(testing::test_seed() + 41 * D);
  const auto poses = random_poses<D>(s, 3);
  const auto direct = solve_closed_form<D>(Method::kUamMid, poses);
  const auto wrapped = make_motion<D>("uam-mid", poses);
  ASSERT_TRUE(direct.ok() && wrapped.ok());
  for (double t : {-0.2, 0.3, 1.4}) EXPECT_EQ((*wrapped)->pose(t), direct->pose(t));
  ASSERT_TRUE((*wrapped)->analytic_state(0.3).has_value());
}

TEST(ComparisonMotions, FailuresCarryTheirReason) {
  const Vertices<2> p0 = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  Vertices<2> mirrored = p0;
  mirrored.row(0) *= -1.0;
  const auto polar = make_motion<2>("polar", {p0, mirrored});
  ASSERT_FALSE(polar.ok());
  EXPECT_EQ(polar.failure().reason, Reason::kNoRealSolution);
  // A half turn about the world origin has the eigenvalue -1 twice: no real log F1.
  const auto alexa = make_motion<2>("alexa", {p0, Vertices<2>(-p0)});
  ASSERT_FALSE(alexa.ok());
  EXPECT_EQ(alexa.failure().reason, Reason::kNoRealSolution);
  EXPECT_NE(alexa.failure().message.find("world frame F1"), std::string::npos);
  const auto unknown = make_motion<2>("slerp", {p0, p0});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.failure().reason, Reason::kInvalidInput);
  const auto too_few = make_motion<2>("polyuam", {p0, p0, p0});
  ASSERT_FALSE(too_few.ok());
  EXPECT_NE(too_few.failure().message.find("at least 4"), std::string::npos);
  // The polyUAM names the triple whose UAM does not exist (c = -I: the branch point).
  const Vertices<2> turned = -p0;
  const auto blocked = make_motion<2>("polyuam", {p0, turned, p0, turned});
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.failure().message.find("P0, P1, P2"), std::string::npos);
}

}  // namespace
}  // namespace uam
