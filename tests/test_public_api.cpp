// The public API alone: this file includes <uam/uam.hpp> and nothing of the solver's internals,
// and its executable links uam::uam and GoogleTest only.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <tuple>
#include <uam/uam.hpp>
#include <vector>

namespace {

using uam::Homogeneous;
using uam::Method;
using uam::Vertices;

// A tetrahedron in general position, seeded: vertices uniform in [-1, 1]^3 away from flat.
Vertices<3> random_tetrahedron(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    Vertices<3> p;
    for (int i = 0; i < p.size(); ++i) p(i) = u(rng);
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = p.col(k + 1) - p.col(0);
    if (std::abs(e.determinant()) > 0.05) return p;
  }
}

// The affine map x -> a x + b applied to every vertex.
Vertices<3> mapped(const Eigen::Matrix3d& a, const Eigen::Vector3d& b, const Vertices<3>& p) {
  return (a * p).colwise() + b;
}

// A small proper map near the identity, so that every method's motion exists.
Eigen::Matrix3d near_identity(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> u(-size, size);
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 9; ++i) a(i) += u(rng);
  return a;
}

TEST(PublicApi, MethodNamesRoundTrip) {
  for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
    ASSERT_TRUE(uam::parse_method(uam::method_name(m)).has_value());
    EXPECT_EQ(*uam::parse_method(uam::method_name(m)), m);
  }
  EXPECT_FALSE(uam::parse_method("uam").has_value());
  EXPECT_EQ(uam::pose_count(Method::kUamMid), 3);
  EXPECT_EQ(uam::pose_count(Method::kSam), 2);
}

// Every method meets its poses, and A'' = A K holds by central differences of frame(t).
TEST(PublicApi, MotionsMeetTheirPosesAndHaveConstantLocalAcceleration) {
  std::mt19937_64 rng(20261216);
  for (int trial = 0; trial < 50; ++trial) {
    const Vertices<3> p0 = random_tetrahedron(rng);
    const Eigen::Vector3d shift = Eigen::Vector3d::Random();
    const Vertices<3> p1 = mapped(near_identity(rng, 0.4), shift, p0);
    const Vertices<3> pm = mapped(near_identity(rng, 0.2), 0.5 * shift, p0);
    for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
      const std::vector<Vertices<3>> poses =
          m == Method::kUamMid ? std::vector<Vertices<3>>{p0, pm, p1} : std::vector{p0, p1};
      const auto motion = uam::solve<3>(m, poses);
      ASSERT_TRUE(motion.ok()) << uam::method_name(m) << " #" << trial << ": "
                               << motion.failure().message;
      EXPECT_EQ(motion->method(), m);
      EXPECT_LT((motion->vertices(0.0) - p0).norm(), 1e-12);
      EXPECT_LT((motion->vertices(1.0) - p1).norm(), 1e-12);
      if (m == Method::kUamMid) {
        EXPECT_LT((motion->vertices(0.5) - pm).norm(), 1e-12);
      }

      const Homogeneous<3> k = motion->local_acceleration();
      const double k_size = k.norm(), h = 1e-3;
      for (double t : {0.2, 0.7}) {
        const Homogeneous<3> a = motion->relative(t), v = motion->relative_velocity(t);
        // Central differences: truncation h^2/12 |A''''| = h^2/12 |A K^2| (h^2/6 |A' K| for
        // the first derivative), doubled; rounding eps |A| / h^2 is ~1e-10.
        const double second_bound = h * h / 6 * a.norm() * k_size * k_size + 1e-9;
        const double first_bound = h * h / 3 * v.norm() * k_size + 1e-10;
        const Homogeneous<3> second =
            (motion->relative(t + h) - 2.0 * a + motion->relative(t - h)) / (h * h);
        EXPECT_LT((second - a * k).norm(), second_bound);
        EXPECT_LT((motion->relative_acceleration(t) - a * k).norm(), 1e-12 * (1 + k_size));
        const Homogeneous<3> first = (motion->relative(t + h) - motion->relative(t - h)) / (2 * h);
        EXPECT_LT((first - v).norm(), first_bound);
        // One evaluation of all three agrees with the three separate ones to rounding.
        const uam::MotionState<3> state = motion->relative_state(t);
        EXPECT_LT((state.pose - a).norm(), 1e-13 * (1 + a.norm()));
        EXPECT_LT((state.velocity - v).norm(), 1e-13 * (1 + v.norm()));
        EXPECT_LT((state.acceleration - a * k).norm(), 1e-12 * (1 + k_size));
      }
      EXPECT_LT((motion->first_frame() * motion->relative(0.3) - motion->frame(0.3)).norm(), 1e-12);
      const Homogeneous<3> v0 = motion->relative_velocity(0.0);
      EXPECT_LT((v0 - motion->initial_velocity()).norm(), 1e-12);
    }
  }
}

TEST(PublicApi, UniformFramesSpanTheInterval) {
  Vertices<2> p0, p1;
  p0 << 0, 1, 0, 0, 0, 1;
  p1 << 1, 1, 0, 0, 1, 0;  // a quarter turn about (0.5, 0.5)
  const auto sam = uam::solve_sam<2>(p0, p1);
  ASSERT_TRUE(sam.ok()) << sam.failure().message;
  const auto frames = sam->uniform_frames(5);
  ASSERT_EQ(frames.size(), 5u);
  EXPECT_EQ(frames.front(), sam->frame(0.0));
  EXPECT_EQ(frames.back(), sam->frame(1.0));
  EXPECT_LT((frames[2] - sam->frame(0.5)).norm(), 1e-15);
  const auto vertices = sam->uniform_vertices(3, -1.0, 2.0);
  ASSERT_EQ(vertices.size(), 3u);
  EXPECT_LT((vertices[1] - sam->vertices(0.5)).norm(), 1e-15);
  EXPECT_TRUE(sam->uniform_frames(1).empty());
  // A rigid quarter turn: the SAM is the rotation by pi/4 at t = 1/2 about the same centre.
  const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  Eigen::Vector2d centre(0.5, 0.5), x(0.0, 0.0);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  EXPECT_LT((sam->vertices(0.5).col(0) - (centre + r * (x - centre))).norm(), 1e-14);
}

// uniform_frames by its recurrences against frame(t_i) one by one, for every method on
// tetrahedra in general position, over [0, 1] and past it: within the documented 1e-12 of the
// poses' scale, with the ends exact.
TEST(PublicApi, UniformFramesAgreeWithFrameAtEachTime) {
  std::mt19937_64 rng(20261224);
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const Vertices<3> p0 = random_tetrahedron(rng);
    const Eigen::Vector3d shift = Eigen::Vector3d::Random();
    const Vertices<3> p1 = mapped(near_identity(rng, 0.4), shift, p0);
    const Vertices<3> pm = mapped(near_identity(rng, 0.2), 0.5 * shift, p0);
    const double scale = std::max({p0.cwiseAbs().maxCoeff(), p1.cwiseAbs().maxCoeff(), 1.0});
    for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
      const std::vector<Vertices<3>> poses =
          m == Method::kUamMid ? std::vector<Vertices<3>>{p0, pm, p1} : std::vector{p0, p1};
      const auto motion = uam::solve<3>(m, poses);
      ASSERT_TRUE(motion.ok()) << motion.failure().message;
      for (const auto& [n, t0, t1] : {std::tuple{2000, 0.0, 1.0}, std::tuple{777, -0.5, 1.5}}) {
        const auto frames = motion->uniform_frames(n, t0, t1);
        ASSERT_EQ(frames.size(), static_cast<std::size_t>(n));
        EXPECT_EQ(frames.front(), motion->frame(t0));
        EXPECT_EQ(frames.back(), motion->frame(t1));
        for (int i = 0; i < n; ++i) {
          const double t = t0 + (t1 - t0) * i / (n - 1);
          const double error = (frames[i] - motion->frame(t)).cwiseAbs().maxCoeff() / scale;
          worst = std::max(worst, error);
          ASSERT_LT(error, 1e-12) << uam::method_name(m) << " #" << trial << " frame " << i;
        }
        const auto vertices = motion->uniform_vertices(n, t0, t1);
        ASSERT_EQ(vertices.size(), frames.size());
        EXPECT_LT((vertices[n / 3] - motion->vertices(t0 + (t1 - t0) * (n / 3) / (n - 1)))
                      .cwiseAbs()
                      .maxCoeff(),
                  2e-12 * scale);
      }
    }
  }
  std::cout << "[uniform frames] worst error " << worst << " of the scale\n";
}

// The same on motions that shrink or grow by up to 1e6, evenly and along one direction, at
// few and many frames: the recurrences' runs are shortened with the motion's growth (a UAM's
// decaying mode against its growing one), so the bound holds there too.
TEST(PublicApi, UniformFramesKeepTheirBoundOnFastShrinkingAndGrowingMotions) {
  std::mt19937_64 rng(20261225);
  double worst = 0.0;
  for (double size : {1e-6, 1e-3, 1e3, 1e6})
    for (bool along_one_direction : {false, true}) {
      const Vertices<3> p0 = random_tetrahedron(rng);
      Eigen::Matrix3d map = near_identity(rng, 0.3);
      Eigen::Matrix3d half = near_identity(rng, 0.15);
      if (along_one_direction) {
        map = map * Eigen::Vector3d(1.0, size, std::sqrt(size)).asDiagonal();
        half = half * Eigen::Vector3d(1.0, std::sqrt(size), std::pow(size, 0.25)).asDiagonal();
      } else {
        map *= size;
        half *= std::sqrt(size);
      }
      const Eigen::Vector3d shift = Eigen::Vector3d::Random();
      const Vertices<3> p1 = mapped(map, shift, p0), pm = mapped(half, 0.5 * shift, p0);
      const double scale = std::max({p0.cwiseAbs().maxCoeff(), p1.cwiseAbs().maxCoeff(), 1.0});
      for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
        const std::vector<Vertices<3>> poses =
            m == Method::kUamMid ? std::vector<Vertices<3>>{p0, pm, p1} : std::vector{p0, p1};
        const auto motion = uam::solve<3>(m, poses);
        if (!motion.ok()) continue;  // a reflection or a branch cut: not this test's business
        for (int n : {10, 65, 100, 300, 1000}) {
          const auto frames = motion->uniform_frames(n);
          for (int i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / (n - 1);
            // Beside the 1e-12 of the scale, what a frame changes by with t's last bit: with a
            // non-normal K (|K|_F = 5e5 in one growing uam-mid here) F' makes that count.
            const Homogeneous<3> velocity = motion->first_frame() * motion->relative_velocity(t);
            const double t_rounding = 4 * 0x1p-52 * velocity.cwiseAbs().maxCoeff() / scale;
            const double error = (frames[i] - motion->frame(t)).cwiseAbs().maxCoeff() / scale;
            worst = std::max(worst, error - t_rounding);
            ASSERT_LT(error, 1e-12 + t_rounding)
                << uam::method_name(m) << " size " << size
                << (along_one_direction ? " along one direction" : "") << " n = " << n << " frame "
                << i;
          }
        }
      }
    }
  std::cout << "[uniform frames, fast growth] worst error " << worst << " of the scale\n";
}

TEST(PublicApi, FailuresSayWhy) {
  Vertices<2> p0, flat, half_turn;
  p0 << 0, 1, 0, 0, 0, 1;
  flat << 0, 1, 2, 0, 1, 2;
  half_turn = -p0;
  const auto degenerate = uam::solve_sam<2>(p0, flat);
  ASSERT_FALSE(degenerate.ok());
  EXPECT_EQ(degenerate.failure().reason, uam::Reason::kDegeneratePose);
  // G1 = -I has the eigenvalue -1 twice: on the SAM's cut (-inf, 0] and at uam-rest's branch
  // point.
  const auto sam = uam::solve_sam<2>(p0, half_turn);
  ASSERT_FALSE(sam.ok());
  EXPECT_EQ(sam.failure().reason, uam::Reason::kNoRealSolution);
  EXPECT_FALSE(sam.failure().message.empty());
  ASSERT_TRUE(uam::classify<2>(Method::kSam, {p0, half_turn}).has_value());
  EXPECT_FALSE(uam::classify<2>(Method::kSam, {p0, 2.0 * p0}).has_value());
  const auto wrong_count = uam::solve<2>(Method::kUamMid, {p0, p0});
  ASSERT_FALSE(wrong_count.ok());
  EXPECT_EQ(wrong_count.failure().reason, uam::Reason::kInvalidInput);
  Vertices<2> nan = p0;
  nan(0, 1) = std::nan("");
  EXPECT_EQ(uam::solve_uam_rest<2>(p0, nan).failure().reason, uam::Reason::kInvalidInput);
}

// The checked entry points apply the range check. G1 = diag(1e308, 1e300): its log (SAM) is in
// range, and the SAM is returned with finite vertices; the UAMs' evaluation overflows, and they
// are declined as invalid input rather than returned with infinite vertices.
TEST(PublicApi, EveryEntryPointChecksRange) {
  Vertices<2> p0, p1;
  p0 << 0, 1, 0, 0, 0, 1;
  p1 = 1e300 * p0;
  p1.row(0) *= 1e8;
  const auto sam = uam::solve_sam<2>(p0, p1);
  ASSERT_TRUE(sam.ok()) << sam.failure().message;
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) EXPECT_TRUE(sam->vertices(t).allFinite()) << t;
  for (const auto& r :
       {uam::solve_uam_rest<2>(p0, p1), uam::solve_uam_mid<2>(p0, 1e150 * p0, p1)}) {
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.failure().reason, uam::Reason::kInvalidInput) << r.failure().message;
  }
}

}  // namespace
