// Fuzz target: the solver fed raw doubles (NaN, Inf, subnormals, 1e+-300, coincident points):
// byte 0 picks the method, byte 1 the dimension, then 8-byte doubles fill P0, Pm, P1 and three
// times. Invariants beyond "no crash, no sanitizer finding": a failure has a message, and
// invalid-input only for non-finite coordinates or poses whose relative motion overflows; a
// motion from coordinates below 1e150 in size reproduces finite boundary poses.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "solver/solve.hpp"

namespace {

template <int D>
void run(uam::Method method, const double* x, std::size_t count) {
  constexpr std::size_t kPerPose = D * (D + 1);
  std::vector<uam::Vertices<D>> poses(3);
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t i = 0; i < kPerPose; ++i)
      poses[p](static_cast<int>(i % D), static_cast<int>(i / D)) =
          p * kPerPose + i < count ? x[p * kPerPose + i] : 0.25 * double(i + p);
  std::vector<uam::Vertices<D>> used = poses;
  if (method != uam::Method::kUamMid) used = {poses[0], poses[2]};
  double largest = 0.0;
  bool finite = true;
  for (const auto& p : used) {
    finite = finite && p.allFinite();
    if (p.allFinite()) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  const auto motion = uam::solve_closed_form<D>(method, used);
  if (!motion) {
    if (motion.failure().message.empty()) __builtin_trap();
    // invalid-input only for non-finite coordinates or poses too different in size to relate.
    if (motion.failure().reason == uam::Reason::kInvalidInput && finite &&
        motion.failure().message.find("overflow") == std::string::npos)
      __builtin_trap();
    return;
  }
  if (!finite) __builtin_trap();  // a non-finite pose must never give a motion
  for (std::size_t k = 3 * kPerPose; k < count && k < 3 * kPerPose + 3; ++k)
    if (std::isfinite(x[k])) (void)motion->vertices(x[k]);  // any t: must not crash
  if (largest < 1e150) {
    const double times[] = {0.0, 0.5, 1.0};
    for (double t : times)
      if ((t != 0.5 || method == uam::Method::kUamMid) && !motion->vertices(t).allFinite())
        __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const uam::Method methods[] = {uam::Method::kSam, uam::Method::kUamRest, uam::Method::kUamMid};
  const uam::Method method = methods[data[0] % 3];
  const std::size_t count = (size - 2) / sizeof(double);
  std::vector<double> x(count);
  if (count) std::memcpy(x.data(), data + 2, count * sizeof(double));
  if (data[1] % 2 == 0)
    run<2>(method, x.data(), count);
  else
    run<3>(method, x.data(), count);
  return 0;
}
