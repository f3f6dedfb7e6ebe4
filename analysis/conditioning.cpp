#include "analysis/conditioning.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/iterative_eigenvalues.hpp"
#include "solver/thresholds.hpp"

namespace uam {

template <int D>
double frames_condition(const std::vector<Vertices<D>>& poses) {
  double kappa = 1.0;
  for (const auto& p : poses) {
    const auto f = world_from_local<D>(p, "pose");
    kappa = std::max(kappa, f ? frame_condition<D>(*f) : HUGE_VAL);
  }
  return kappa;
}

template <int D>
double cut_condition(Method m, const std::vector<Vertices<D>>& poses) {
  std::vector<Hom<D>> f;
  for (const auto& p : poses) {
    const auto frame = world_from_local<D>(p, "pose");
    if (!frame) return HUGE_VAL;
    f.push_back(*frame);
  }
  const Hom<D> x =
      m == Method::kUamMid
          ? Hom<D>(0.5 * (relative_motion<D>(f[1], f[0]) + relative_motion<D>(f[1], f[2])))
          : relative_motion<D>(f[0], f[1]);
  const double cut_end = m == Method::kSam ? 0.0 : -1.0;
  const auto eigenvalues = iterative_eigenvalues<D>(Lin<D>(x.template topLeftCorner<D, D>()));
  double kappa = 1.0;
  for (int k = 0; k < D; ++k) {
    const cplx z = eigenvalues(k);
    const double to_cut = z.real() > cut_end ? std::abs(z - cut_end) : std::abs(z.imag());
    kappa = std::max(kappa, (1.0 + std::abs(z - cut_end)) / to_cut);
  }
  return kappa;
}

template <int D>
double stated_pose_bound(Method m, const std::vector<Vertices<D>>& poses) {
  return std::min(thresholds::kConditionedResidual * thresholds::kEps * frames_condition<D>(poses) *
                      cut_condition<D>(m, poses),
                  thresholds::kMaxPoseResidual);
}

template double frames_condition<2>(const std::vector<Vertices<2>>&);
template double frames_condition<3>(const std::vector<Vertices<3>>&);
template double cut_condition<2>(Method, const std::vector<Vertices<2>>&);
template double cut_condition<3>(Method, const std::vector<Vertices<3>>&);
template double stated_pose_bound<2>(Method, const std::vector<Vertices<2>>&);
template double stated_pose_bound<3>(Method, const std::vector<Vertices<3>>&);

}  // namespace uam
