// The mathematical contract of the closed-form motions, checked on thousands of reproducible
// random configurations in every eigen-regime (tests/sampling.hpp), in 2D and 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "solver/solve.hpp"
#include "testing/quad_series.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

using sampling::all_regimes;
using sampling::Regime;
using sampling::regime_name;

// Samples per (regime, dimension, method) and property.
constexpr int kSamples = 200;

// Boundary poses and the quadruple-precision reference, relative to the configuration's scale.
// A double-precision method can be held to a small multiple of eps times the condition number;
// the sampled regimes are well conditioned (kappa <= ~10) except near a half turn, where the
// sensitivity of log / arccosh^2 at the eigenvalue -1 grows like 1 / (pi - angle) <= 1e7.
constexpr double kTolerance = 1e-13;
constexpr double kNearHalfTurnTolerance = 1e-13 * 1e7;

double tolerance(Regime r) {
  return r == Regime::kNearHalfTurn ? kNearHalfTurnTolerance : kTolerance;
}

template <int D>
std::vector<Vertices<D>> poses_for(const sampling::Configuration<D>& c, Method m) {
  if (m == Method::kUamMid) return {c.p0, c.pm, c.p1};
  return {c.p0, c.p1};
}

template <int D>
std::vector<double> pose_times(Method m) {
  return m == Method::kUamMid ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.0, 1.0};
}

const Method kMethods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};

template <int D>
class MotionProperties : public ::testing::Test {
 protected:
  sampling::ConfigurationSampler<D> sampler{testing::test_seed() + D};
};

using Dimensions = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
template <class T>
class MotionPropertiesD : public MotionProperties<T::value> {};
TYPED_TEST_SUITE(MotionPropertiesD, Dimensions);

// I at 0, Gm at 1/2, G1 at 1, and finite frames everywhere they are asked for.
TYPED_TEST(MotionPropertiesD, ReproducesTheGivenPoses) {
  constexpr int D = TypeParam::value;
  for (Regime r : all_regimes())
    for (Method m : kMethods) {
      int solved = 0;
      for (int i = 0; i < kSamples; ++i) {
        const auto c = this->sampler.sample(r);
        const auto poses = poses_for<D>(c, m);
        const auto motion = solve_closed_form<D>(m, poses);
        if (!motion) {
          ASSERT_EQ(motion.failure().reason, Reason::kNoRealSolution) << motion.failure().message;
          continue;
        }
        ++solved;
        const double scale = sampling::scale_of<D>(poses);
        const auto times = pose_times<D>(m);
        for (std::size_t k = 0; k < times.size(); ++k) {
          const double err = (motion->vertices(times[k]) - poses[k]).cwiseAbs().maxCoeff() / scale;
          ASSERT_LT(err, tolerance(r))
              << regime_name(r) << " " << method_name(m) << " sample " << i << " t=" << times[k];
        }
        for (double t : {-1.0, -0.25, 0.33, 0.77, 1.25, 2.0})
          ASSERT_TRUE(motion->vertices(t).allFinite()) << regime_name(r) << " t=" << t;
      }
      // Every regime but the sampled ones near a cut admits most motions.
      EXPECT_GT(solved, kSamples / 4) << regime_name(r) << " " << method_name(m);
    }
}

// A uam-mid motion rebuilt from its K, V, Gm and G1
// (ClosedFormMotion::accelerated_through_midpoint, on the eigenbasis where that applies, else by
// divided differences) is the solved one.
TYPED_TEST(MotionPropertiesD, MidpointMotionFromItsAccelerationIsTheSolvedOne) {
  constexpr int D = TypeParam::value;
  int on_basis = 0;
  double worst[2] = {0.0, 0.0};
  for (Regime r : all_regimes())
    for (int i = 0; i < kSamples / 4; ++i) {
      const auto c = this->sampler.sample(r);
      const auto poses = poses_for<D>(c, Method::kUamMid);
      const auto motion = solve_closed_form<D>(Method::kUamMid, poses);
      if (!motion || motion->uses_pencil()) continue;
      const Hom<D> f0 = motion->world_from_local0();
      const Hom<D> gm = f0.inverse() * motion->pose(0.5), g1 = f0.inverse() * motion->pose(1.0);
      const auto rebuilt = ClosedFormMotion<D>::accelerated_through_midpoint(
          f0, motion->local_acceleration(), motion->initial_velocity(), gm, g1,
          EvaluationPath::kEigenbasisWhereConditioned);
      on_basis += rebuilt.uses_eigenbasis();
      const double scale = sampling::scale_of<D>(poses);
      for (double t : {0.0, 0.2, 0.5, 0.7, 1.0}) {
        const double err =
            (rebuilt.vertices(t) - motion->vertices(t)).cwiseAbs().maxCoeff() / scale;
        worst[r == Regime::kNearHalfTurn] = std::max(worst[r == Regime::kNearHalfTurn], err);
        ASSERT_LT(err, tolerance(r)) << regime_name(r) << " sample " << i << " t=" << t;
        ASSERT_TRUE(rebuilt.state(t).velocity.allFinite()) << regime_name(r) << " t=" << t;
      }
    }
  EXPECT_GT(on_basis, 0);  // the eigenbasis path of this factory is exercised
  std::cout << "[rebuilt uam-mid] " << D << "D: worst " << worst[0] << " (near half turn "
            << worst[1] << "), " << on_basis << " on the eigenbasis\n";
}

// The closed-form evaluation against the power series of the same K and V in quad precision,
// and the quad-precision A(1) against G1: K and V are right, and so is their evaluation.
TYPED_TEST(MotionPropertiesD, AgreesWithQuadPrecisionSeries) {
  constexpr int D = TypeParam::value;
  for (Regime r : all_regimes())
    for (Method m : kMethods)
      for (int i = 0; i < kSamples / 4; ++i) {
        const auto c = this->sampler.sample(r);
        const auto poses = poses_for<D>(c, m);
        const auto motion = solve_closed_form<D>(m, poses);
        if (!motion) continue;
        const Hom<D> k = motion->local_acceleration(), v = motion->initial_velocity();
        for (double t : {-0.25, 0.3, 0.5, 1.0, 1.5}) {
          Hom<D> reference;
          double scale = 1.0;
          if (motion->is_steady()) {
            reference = testing::quad_exp<D + 1>(v, t);
          } else {
            const auto q = testing::quad_uam_pose<D + 1>(k, v, t);
            reference = q.pose;
            scale = q.intermediate_scale;  // C + V S may cancel: scale by the terms
          }
          const Hom<D> ours = motion->relative_pose(t);
          const double err = (ours - reference).cwiseAbs().maxCoeff() /
                             std::max({1.0, scale, reference.cwiseAbs().maxCoeff()});
          ASSERT_LT(err, tolerance(r)) << regime_name(r) << " " << method_name(m) << " t=" << t;
        }
      }
}

// A'' = A K (UAM) and A' = A L (SAM), i.e. constant local acceleration / velocity, at every t,
// with A' and A'' from central differences of A(t) itself. Each difference is held to twice its
// error bound: truncation h^2 |A'''| / 6 (first, A''' = A' K) or h^2 |A''''| / 12 (second,
// A'''' = A K^2), plus the evaluation error delta |A| of A amplified to delta |A| / h or
// 4 delta |A| / h^2; delta = kEvaluation, 100 times the worst seen against quad precision.
// h = 1e-5 and 1e-3 balance the two for |K| up to ~10.
constexpr double kEvaluation = 1e-14;
TYPED_TEST(MotionPropertiesD, LocalAccelerationIsConstantByFiniteDifferences) {
  constexpr int D = TypeParam::value;
  constexpr double h1 = 1e-5, h2 = 1e-3;
  for (Regime r : {Regime::kGeneric, Regime::kRotation, Regime::kShear, Regime::kRotationScaling,
                   Regime::kUniformScaling})
    for (Method m : kMethods)
      for (int i = 0; i < kSamples / 4; ++i) {
        const auto c = this->sampler.sample(r);
        const auto motion = solve_closed_form<D>(m, poses_for<D>(c, m));
        if (!motion) continue;
        const Hom<D> k = motion->local_acceleration();
        for (double t : {-0.5, 0.0, 0.4, 1.0, 1.3}) {
          auto pose = [&](double s) { return motion->relative_pose(s); };
          const Hom<D> a = pose(t);
          const Hom<D> fd_velocity = (pose(t + h1) - pose(t - h1)) / (2 * h1);
          const Hom<D> fd_acceleration = (pose(t + h2) - 2.0 * a + pose(t - h2)) / (h2 * h2);
          const MotionState<D> s = motion->relative_state(t);
          // Rounding is proportional to the largest intermediate, max(|A|, |C|, |V| |S|).
          const double size = motion->is_steady()
                                  ? a.norm()
                                  : std::max(a.norm(), 3.0 * testing::quad_uam_pose<D + 1>(
                                                                 k, motion->initial_velocity(), t)
                                                                 .intermediate_scale);
          const double bound1 =
              2.0 * (h1 * h1 / 6.0 * (s.velocity * k).norm() + kEvaluation * size / h1);
          const double bound2 =
              2.0 * (h2 * h2 / 12.0 * (a * k * k).norm() + 4.0 * kEvaluation * size / (h2 * h2));
          if (motion->is_steady()) {
            ASSERT_LT((fd_velocity - a * motion->local_velocity()).norm(), bound1)
                << regime_name(r) << " t=" << t;
          }
          ASSERT_LT((fd_acceleration - a * k).norm(), bound2)
              << regime_name(r) << " " << method_name(m) << " t=" << t;
          // The motion's own derivatives: A' against the difference, A^-1 A'' against K.
          ASSERT_LT((s.velocity - fd_velocity).norm(), bound1)
              << regime_name(r) << " " << method_name(m) << " t=" << t;
          ASSERT_LT((s.acceleration - a * k).norm() / (a.norm() * std::max(1.0, k.norm())),
                    kTolerance)
              << regime_name(r) << " " << method_name(m) << " t=" << t;
        }
      }
}

// uam-mid through (P1, Pm, P0) retraces uam-mid through (P0, Pm, P1) backwards; uam-rest does not.
TYPED_TEST(MotionPropertiesD, UamMidIsReversibleAndUamRestIsNot) {
  constexpr int D = TypeParam::value;
  int rest_differs = 0, rest_pairs = 0;
  for (Regime r : {Regime::kGeneric, Regime::kRotation, Regime::kShear, Regime::kRotationScaling})
    for (int i = 0; i < kSamples; ++i) {
      const auto c = this->sampler.sample(r);
      const auto forward = unchecked_uam_mid<D>(c.p0, c.pm, c.p1);
      const auto backward = unchecked_uam_mid<D>(c.p1, c.pm, c.p0);
      ASSERT_EQ(forward.ok(), backward.ok()) << regime_name(r);
      if (forward) {
        const double scale = sampling::scale_of<D>({c.p0, c.pm, c.p1});
        for (double t : {-0.3, 0.1, 0.25, 0.6, 0.9, 1.4}) {
          const double err =
              (forward->vertices(t) - backward->vertices(1.0 - t)).cwiseAbs().maxCoeff() / scale;
          ASSERT_LT(err, 10 * kTolerance) << regime_name(r) << " t=" << t;
        }
      }
      const auto rest = unchecked_uam_rest<D>(c.p0, c.p1);
      const auto rest_back = unchecked_uam_rest<D>(c.p1, c.p0);
      if (rest && rest_back && r != Regime::kRotation) {
        ++rest_pairs;
        const double scale = sampling::scale_of<D>({c.p0, c.p1});
        const double gap =
            (rest->vertices(0.5) - rest_back->vertices(0.5)).cwiseAbs().maxCoeff() / scale;
        rest_differs += gap > 1e-6;
      }
    }
  // A rigid turn starting at rest is symmetric in time; other motions almost never are.
  EXPECT_GT(rest_differs, rest_pairs * 9 / 10);
}

// The same configuration in another coordinate system gives the same vertex paths.
TYPED_TEST(MotionPropertiesD, IsAffineInvariant) {
  constexpr int D = TypeParam::value;
  for (Regime r : all_regimes())
    for (Method m : kMethods)
      for (int i = 0; i < kSamples / 4; ++i) {
        const auto c = this->sampler.sample(r);
        const Lin<D> x = this->sampler.perturbed_identity(0.5);
        if (x.jacobiSvd().singularValues().minCoeff() < 0.2) continue;  // keep it well conditioned
        Eigen::Matrix<double, D, 1> shift;
        for (int k = 0; k < D; ++k) shift(k) = this->sampler.normal();
        auto map = [&](const Vertices<D>& p) { return Vertices<D>((x * p).colwise() + shift); };
        const auto poses = poses_for<D>(c, m);
        std::vector<Vertices<D>> mapped;
        for (const auto& p : poses) mapped.push_back(map(p));
        const auto a = solve_closed_form<D>(m, poses);
        const auto b = solve_closed_form<D>(m, mapped);
        ASSERT_EQ(a.ok(), b.ok()) << regime_name(r) << " " << method_name(m);
        if (!a) continue;
        const double scale = sampling::scale_of<D>(mapped);
        for (double t : {-0.5, 0.2, 0.5, 0.8, 1.5}) {
          const double err = (map(a->vertices(t)) - b->vertices(t)).cwiseAbs().maxCoeff() / scale;
          ASSERT_LT(err, 10 * tolerance(r))
              << regime_name(r) << " " << method_name(m) << " t=" << t;
        }
      }
}

// uam-mid through the SAM's own midpoint is the SAM (docs/math.md; thesis fig. 3.7).
TYPED_TEST(MotionPropertiesD, UamMidThroughTheSamMidpointIsTheSam) {
  constexpr int D = TypeParam::value;
  for (Regime r : {Regime::kGeneric, Regime::kRotation, Regime::kShear, Regime::kUniformScaling,
                   Regime::kRotationScaling, Regime::kNearIdentity, Regime::kTranslation})
    for (int i = 0; i < kSamples / 2; ++i) {
      const auto c = this->sampler.sample(r);
      const auto sam = unchecked_sam<D>(c.p0, c.p1);
      if (!sam) continue;
      const Vertices<D> mid = sam->vertices(0.5);
      const auto uam = unchecked_uam_mid<D>(c.p0, mid, c.p1);
      ASSERT_TRUE(uam.ok()) << regime_name(r) << ": " << uam.failure().message;
      const double scale = sampling::scale_of<D>({c.p0, c.p1});
      for (double t : {-0.5, 0.1, 0.3, 0.7, 1.0, 1.5})
        ASSERT_LT((uam->vertices(t) - sam->vertices(t)).cwiseAbs().maxCoeff() / scale,
                  10 * kTolerance)
            << regime_name(r) << " t=" << t;
      // Its local acceleration is the SAM's L^2.
      ASSERT_LT((uam->local_acceleration() - sam->local_acceleration()).norm(),
                100 * kTolerance * std::max(1.0, sam->local_acceleration().norm()));
    }
}

}  // namespace
}  // namespace uam
