// The measures (analysis/measures.hpp) on motions whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/measures.hpp"
#include "comparison/catalog.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// A motion given by a formula, to test the measures on known curves (no analytic derivatives:
// exercises the finite differences).
class FormulaMotion final : public AnyMotion<2> {
 public:
  explicit FormulaMotion(std::function<Hom<2>(double)> f) : f_(std::move(f)) {}
  std::string name() const override { return "formula"; }
  Hom<2> piece_pose(int, double t) const override { return f_(t); }

 private:
  std::function<Hom<2>(double)> f_;
};

Hom<2> translation(double x, double y) {
  Hom<2> h = Hom<2>::Identity();
  h(0, 2) = x;
  h(1, 2) = y;
  return h;
}

const Vertices<2> kUnit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();

TEST(Measures, SamHasZeroUnsteadinessAndConstantLocalAcceleration) {
  sampling::ConfigurationSampler<2> s(testing::test_seed() + 3);
  for (int i = 0; i < 20; ++i) {
    const auto c = s.sample(sampling::Regime::kGeneric);
    const auto m = make_motion<2>("sam", {c.p0, c.p1});
    if (!m) continue;
    const auto& cf = dynamic_cast<const NamedClosedForm<2>&>(**m);
    const double l2 = std::max(1.0, cf.motion().local_velocity().squaredNorm());
    const MotionMeasures analytic = measure_motion<2>(**m);
    EXPECT_TRUE(analytic.analytic);
    EXPECT_LT(analytic.unsteadiness_max, 1e-12 * l2);
    EXPECT_LT(analytic.accel_deviation_max, 1e-12 * l2);
    // The same through finite differences: O(h^4) and rounding, far below any real motion's.
    const MotionMeasures numeric = measure_motion<2>(**m, 50, false);
    EXPECT_FALSE(numeric.analytic);
    EXPECT_LT(numeric.unsteadiness_max, 1e-6 * l2);
    EXPECT_LT(numeric.accel_deviation_max, 1e-6 * l2);
  }
}

TEST(Measures, UamHasConstantLocalAccelerationButIsUnsteady) {
  sampling::ConfigurationSampler<3> s(testing::test_seed() + 5);
  for (int i = 0; i < 20; ++i) {
    const auto c = s.sample(sampling::Regime::kGeneric);
    const auto m = make_motion<3>("uam-mid", {c.p0, c.pm, c.p1});
    if (!m) continue;
    const auto& cf = dynamic_cast<const NamedClosedForm<3>&>(**m);
    const double k = std::max(1.0, cf.motion().local_acceleration().norm());
    const MotionMeasures analytic = measure_motion<3>(**m);
    EXPECT_LT(analytic.accel_deviation_max, 1e-11 * k);
    EXPECT_NEAR(analytic.accel_mean_norm, cf.motion().local_acceleration().norm(), 1e-11 * k);
    EXPECT_GT(analytic.unsteadiness_integral, 1e-3);  // a generic UAM is no SAM
    const MotionMeasures numeric = measure_motion<3>(**m, 50, false);
    EXPECT_LT(numeric.accel_deviation_max, 1e-6 * k);
  }
}

// lerp from the unit triangle to twice its size: A(t) = (1 + t) I on the linear part, so
// W = I / (1 + t), W' = -I / (1 + t)^2 and |W'|_F = sqrt(2) / (1 + t)^2, whose integral over
// [0, 1] is sqrt(2) / 2; A'' = 0, so the local acceleration is constantly 0.
TEST(Measures, LerpOfAScalingHasTheKnownUnsteadiness) {
  const auto m = make_motion<2>("lerp", {kUnit, Vertices<2>(2.0 * kUnit)});
  ASSERT_TRUE(m.ok());
  const MotionMeasures r = measure_motion<2>(**m, 400);
  EXPECT_NEAR(r.unsteadiness_integral, std::sqrt(2.0) / 2.0, 1e-5);
  const double first_sample = 0.5 / 400;
  EXPECT_NEAR(r.unsteadiness_max, std::sqrt(2.0) / std::pow(1 + first_sample, 2), 1e-12);
  EXPECT_LT(r.accel_deviation_max, 1e-15);
  // A similarity but not rigid: M = (1 + t) I.
  EXPECT_LT(r.similarity_deviation, 1e-14);
  EXPECT_NEAR(r.rigidity_deviation, std::sqrt(2.0) * (std::pow(2 - first_sample, 2) - 1), 1e-9);
  // The vertex at the origin does not move; the vertex (1, 0) moves to (2, 0).
  EXPECT_EQ(r.vertices[0].arc_length, 0.0);
  EXPECT_NEAR(r.vertices[1].arc_length, 1.0, 1e-12);
  EXPECT_NEAR(r.vertices[1].peak_speed, 1.0, 1e-12);
}

// A translation along a circle of radius r: every vertex has speed 2 pi r, curvature 1 / r and
// arc length 2 pi r; the motion is rigid.
TEST(Measures, CircularTranslationHasItsCurvatureAndLength) {
  const double r = 0.7, two_pi = 2 * std::numbers::pi;
  const FormulaMotion m(
      [&](double t) { return translation(r * std::cos(two_pi * t), r * std::sin(two_pi * t)); });
  const MotionMeasures out = measure_motion<2>(m, 200);
  for (const auto& v : out.vertices) {
    EXPECT_NEAR(v.arc_length, two_pi * r, 1e-7);
    EXPECT_NEAR(v.peak_speed, two_pi * r, 1e-7);
    EXPECT_NEAR(v.min_curvature, 1 / r, 1e-6);
    EXPECT_NEAR(v.max_curvature, 1 / r, 1e-6);
    EXPECT_EQ(v.cusps, 0);
  }
  EXPECT_LT(out.rigidity_deviation, 1e-14);
  EXPECT_EQ(out.volume_sign_changes, 0);
}

// x = (t - 1/2)^2, y = (t - 1/2)^3: the velocity (2u, 3u^2) passes through zero at t = 1/2
// and reverses: one cusp per vertex there.
TEST(Measures, FindsTheCuspWhereTheSpeedPassesThroughZero) {
  const FormulaMotion m([](double t) {
    const double u = t - 0.5;
    return translation(u * u, u * u * u);
  });
  const MotionMeasures out = measure_motion<2>(m, 201);
  for (const auto& v : out.vertices) {
    ASSERT_EQ(v.cusps, 1);
    EXPECT_NEAR(v.cusp_times[0], 0.5, 1e-2);
  }
  // The same motion shifted in time has no zero of the speed inside [0, 1]: no cusp.
  const FormulaMotion smooth([](double t) { return translation((t + 1) * (t + 1), t); });
  for (const auto& v : measure_motion<2>(smooth).vertices) EXPECT_EQ(v.cusps, 0);
}

// Linear part diag(1, 1 - 2t): the area passes through zero once (a flip) at t = 1/2.
TEST(Measures, CountsTheFlipsOfTheSignedArea) {
  const FormulaMotion m([](double t) {
    Hom<2> h = Hom<2>::Identity();
    h(1, 1) = 1 - 2 * t;
    return h;
  });
  const MotionMeasures out = measure_motion<2>(m, 100);
  EXPECT_EQ(out.volume_sign_changes, 1);
  EXPECT_NEAR(out.max_signed_volume, 0.5 * (1 - 2 * 0.005), 1e-12);
  EXPECT_NEAR(out.min_signed_volume, -0.5 * (1 - 2 * 0.005), 1e-12);
}

}  // namespace
}  // namespace uam
