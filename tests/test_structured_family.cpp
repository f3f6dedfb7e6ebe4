// Structured motions in general position (testing/structured_sampling.hpp): shears, Jordan
// blocks, repeated scalings, exact rotations, half turns, identities, translations and
// reflections built in world coordinates, exact and nearly defective. Checked without an
// oracle: every motion meets its poses within the solve's own bound, A'' = A K by finite
// differences, and a shear's SAM and UAM from rest are the polynomials of docs/math.md
// ("Exact motions of a shear") along the whole motion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "analysis/conditioning.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"
#include "testing/seed.hpp"
#include "testing/structured_sampling.hpp"

namespace uam {
namespace {

using sampling::StructuredCase;
using sampling::StructuredMap;

// Configurations per (map, dyadic or not, perturbed or not) and dimension.
constexpr int kPerVariant = 40;
// A shear's exact SAM and UAM from rest, held along t in [-0.5, 1.5] relative to the scale
// (first poses of normalised volume >= 0.05: cond_F(E0) <= ~100).
constexpr double kExactTolerance = 1e-12;
// At most this fraction of the family may be declined as ill-conditioned.
constexpr double kMaxDeclined = 0.01;

const Method kMethods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};

template <int D>
std::vector<Vertices<D>> poses_for(const StructuredCase<D>& c, Method m) {
  if (m == Method::kUamMid) return {c.p0, c.pm, c.p1};
  return {c.p0, c.p1};
}

// The exact motion of a shear W = [[I + N, tau], [0, 1]], N^2 = 0 (docs/math.md): vertex i at
// p_i + a(t) (q_i - p_i) + b(t) N tau, with (a, b) = (t, (t^2 - t) / 2) for the SAM and
// (t^2, (t^4 - t^2) / 6) for the UAM from rest.
template <int D>
Vertices<D> exact_shear_motion(const StructuredCase<D>& c, Method m, double t) {
  const double a = m == Method::kSam ? t : t * t;
  const double b = m == Method::kSam ? 0.5 * (t * t - t) : (t * t * t * t - t * t) / 6.0;
  const Lin<D> n = c.w1.template topLeftCorner<D, D>() - Lin<D>::Identity();
  const Eigen::Matrix<double, D, 1> drift = n * c.w1.template topRightCorner<D, 1>();
  return Vertices<D>(((c.p0 + a * (c.p1 - c.p0)).colwise() + b * drift).eval());
}

struct Count {
  int motions = 0, declined = 0;
};

template <int D>
void check_family(unsigned seed) {
  sampling::StructuredSampler<D> sampler(seed);
  std::map<std::string, Count> counts;
  int exact_checked = 0;
  for (StructuredMap map : sampling::all_structured_maps())
    for (bool dyadic : {true, false})
      for (bool perturb : {false, true})
        for (int i = 0; i < kPerVariant; ++i) {
          const StructuredCase<D> c = sampler.sample(map, dyadic, perturb);
          const std::string where = std::string(sampling::structured_map_name(map)) +
                                    (dyadic ? " dyadic" : " double") +
                                    (perturb ? " perturbed " : " exact ") + std::to_string(i);
          for (Method m : kMethods) {
            const auto poses = poses_for<D>(c, m);
            const Result<ClosedFormMotion<D>> motion = solve_closed_form<D>(m, poses);
            Count& count = counts[sampling::structured_map_name(map)];
            ++count.motions;
            if (!motion) {
              const Reason r = motion.failure().reason;
              EXPECT_TRUE(r == Reason::kNoRealSolution || r == Reason::kIllConditioned)
                  << D << "D " << method_name(m) << " " << where << ": "
                  << motion.failure().message;
              count.declined += r == Reason::kIllConditioned;
              // Maps whose spectrum is off every cut must have a motion.
              if (r == Reason::kNoRealSolution && !perturb &&
                  (map == StructuredMap::kShear || map == StructuredMap::kUniformScaling ||
                   map == StructuredMap::kIdentity || map == StructuredMap::kTranslation))
                ADD_FAILURE() << D << "D " << method_name(m) << " " << where
                              << ": no-real-solution for a map off the cut: "
                              << motion.failure().message;
              continue;
            }
            // Reflections have no SAM (an eigenvalue -1, perturbed or not). Unperturbed, their
            // only UAMs from rest fold the mirrored direction through zero: its eigenvalue -1
            // (a single eigenvector) takes kappa = -(pi (2k + 1))^2, the least -pi^2 (A = cos(pi t)
            // there), and the others keep 0 (docs/math.md, "Every real UAM"). Where rounding puts
            // it below -1 none exists.
            if (map == StructuredMap::kReflection && m == Method::kSam)
              ADD_FAILURE() << D << "D " << method_name(m) << " " << where
                            << ": a motion for a reflection";
            // At the branch point the angle acos(-1 + d) = pi - sqrt(2 d) moves like the square
            // root of the rounding d of G1 (up to kCutRounding = 1e3 eps): kappa within
            // 2 pi sqrt(2 d) <= 4.2e-6 of -pi^2.
            if (map == StructuredMap::kReflection && m == Method::kUamRest && !perturb) {
              const Lin<D> k_lin = motion->local_acceleration().template topLeftCorner<D, D>();
              const double pi2 = std::numbers::pi * std::numbers::pi;
              const double spread =
                  2.0 * std::numbers::pi * std::sqrt(2.0 * thresholds::kCutRounding);
              EXPECT_NEAR(k_lin.trace(), -pi2, spread) << D << "D " << where;
              EXPECT_NEAR((k_lin * k_lin).trace(), pi2 * pi2, 2.0 * pi2 * spread)
                  << D << "D " << where;
            }
            // The poses are met within the stated bound.
            const double scale = configuration_scale<D>(poses);
            const double bound = stated_pose_bound<D>(m, poses);
            for (std::size_t k = 0; k < poses.size(); ++k) {
              const double t = poses.size() == 2 ? double(k) : 0.5 * double(k);
              const double err = (motion->vertices(t) - poses[k]).cwiseAbs().maxCoeff() / scale;
              EXPECT_LE(err, bound) << D << "D " << method_name(m) << " " << where << " t = " << t;
            }
            // A'' = A K: the world frames' second difference against F(t) K.
            const Hom<D>& k = motion->local_acceleration();
            for (double t : {0.3, 0.7}) {
              const double h = 1e-3;
              const Hom<D> fd =
                  (motion->pose(t + h) - 2.0 * motion->pose(t) + motion->pose(t - h)) / (h * h);
              const Hom<D> fk = motion->pose(t) * k;
              const double size = std::max(fk.cwiseAbs().maxCoeff(), scale);
              // Second differences err by h^2 / 12 |F^(4)| ~ h^2 |K|^2 |F| / 12.
              const double knorm = 1.0 + k.norm();
              EXPECT_LE((fd - fk).cwiseAbs().maxCoeff(), 1e-5 * size * knorm * knorm)
                  << D << "D " << method_name(m) << " " << where << " t = " << t;
            }
            // A shear's SAM and UAM from rest along the whole motion.
            if (c.unipotent && m != Method::kUamMid) {
              ++exact_checked;
              for (double t = -0.5; t <= 1.5; t += 0.125) {
                const double err =
                    (motion->vertices(t) - exact_shear_motion<D>(c, m, t)).cwiseAbs().maxCoeff() /
                    scale;
                EXPECT_LE(err, kExactTolerance)
                    << D << "D " << method_name(m) << " " << where << " t = " << t;
              }
            }
          }
        }
  EXPECT_GT(exact_checked, 100);
  Count all;
  std::string by_map;
  for (const auto& [name, count] : counts) {
    all.motions += count.motions, all.declined += count.declined;
    by_map += " " + name + ": " + std::to_string(count.declined);
  }
  EXPECT_LE(all.declined, kMaxDeclined * all.motions)
      << D << "D: " << all.declined << " of " << all.motions << " declined as ill-conditioned;"
      << by_map;
}

TEST(StructuredFamily, MotionsMeetTheirPosesSatisfyTheOdeAndShearsAreExact2D) {
  check_family<2>(testing::test_seed() + 2);
}
TEST(StructuredFamily, MotionsMeetTheirPosesSatisfyTheOdeAndShearsAreExact3D) {
  check_family<3>(testing::test_seed() + 3);
}

// The two shears of the issue that opened this suite: a SAM that missed P1 by 6.5e15 (the 2x2
// spectrum of log G1 took det / q of a rounding-level det) and a UAM from rest that missed by 3.5.
TEST(StructuredFamily, TheReportedShearsMeetTheirPoses) {
  Vertices<2> p0, p1;
  p0 << 1.1875, -0.4375, 0.8125, -1.0, 2.1875, 0.0;
  p1 << -0.4375, 3.1171875, 0.8125, -1.0, 2.1875, 0.0;
  const auto sam = solve_closed_form<2>(Method::kSam, {p0, p1});
  ASSERT_TRUE(sam.ok());
  // A pure shear (x' = x + 1.625 y): its SAM moves every vertex on a straight line.
  for (double t : {0.0, 0.25, 0.5, 1.0, 1.5})
    EXPECT_LE((sam->vertices(t) - (p0 + t * (p1 - p0))).cwiseAbs().maxCoeff(),
              kExactTolerance * configuration_scale<2>({p0, p1}))
        << t;
  Vertices<2> q0, q1;
  q0 << 0.6875, -2.375, -2.25, 2.625, 0.875, 0.5;
  q1 << -4.5625, -4.125, -3.25, 2.4375, 0.6875, 0.3125;
  const auto rest = solve_closed_form<2>(Method::kUamRest, {q0, q1});
  ASSERT_TRUE(rest.ok());
  const double scale = configuration_scale<2>({q0, q1});
  EXPECT_LE((rest->vertices(1.0) - q1).cwiseAbs().maxCoeff(), 1e-13 * scale);
  EXPECT_LE((rest->vertices(0.0) - q0).cwiseAbs().maxCoeff(), 1e-13 * scale);
}

// A 3D shear along y seen from a first pose of condition 1.4e4: in that pose's frame G1 - I has
// entries of 1.6e4 and the UAM from rest missed P1 by 1.3e-4; solved in the rigid frame of the
// pose (or with the scattered triple eigenvalue merged) it is exact to rounding.
TEST(StructuredFamily, AShearSeenFromAPoorlyShapedPoseMeetsItsPoses) {
  Vertices<3> p0, p1;
  p0 << -2.875, -2.5625, -0.3125, 2.6875, 2.5625, 2.0625, 2.8125, 2.6875, -2.8125, 1.375, -1.9375,
      2.3125;
  p1 << -2.875, -2.5625, -0.3125, 2.6875, -4.265625, -4.0234375, 2.0703125, 9.0703125, -2.8125,
      1.375, -1.9375, 2.3125;
  for (Method m : {Method::kSam, Method::kUamRest}) {
    const auto motion = solve_closed_form<3>(m, {p0, p1});
    ASSERT_TRUE(motion.ok()) << method_name(m);
    EXPECT_LE((motion->vertices(1.0) - p1).cwiseAbs().maxCoeff(), 1e-11) << method_name(m);
  }
}

// A triple eigenvalue at -1 of a perturbed 3D Jordan block, scattered by the perturbation across
// the branch point (-0.99996 +- 6.8e-5 i and -1.00008): merged, the cluster's mean was read as
// just off the cut and the arccosh series about it overflowed, reported as invalid input.
// Either reading puts it on the cut: no real UAM from rest.
TEST(StructuredFamily, AClusterStraddlingTheBranchPointIsOnTheCut) {
  Vertices<3> p0, p1;
  p0 << 2.375, 0.375, 1.6875, 2.5, 1.5, -2.875, 0.875, -2.1875, 1.25, 0.25, -0.5625, 1.375;
  p1 << -3.0509259259213906, -0.31520061728542903, -2.2472993827113661, -3.0102237654299762,
      -3.4120370370364395, 3.9336419753123901, -2.5898919753100547, 1.8202160493877608,
      -3.490740740735673, 3.5061728395067431, -1.8186728395051268, 1.2376543209927031;
  const auto rest = solve_closed_form<3>(Method::kUamRest, {p0, p1});
  ASSERT_FALSE(rest.ok());
  EXPECT_EQ(rest.failure().reason, Reason::kNoRealSolution) << rest.failure().message;
}

}  // namespace
}  // namespace uam
