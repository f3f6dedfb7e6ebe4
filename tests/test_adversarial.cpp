// Hand-picked configurations at the boundaries between the solver's regimes: nearly defective
// matrices, eigenvalues close to the homogeneous 1, to each other across the clustering
// threshold, to the branch cut from both sides, huge shears and scalings, nearly degenerate
// poses. Each must reproduce its poses, stay finite, and decide existence as docs/math.md says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "solver/solve.hpp"
#include "solver/thresholds.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

using sampling::affine;

// The unit triangle: its frame is the identity, so G1 and Gm are exactly the given matrices.
const Vertices<2> kUnit = (Vertices<2>() << 0, 1, 0, 0, 0, 1).finished();

Vertices<2> pose_of(const Eigen::Matrix2d& linear, Eigen::Vector2d shift = {0.3, -0.2}) {
  return vertices_of<2>(affine<2>(linear, shift));
}

struct Case {
  const char* name;
  Eigen::Matrix2d g1, gm;
  bool exists[3];  // sam, uam-rest, uam-mid
  // Allowed boundary error relative to the configuration's scale: 1e-13 times the condition of
  // the function at the eigenvalues (1 / distance to the branch point where that is close).
  double tolerance;
};

Eigen::Matrix2d m2(double a, double b, double c, double d) {
  return (Eigen::Matrix2d() << a, b, c, d).finished();
}

std::vector<Case> cases() {
  const double pi = std::numbers::pi;
  std::vector<Case> cs;
  // Nearly defective: eigenvalues 1 +- sqrt(delta), real or complex, confluent with the
  // homogeneous 1 as delta -> 0.
  for (double delta : {0.0, 1e-300, 1e-30, 1e-16, -1e-16, 1e-12, -1e-12, 1e-8, -1e-8, 1e-4, -1e-4})
    cs.push_back(
        {"near-jordan", m2(1, 1, delta, 1), m2(1, 0.5, delta / 4, 1), {true, true, true}, 1e-13});
  // A Jordan block away from 1, and one with a huge shear.
  cs.push_back({"jordan-at-2", m2(2, 1, 0, 2), m2(1.4, 0.3, 0, 1.4), {true, true, true}, 1e-13});
  cs.push_back({"shear-1e6", m2(1, 1e6, 0, 1), m2(1, 5e5, 0, 1), {true, true, true}, 1e-13});
  // Tiny turns: all eigenvalues within 1e-15 .. 1e-5 of the homogeneous 1.
  for (double a : {1e-15, 1e-10, 1e-5})
    cs.push_back(
        {"tiny-turn", plane_rotation(a), plane_rotation(a / 2), {true, true, true}, 1e-13});
  // Two eigenvalues around the clustering distance kClusterFraction * radius of each other.
  for (double gap : {0.7, 0.74, 0.76, 0.8})
    cs.push_back({"cluster-threshold",
                  m2(2, 0, 0, 2 + gap),
                  m2(1.4, 0.1, 0, 1.6),
                  {true, true, true},
                  1e-13});
  for (double gap : {0.24, 0.25, 0.26})
    cs.push_back({"cluster-threshold-near-1",
                  m2(1, 0, 0, 1 + gap),
                  m2(1, 0, 0, 1 + gap / 2),
                  {true, true, true},
                  1e-13});
  // Real eigenvalue just above and below the branch point -1 of arccosh^2 (uam-rest):
  // the sensitivity of arccosh^2 grows like 1 / sqrt(eps) there.
  for (double eps : {1e-3, 1e-6, 1e-10}) {
    cs.push_back({"above-branch-point",
                  m2(-1 + eps, 0, 0, 2),
                  m2(0.3, -0.8, 0.9, 0.6),
                  {false, true, true},
                  1e-13 / std::sqrt(eps)});
    cs.push_back({"below-branch-point",
                  m2(-1 - eps, 0, 0, 2),
                  m2(0.3, -0.8, 0.9, 0.6),
                  {false, false, true},
                  1e-13});
  }
  // A complex pair just off the cut (-inf, -1]: exists, and is ill-conditioned like 1 / angle.
  for (double off : {1e-3, 1e-6})
    cs.push_back({"pair-near-cut",
                  1.5 * plane_rotation(pi - off),
                  1.2 * plane_rotation(pi / 2),
                  {true, true, true},
                  1e-13 / off});
  // Huge and tiny uniform scalings. Shrinking by s through its midpoint sqrt(s) is the SAM s^t;
  // as a UAM, e^(-t |ln s|) is the difference C(t) + V S(t) of terms of size e^(|ln s|) / 2
  // whose rounding (a few eps each) it keeps: 4 eps / s more.
  for (double s : {1e-3, 1e3}) {
    const double cancellation = 4.0 * thresholds::kEps * std::max(1.0, 1.0 / s);
    cs.push_back({"scaling",
                  s * Eigen::Matrix2d::Identity(),
                  std::sqrt(s) * Eigen::Matrix2d::Identity(),
                  {true, true, true},
                  1e-13 + cancellation});
  }
  return cs;
}

TEST(Adversarial, RegimeBoundaries2D) {
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  for (const Case& c : cases()) {
    const Vertices<2> p1 = pose_of(c.g1), pm = pose_of(c.gm, {0.1, 0.05});
    const std::vector<Vertices<2>> poses[] = {{kUnit, p1}, {kUnit, p1}, {kUnit, pm, p1}};
    for (int k = 0; k < 3; ++k) {
      const auto motion = solve_closed_form<2>(methods[k], poses[k]);
      ASSERT_EQ(motion.ok(), c.exists[k])
          << c.name << " " << method_name(methods[k]) << "\nG1 =\n"
          << c.g1 << (motion ? "" : "\n" + motion.failure().message);
      if (!motion) continue;
      double scale = 0.0;
      for (const auto& p : poses[k]) scale = std::max(scale, p.cwiseAbs().maxCoeff());
      const std::vector<double> times =
          k == 2 ? std::vector<double>{0, 0.5, 1} : std::vector<double>{0, 1};
      for (std::size_t i = 0; i < times.size(); ++i) {
        const double err = (motion->vertices(times[i]) - poses[k][i]).cwiseAbs().maxCoeff() / scale;
        EXPECT_LT(err, c.tolerance)
            << c.name << " " << method_name(methods[k]) << " t=" << times[i] << "\nG1 =\n"
            << c.g1;
      }
      for (double t : {-2.0, -0.5, 0.25, 0.75, 1.5, 3.0})
        ASSERT_TRUE(motion->vertices(t).allFinite()) << c.name << " t=" << t;
    }
  }
}

// The degeneracy threshold: a triangle just flatter than kDegeneratePose is rejected, one just
// rounder is solved (and reproduces its poses to the precision its condition allows).
TEST(Adversarial, NearlyDegeneratePoses) {
  for (double factor : {0.5, 2.0}) {
    const double h = factor * thresholds::kDegeneratePose;  // sine of the angle at vertex 0
    const Vertices<2> flat = (Vertices<2>() << 0, 1, std::sqrt(1 - h * h), 0, 0, h).finished();
    const auto r = unchecked_sam<2>(kUnit, flat);
    if (factor < 1) {
      ASSERT_FALSE(r.ok());
      EXPECT_EQ(r.failure().reason, Reason::kDegeneratePose);
    } else {
      ASSERT_TRUE(r.ok()) << r.failure().message;
      EXPECT_LT((r->vertices(1.0) - flat).cwiseAbs().maxCoeff(), 1e-13 / h);
    }
  }
}

// A fuzzer finding: A(1) is finite but F0 A(1) is not (edges of 1e-155 and 1e120 in one pose).
// The solver must report the overflow, not return a motion whose own poses are Inf.
TEST(Adversarial, WorldVerticesOverflowIsReportedNotReturned) {
  Vertices<2> p0, p1;
  p0 << 1.3733054474012876e-300, 1.161019713e-315, 5.164499756173817e+120,  //
      2.210985859145582e-155, 0.0, 5.695865972306766e+120;
  p1 << 2.28933901177537e-309, 2.37625595937331e-309, 5.164499756173817e+120,  //
      5.164499756173817e+120, 0.0, 2.28933901177537e-309;
  const auto r = solve_closed_form<2>(Method::kSam, {p0, p1});
  if (r.ok()) {
    EXPECT_TRUE(r->vertices(1.0).allFinite());
  } else {
    EXPECT_EQ(r.failure().reason, Reason::kInvalidInput);
    EXPECT_NE(r.failure().message.find("overflow"), std::string::npos) << r.failure().message;
  }
}

}  // namespace
}  // namespace uam
