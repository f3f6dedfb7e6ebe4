#include "bench/inputs.hpp"

namespace uam::bench {

template <int D>
std::vector<std::vector<Vertices<D>>> pose_set(Method m, sampling::Regime regime) {
  sampling::ConfigurationSampler<D> sampler(1000u + 10u * static_cast<unsigned>(regime) + D);
  std::vector<std::vector<Vertices<D>>> set;
  for (int tries = 0; static_cast<int>(set.size()) < kSetSize && tries < 100 * kSetSize; ++tries) {
    const auto c = sampler.sample(regime);
    std::vector<Vertices<D>> poses = {c.p0, c.p1};
    if (m == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
    if (solve_closed_form<D>(m, poses)) set.push_back(poses);
  }
  return set;
}

template <int D>
std::vector<std::vector<Vertices<D>>> structured_pose_set(Method m, sampling::StructuredMap map) {
  sampling::StructuredSampler<D> sampler(2000u + 10u * static_cast<unsigned>(map) + D);
  std::vector<std::vector<Vertices<D>>> set;
  for (int tries = 0; static_cast<int>(set.size()) < kSetSize && tries < 100 * kSetSize; ++tries) {
    const auto c = sampler.sample(map, tries % 2 == 0, tries % 4 >= 2);
    std::vector<Vertices<D>> poses = {c.p0, c.p1};
    if (m == Method::kUamMid) poses = {c.p0, c.pm, c.p1};
    if (solve_closed_form<D>(m, poses)) set.push_back(poses);
  }
  return set;
}

template <int D>
std::vector<ClosedFormMotion<D>> motion_set(Method m, sampling::Regime regime) {
  std::vector<ClosedFormMotion<D>> motions;
  for (const auto& poses : pose_set<D>(m, regime))
    motions.push_back(*solve_closed_form<D>(m, poses));
  return motions;
}

template std::vector<std::vector<Vertices<2>>> pose_set<2>(Method, sampling::Regime);
template std::vector<std::vector<Vertices<3>>> pose_set<3>(Method, sampling::Regime);
template std::vector<std::vector<Vertices<2>>> structured_pose_set<2>(Method,
                                                                      sampling::StructuredMap);
template std::vector<std::vector<Vertices<3>>> structured_pose_set<3>(Method,
                                                                      sampling::StructuredMap);
template std::vector<ClosedFormMotion<2>> motion_set<2>(Method, sampling::Regime);
template std::vector<ClosedFormMotion<3>> motion_set<3>(Method, sampling::Regime);

}  // namespace uam::bench
