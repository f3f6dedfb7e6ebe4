// Existence and failure reasons: branch cuts, the half turn at the branch point, docs/math.md's
// counterexample, degenerate and non-finite poses; and existence against an independent
// eigenvalue test (Eigen's EigenSolver) on random configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/iterative_eigenvalues.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

using sampling::affine;
using sampling::moved;

const Vertices<2> kTriangle = (Vertices<2>() << 0.0, 1.0, 0.2, 0.0, 0.1, 0.9).finished();
const Vertices<3> kTetrahedron =
    (Vertices<3>() << 0, 1, 0, 0.1, 0, 0, 1, 0.2, 0, 0, 0, 1).finished();

Vertices<2> linear_image(const Eigen::Matrix2d& m) {
  return moved<2>(kTriangle, affine<2>(m, Eigen::Vector2d(0.3, -0.2)));
}

// docs/math.md: eigenvalues -2 and -0.5 (a half turn with an anisotropic stretch) admit no real
// K with cosh(sqrt K) = G1, contrary to the thesis's remark that case 1 always exists.
TEST(Existence, CounterexampleHasNoUamFromRest) {
  const Vertices<2> p1 = linear_image(Eigen::Vector2d(-2.0, -0.5).asDiagonal());
  const auto rest = unchecked_uam_rest<2>(kTriangle, p1);
  ASSERT_FALSE(rest.ok());
  EXPECT_EQ(rest.failure().reason, Reason::kNoRealSolution);
  EXPECT_NE(rest.failure().message.find("-2"), std::string::npos) << rest.failure().message;
  EXPECT_NE(rest.failure().message.find("(-inf, -1]"), std::string::npos);
  const auto sam = unchecked_sam<2>(kTriangle, p1);
  ASSERT_FALSE(sam.ok());
  EXPECT_EQ(sam.failure().reason, Reason::kNoRealSolution);
  EXPECT_NE(sam.failure().message.find("(-inf, 0]"), std::string::npos);
}

// Eigenvalues in (-1, 0): no SAM, but a UAM from rest (arccosh^2 is analytic there).
TEST(Existence, NegativeEigenvaluesAboveMinusOneAdmitUamFromRestOnly) {
  const Vertices<2> p1 = linear_image(Eigen::Vector2d(-0.5, -0.25).asDiagonal());
  EXPECT_FALSE(unchecked_sam<2>(kTriangle, p1).ok());
  const auto rest = unchecked_uam_rest<2>(kTriangle, p1);
  ASSERT_TRUE(rest.ok()) << rest.failure().message;
  EXPECT_LT((rest->vertices(1.0) - p1).cwiseAbs().maxCoeff(), 1e-14);
}

// An exact half turn: the eigenvalue -1 is at the branch point of arccosh^2 and on the cut of
// log; reported, not resolved silently.
TEST(Existence, ExactHalfTurnIsReportedAtTheBranchPoint) {
  const Vertices<2> p1 = linear_image(-Eigen::Matrix2d::Identity());
  // In the standard frame G1 = -I exactly; elsewhere rounding leaves -1 +- 1e-16 i, within
  // rounding of the cut: both are reported.
  const Vertices<2> unit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();
  const Vertices<2> unit_turned = (Vertices<2>() << 1, 0, 1, 1, 1, 0).finished();
  for (const auto& [a, b] : {std::pair{unit, unit_turned}, std::pair{kTriangle, p1}}) {
    const auto r = unchecked_uam_rest<2>(a, b);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.failure().reason, Reason::kNoRealSolution);
  }
  const auto rest = unchecked_uam_rest<2>(kTriangle, p1);
  ASSERT_FALSE(rest.ok());
  EXPECT_EQ(rest.failure().reason, Reason::kNoRealSolution);
  EXPECT_NE(rest.failure().message.find("branch point"), std::string::npos)
      << rest.failure().message;
  EXPECT_NE(rest.failure().message.find("half turn"), std::string::npos);
  EXPECT_FALSE(unchecked_sam<2>(kTriangle, p1).ok());
  // Through a quarter turn the UAM exists: c has eigenvalues 0 (docs/math.md doubling formula).
  const Vertices<2> pm = linear_image(Eigen::Rotation2Dd(std::numbers::pi / 2).toRotationMatrix());
  const auto mid = unchecked_uam_mid<2>(kTriangle, pm, p1);
  ASSERT_TRUE(mid.ok()) << mid.failure().message;
  EXPECT_LT((mid->vertices(1.0) - p1).cwiseAbs().maxCoeff(), 1e-14);
}

// uam-mid fails exactly when c = Fm^-1 (F0 + F1) / 2 has a real eigenvalue <= -1.
TEST(Existence, UamMidFailsOnTheCutOfC) {
  // G1 = I, Gm = -I/2 ... c = Gm^-1 (I + G1) / 2 = -2 I: on the cut.
  const Vertices<2> pm = linear_image(-0.5 * Eigen::Matrix2d::Identity());
  const auto mid = unchecked_uam_mid<2>(kTriangle, pm, linear_image(Eigen::Matrix2d::Identity()));
  ASSERT_FALSE(mid.ok());
  EXPECT_EQ(mid.failure().reason, Reason::kNoRealSolution);
  EXPECT_NE(mid.failure().message.find("c = "), std::string::npos) << mid.failure().message;
}

TEST(Existence, DegeneratePosesAreReported) {
  const Vertices<2> collinear = (Vertices<2>() << 0, 1, 2, 0, 1, 2).finished();
  const Vertices<2> coincident = (Vertices<2>() << 0, 0, 1, 0, 0, 1).finished();
  const Vertices<3> coplanar = (Vertices<3>() << 0, 1, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0).finished();
  for (const auto& bad : {collinear, coincident}) {
    for (Method m : {Method::kSam, Method::kUamRest}) {
      const auto r = solve_closed_form<2>(m, {kTriangle, bad});
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.failure().reason, Reason::kDegeneratePose);
      EXPECT_NE(r.failure().message.find("pose 1"), std::string::npos) << r.failure().message;
    }
    const auto mid = unchecked_uam_mid<2>(kTriangle, bad, kTriangle);
    ASSERT_FALSE(mid.ok());
    EXPECT_EQ(mid.failure().reason, Reason::kDegeneratePose);
  }
  const auto r3 = unchecked_sam<3>(coplanar, kTetrahedron);
  ASSERT_FALSE(r3.ok());
  EXPECT_EQ(r3.failure().reason, Reason::kDegeneratePose);
  EXPECT_NE(r3.failure().message.find("coplanar"), std::string::npos);
}

// The degeneracy test is scale-free: the same shape is accepted at size 1e-150 and 1e150.
TEST(Existence, DegeneracyIsJudgedIndependentlyOfSize) {
  for (double s : {1e-150, 1e-6, 1e6, 1e150}) {
    const auto r =
        unchecked_uam_mid<3>(s * kTetrahedron, s * (1.1 * kTetrahedron), s * (1.3 * kTetrahedron));
    ASSERT_TRUE(r.ok()) << s << ": " << r.failure().message;
    EXPECT_TRUE(r->vertices(0.5).allFinite());
  }
}

TEST(Existence, NonFiniteCoordinatesAreInvalidInput) {
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Vertices<2> p = kTriangle;
    p(1, 2) = bad;
    const auto r = unchecked_sam<2>(kTriangle, p);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.failure().reason, Reason::kInvalidInput);
  }
}

// Existence agrees with docs/math.md's criteria evaluated by an independent eigen-solver.
template <int D>
void check_existence_against_eigen_solver(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int exists[3] = {0, 0, 0}, total = 0;
  for (int i = 0; i < 3000; ++i) {
    // Wide random motions so that every criterion fails sometimes.
    const Vertices<D> p0 = sampler.random_pose();
    Lin<D> l1, lm;
    for (int k = 0; k < D * D; ++k) l1(k) = 1.5 * sampler.normal(), lm(k) = 1.5 * sampler.normal();
    const Eigen::Matrix<double, D, 1> zero = Eigen::Matrix<double, D, 1>::Zero();
    const Vertices<D> p1 = moved<D>(p0, affine<D>(l1, zero)),
                      pm = moved<D>(p0, affine<D>(lm, zero));
    const Lin<D> c = 0.5 * lm.inverse() * (Lin<D>::Identity() + l1);
    // Distance of the spectrum to the cut (-inf, cut] and whether an eigenvalue lies on it.
    auto on_cut = [](const Lin<D>& x, double cut, bool* near) {
      const auto eigenvalues = iterative_eigenvalues<D>(x);
      bool hit = false;
      for (int k = 0; k < D; ++k) {
        const cplx z = eigenvalues(k);
        // Within 1e-6 of the cut's boundary either answer is right (golden/README.md's
        // near_boundary): a complex pair close to the cut, a real eigenvalue close to its end.
        const double distance = z.imag() == 0.0  ? std::abs(z.real() - cut)
                                : z.real() > cut ? std::abs(z - cut)
                                                 : std::abs(z.imag());
        if (distance < 1e-6) *near = true;
        if (z.imag() == 0.0 && z.real() <= cut) hit = true;
      }
      return hit;
    };
    bool near = false;
    const bool sam_cut = on_cut(l1, 0.0, &near), rest_cut = on_cut(l1, -1.0, &near),
               mid_cut = on_cut(c, -1.0, &near);
    if (near) continue;
    ++total;
    const bool sam = unchecked_sam<D>(p0, p1).ok(), rest = unchecked_uam_rest<D>(p0, p1).ok(),
               mid = unchecked_uam_mid<D>(p0, pm, p1).ok();
    ASSERT_EQ(sam, !sam_cut) << "sam, sample " << i;
    ASSERT_EQ(rest, !rest_cut) << "uam-rest, sample " << i;
    ASSERT_EQ(mid, !mid_cut) << "uam-mid, sample " << i;
    exists[0] += sam, exists[1] += rest, exists[2] += mid;
  }
  // Both outcomes occur for every method.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(exists[k], total / 10) << k;
    EXPECT_LT(exists[k], total) << k;
  }
}

TEST(Existence, AgreesWithAnIndependentEigenSolver2D) {
  check_existence_against_eigen_solver<2>(testing::test_seed() + 11);
}
TEST(Existence, AgreesWithAnIndependentEigenSolver3D) {
  check_existence_against_eigen_solver<3>(testing::test_seed() + 12);
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// Found by the solver_doubles fuzzer: a tetrahedron of size 1e-312 (subnormal) against unit
// poses has a relative motion beyond double range; reported, not returned as Inf.
TEST(Existence, PosesTooDifferentInSizeAreReported) {
  const Vertices<3> unit = (Vertices<3>() << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1).finished();
  const Vertices<3> tiny = 1.35675105885e-312 * unit;
  for (Method m : {Method::kSam, Method::kUamRest}) {
    const auto r = solve_closed_form<3>(m, {tiny, unit});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.failure().reason, Reason::kInvalidInput);
    EXPECT_NE(r.failure().message.find("overflows"), std::string::npos) << r.failure().message;
  }
  const auto mid = unchecked_uam_mid<3>(tiny, unit, unit);
  ASSERT_FALSE(mid.ok());
  EXPECT_EQ(mid.failure().reason, Reason::kInvalidInput);
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// classify() (existence without building the motion, used by the batch benchmark) gives the
// same answer and reason as solve() on every sampled regime.
template <int D>
void classify_matches_solve(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  int compared = 0;
  for (sampling::Regime r : sampling::all_regimes())
    for (int i = 0; i < 60; ++i) {
      const auto c = sampler.sample(r);
      for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
        std::vector<Vertices<D>> poses = {c.p0, c.p1};
        if (m == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
        const auto motion = solve_closed_form<D>(m, poses);
        const auto verdict = classify<D>(m, poses);
        ++compared;
        ASSERT_EQ(motion.ok(), !verdict.has_value())
            << sampling::regime_name(r) << " #" << i << " " << method_name(m);
        if (verdict) {
          EXPECT_EQ(verdict->reason, motion.failure().reason);
          EXPECT_EQ(verdict->message, motion.failure().message);
        }
      }
    }
  EXPECT_GT(compared, 1000);
}

TEST(Existence, ClassifyAgreesWithSolve2D) { classify_matches_solve<2>(testing::test_seed() + 95); }
TEST(Existence, ClassifyAgreesWithSolve3D) { classify_matches_solve<3>(testing::test_seed() + 96); }

}  // namespace
}  // namespace uam
