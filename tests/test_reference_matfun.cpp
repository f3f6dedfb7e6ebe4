// The closed form against Eigen's general matrix functions (reference/matfun.hpp), and the
// general path on its own in 4D: boundary poses and constant local acceleration.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "reference/matfun.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/structured_sampling.hpp"

namespace uam {
namespace {

// Schur-Parlett evaluation is backward stable to a small multiple of eps times the
// conditioning of the Schur vectors; on the well-conditioned sampled regimes 1e-11 of the
// configuration's size leaves two digits of room over what is observed.
constexpr double kAgreement = 1e-11;

template <int D>
void closed_form_against_matfun(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  double worst = 0.0;
  int compared = 0;
  // Regimes where the general path is itself well conditioned: its arccosh takes
  // sqrt(X - I), whose derivative is unbounded as X nears I (near-identity motions, shears with
  // eigenvalue 1) or has no square root at all (a Jordan block at 1), and Schur-Parlett loses
  // digits on clustered eigenvalues (uniform scalings: 1.1e-11 seen). The closed form is held
  // to 1e-13 there by the quad-precision series (test_motion_properties.cpp).
  for (sampling::Regime r : {sampling::Regime::kGeneric, sampling::Regime::kRotationScaling})

    for (int i = 0; i < 150; ++i) {
      const auto c = sampler.sample(r);
      const int k = i % 3;
      std::vector<Vertices<D>> poses = {c.p0, c.p1};
      if (k == 2) poses = {c.p0, c.pm, c.p1};
      const auto ours = solve_closed_form<D>(methods[k], poses);
      std::vector<reference::DynamicMatrix> dyn(poses.begin(), poses.end());
      const auto ref = reference::matfun_solve(methods[k], dyn);
      ASSERT_EQ(ours.ok(), ref.ok()) << sampling::regime_name(r) << " " << method_name(methods[k]);
      if (!ours) continue;
      ++compared;
      double size = 0.0;
      for (const auto& p : poses) size = std::max(size, p.cwiseAbs().maxCoeff());
      for (double t : {-0.25, 0.3, 0.5, 0.8, 1.0, 1.4}) {
        const double err = (ours->vertices(t) - ref->vertices(t)).cwiseAbs().maxCoeff() / size;
        worst = std::max(worst, err);
        ASSERT_LT(err, kAgreement)
            << sampling::regime_name(r) << " " << method_name(methods[k]) << " t=" << t;
      }
    }
  std::cout << "[matfun] " << D << "D: " << compared << " motions, worst disagreement " << worst
            << "\n";
}

TEST(ReferenceMatfun, AgreesWithTheClosedForm2D) {
  closed_form_against_matfun<2>(testing::test_seed() + 41);
}
TEST(ReferenceMatfun, AgreesWithTheClosedForm3D) {
  closed_form_against_matfun<3>(testing::test_seed() + 42);
}

// 4D: the general path reproduces its poses and keeps A^-1 A'' = K (central differences).
TEST(ReferenceMatfun, FourDimensionalMotionsMeetTheirPosesWithConstantAcceleration) {
  std::mt19937_64 rng(testing::test_seed() + 43);
  std::normal_distribution<double> n(0.0, 1.0);
  constexpr int d = 4;
  auto random_pose = [&](const reference::DynamicMatrix* base, double spread) {
    reference::DynamicMatrix p(d, d + 1);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j <= d; ++j)
        p(i, j) = (base ? (*base)(i, j) : (j == 0 ? 0.0 : (i == j - 1))) + spread * n(rng);
    return p;
  };
  int solved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const reference::DynamicMatrix p0 = random_pose(nullptr, 0.2);
    const reference::DynamicMatrix pm = random_pose(&p0, 0.2), p1 = random_pose(&p0, 0.4);
    for (Method method : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
      std::vector<reference::DynamicMatrix> poses = {p0, p1};
      if (method == Method::kUamMid) poses = {p0, pm, p1};
      const auto m = reference::matfun_solve(method, poses);
      if (!m) continue;
      ++solved;
      EXPECT_LT((m->vertices(0.0) - p0).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((m->vertices(1.0) - p1).cwiseAbs().maxCoeff(), 1e-11);
      if (method == Method::kUamMid) {
        EXPECT_LT((m->vertices(0.5) - pm).cwiseAbs().maxCoeff(), 1e-11);
      }
      const reference::DynamicMatrix k = m->local_acceleration();
      constexpr double h = 1e-3;
      for (double t : {0.2, 0.6, 1.1}) {
        const reference::DynamicMatrix a = m->relative_pose(t);
        const reference::DynamicMatrix dda =
            (m->relative_pose(t + h) - 2.0 * a + m->relative_pose(t - h)) / (h * h);
        // Truncation h^2 |A K^2| / 12 plus rounding 4 eps' |A| / h^2 with eps' = 1e-14.
        const double bound = 2.0 * (h * h / 12.0 * (a * k * k).norm() + 4e-14 * a.norm() / (h * h));
        EXPECT_LT((dda - a * k).norm(), bound) << method_name(method) << " t=" << t;
      }
    }
  }
  EXPECT_GT(solved, 90);
}

}  // namespace
}  // namespace uam

namespace uam {
namespace {

// On structured maps in general position the general path may fail (sqrt(X - I) of a Jordan
// block, a log across a scattered cluster: misses of up to 1e143 were seen); it must then
// decline, never return frames that miss its poses.
TEST(ReferenceMatfun, DeclinesRatherThanMissingItsPoses) {
  sampling::StructuredSampler<2> sampler(testing::test_seed() + 71);
  int declined = 0, answered = 0;
  for (auto map : sampling::all_structured_maps())
    for (int i = 0; i < 20; ++i) {
      const auto c = sampler.sample(map, i % 2 == 0, i % 4 >= 2);
      for (Method method : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
        std::vector<reference::DynamicMatrix> poses = {c.p0, c.p1};
        if (method == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
        const auto m = reference::matfun_solve(method, poses);
        if (!m) {
          EXPECT_FALSE(m.failure().message.empty());
          if (m.failure().reason == Reason::kIllConditioned) ++declined;
          continue;
        }
        ++answered;
        const double scale = method == Method::kUamMid ? sampling::scale_of<2>({c.p0, c.pm, c.p1})
                                                       : sampling::scale_of<2>({c.p0, c.p1});
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const double t = poses.size() == 2 ? double(k) : 0.5 * double(k);
          EXPECT_LE((m->vertices(t) - poses[k]).cwiseAbs().maxCoeff(),
                    reference::kMatfunResidual * scale)
              << sampling::structured_map_name(map) << " #" << i << " " << method_name(method);
        }
      }
    }
  std::cout << "[matfun] structured 2D: " << answered << " answered, " << declined << " declined\n";
  EXPECT_GT(declined, 0);  // the shears: sqrt of a nilpotent matrix
  EXPECT_GT(answered, declined);
}

}  // namespace
}  // namespace uam
