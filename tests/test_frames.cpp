// uniform_frames (solver/frames.hpp) against direct evaluation at every sampled regime: the
// recurrences must stay within 1e-12 of the configuration's scale for N up to 10^6.
#include <gtest/gtest.h>

#include <iostream>
#include <vector>

#include "solver/frames.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// The issue's bar for sampled frames against direct evaluation.
constexpr double kFrameAgreement = 1e-12;

template <int D>
double worst_frame_error(const ClosedFormMotion<D>& m, std::size_t n, std::size_t stride,
                         double scale) {
  std::vector<Hom<D>> frames(n);
  uniform_frames<D>(m, 0.0, 1.0, n, frames.data());
  double worst = 0.0;
  for (std::size_t k = 0; k < n; k += stride) {
    const double t = static_cast<double>(k) / static_cast<double>(n - 1);
    worst = std::max(worst, (frames[k] - m.pose(t)).cwiseAbs().maxCoeff() / scale);
  }
  const double last = (frames[n - 1] - m.pose(1.0)).cwiseAbs().maxCoeff() / scale;
  return std::max(worst, last);
}

template <int D>
void frames_match(unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  double worst_small = 0.0, worst_large = 0.0;
  for (sampling::Regime r : sampling::all_regimes())
    for (int i = 0; i < 12; ++i) {
      const auto c = sampler.sample(r);
      const Method method = methods[i % 3];
      std::vector<Vertices<D>> poses = {c.p0, c.p1};
      if (method == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
      const auto m = solve_closed_form<D>(method, poses);
      if (!m) continue;
      const double scale = sampling::scale_of<D>(poses);
      const double small = worst_frame_error<D>(*m, 1000, 1, scale);
      worst_small = std::max(worst_small, small);
      EXPECT_LT(small, kFrameAgreement)
          << sampling::regime_name(r) << " #" << i << " " << method_name(method) << " N=1000";
      if (i < 1) {  // 10^6 frames, every 997th compared
        const double large = worst_frame_error<D>(*m, 1000000, 997, scale);
        worst_large = std::max(worst_large, large);
        EXPECT_LT(large, kFrameAgreement)
            << sampling::regime_name(r) << " #" << i << " " << method_name(method) << " N=1e6";
      }
    }
  std::cout << "[frames] " << D << "D: worst error " << worst_small << " (N = 1000), "
            << worst_large << " (N = 10^6)\n";
}

TEST(UniformFrames, MatchDirectEvaluation2D) { frames_match<2>(testing::test_seed() + 91); }
TEST(UniformFrames, MatchDirectEvaluation3D) { frames_match<3>(testing::test_seed() + 92); }

TEST(UniformFrames, OneAndZeroFrames) {
  sampling::ConfigurationSampler<2> sampler(testing::test_seed() + 93);
  const auto c = sampler.sample(sampling::Regime::kGeneric);
  const auto m = solve_closed_form<2>(Method::kUamMid, {c.p0, c.pm, c.p1});
  ASSERT_TRUE(m.ok());
  Hom<2> one;
  uniform_frames<2>(*m, 0.3, 0.9, 1, &one);
  EXPECT_LT((one - m->pose(0.3)).cwiseAbs().maxCoeff(), 1e-15);
  uniform_frames<2>(*m, 0.3, 0.9, 0, nullptr);  // writes nothing
}

}  // namespace
}  // namespace uam
