// The closed form against Boost.Odeint integration of A'' = A K (reference/ode.hpp), which takes
// only K and V: the integrated A(1) = G1 and A(1/2) = Gm confirm K and V independently of the
// closed-form evaluation, and the integrated path confirms that evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "reference/ode.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// RKF78 at rtol = atol = 1e-13 over |t| <= 1.5: global error a few 1e-12 for |K| <= ~10
// (the sampled regimes); the bar is 1e-10 relative to the motion's scale.
constexpr double kOdeAgreement = 1e-10;

// The two first-order forms of the same ODE agree.
TEST(ReferenceOde, MatrixAndThesisRowFormsAgree) {
  sampling::ConfigurationSampler<3> s(testing::test_seed() + 31);
  for (int i = 0; i < 50; ++i) {
    Hom<3> k = Hom<3>::Zero(), v = Hom<3>::Zero();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) k(r, c) = s.normal(), v(r, c) = s.normal();
    const std::vector<double> times = {-0.5, 0.3, 1.0, 1.2};
    const auto a = reference::integrate_motion<3>(k, v, times, {});
    reference::OdeOptions rows;
    rows.form = reference::OdeForm::kThesisRows;
    const auto b = reference::integrate_motion<3>(k, v, times, rows);
    for (std::size_t j = 0; j < times.size(); ++j)
      ASSERT_LT((a[j] - b[j]).cwiseAbs().maxCoeff() / (1.0 + a[j].cwiseAbs().maxCoeff()), 1e-11);
  }
}

template <int D>
void closed_form_against_ode(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  const std::vector<double> times = {-0.25, 0.25, 0.5, 0.75, 1.0, 1.5};
  int compared = 0;
  double worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const auto c = sampler.sample(sampling::Regime::kGeneric);
    const Method m = methods[i % 3];
    const std::vector<Vertices<D>> poses = m == Method::kUamMid
                                               ? std::vector<Vertices<D>>{c.p0, c.pm, c.p1}
                                               : std::vector<Vertices<D>>{c.p0, c.p1};
    const auto motion = solve_closed_form<D>(m, poses);
    if (!motion) continue;
    ++compared;
    const auto integrated = reference::integrate_motion<D>(motion->local_acceleration(),
                                                           motion->initial_velocity(), times, {});
    for (std::size_t j = 0; j < times.size(); ++j) {
      const Hom<D> ours = motion->relative_pose(times[j]);
      const double scale = 1.0 + integrated[j].cwiseAbs().maxCoeff();
      worst = std::max(worst, (ours - integrated[j]).cwiseAbs().maxCoeff() / scale);
      ASSERT_LT((ours - integrated[j]).cwiseAbs().maxCoeff() / scale, kOdeAgreement)
          << method_name(m) << " sample " << i << " t=" << times[j];
    }
    // The integrated motion meets the poses: K and V are right.
    const Hom<D> f0 = *world_from_local<D>(c.p0, "p0");
    const double size = c.p1.cwiseAbs().maxCoeff() + c.p0.cwiseAbs().maxCoeff();
    EXPECT_LT((vertices_of<D>(f0 * integrated[4]) - c.p1).cwiseAbs().maxCoeff() / size,
              kOdeAgreement);
    if (m == Method::kUamMid) {
      EXPECT_LT((vertices_of<D>(f0 * integrated[2]) - c.pm).cwiseAbs().maxCoeff() / size,
                kOdeAgreement);
    }
  }
  EXPECT_GT(compared, 600);
  std::cout << "[ode] " << D << "D: " << compared << " motions, worst relative disagreement "
            << worst << "\n";
}

TEST(ReferenceOde, ClosedFormAgreesOnAThousandGenericConfigurations2D) {
  closed_form_against_ode<2>(testing::test_seed() + 32);
}
TEST(ReferenceOde, ClosedFormAgreesOnAThousandGenericConfigurations3D) {
  closed_form_against_ode<3>(testing::test_seed() + 33);
}

}  // namespace
}  // namespace uam
