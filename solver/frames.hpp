// N world frames of a motion at uniform times, at a few matrix products per frame instead of
// one closed-form evaluation each:
//   SAM: F(t + h) = F(t) exp(h L), re-anchored by a direct evaluation every kSteadyAnchor frames;
//   UAM: within blocks of kBlock frames the three-term recurrence
//        F(t + h) = 2 F(t) C(h) - F(t - h)   (cosh(a + b) + cosh(a - b) = 2 cosh a cosh b),
//        blocks started from the state (F, F') advanced by H = kBlock h with
//        (F, F')(t + H) = (F C(H) + F' S(H), F K S(H) + F' C(H)), re-anchored by a direct
//        evaluation every kAnchorBlocks blocks.
// Error: the product chain adds ~eps per step; the three-term recurrence amplifies rounding by
// at most ~k after k steps (its growth factor is the Chebyshev U_k(cos(h w)) <= k + 1), so
// kBlock = 32 keeps it near 32^2 eps = 2e-13 relative; tests/test_frames.cpp holds it to 1e-12
// of the configuration's scale against direct evaluation, for N up to 10^6.
#pragma once

#include <cstddef>

#include "solver/motion.hpp"

namespace uam {

namespace frames_detail {
inline constexpr std::size_t kSteadyAnchor = 256;
inline constexpr std::size_t kBlock = 32;
inline constexpr std::size_t kAnchorBlocks = 32;
}  // namespace frames_detail

/// out[k] = F(t0 + k (t1 - t0) / (n - 1)) for k < n (out[0] = F(t0) when n == 1).
template <int D>
void uniform_frames(const Motion<D>& m, double t0, double t1, std::size_t n, Hom<D>* out) {
  using namespace frames_detail;
  if (n == 0) return;
  if (n == 1) {
    out[0] = m.pose(t0);
    return;
  }
  const double h = (t1 - t0) / static_cast<double>(n - 1);
  auto time = [&](std::size_t k) { return t0 + static_cast<double>(k) * h; };
  if (m.is_steady()) {
    const Hom<D> step = m.relative_pose(h);
    for (std::size_t k = 0; k < n; ++k)
      out[k] = k % kSteadyAnchor == 0 ? m.pose(time(k)) : Hom<D>(out[k - 1] * step);
    return;
  }
  const Hom<D> c_h = m.cosh_part(h), s_h = m.sinhc_part(h);
  const Hom<D> two_c_h = 2.0 * c_h;
  const double big = h * static_cast<double>(kBlock);
  const Hom<D> c_big = m.cosh_part(big), s_big = m.sinhc_part(big);
  const Hom<D> ks_big = m.local_acceleration() * s_big;
  Hom<D> f = Hom<D>::Zero(), df = Hom<D>::Zero();  // world state (F, F') at a block start
  for (std::size_t b = 0; b * kBlock < n; ++b) {
    const std::size_t k0 = b * kBlock;
    if (b % kAnchorBlocks == 0) {
      const MotionState<D> s = m.state(time(k0));
      f = s.pose;
      df = s.velocity;
    } else {
      const Hom<D> next_f = f * c_big + df * s_big;
      df = f * ks_big + df * c_big;
      f = next_f;
    }
    out[k0] = f;
    if (k0 + 1 < n) out[k0 + 1] = f * c_h + df * s_h;
    const std::size_t end = std::min(n, k0 + kBlock);
    for (std::size_t k = k0 + 2; k < end; ++k) out[k] = out[k - 1] * two_c_h - out[k - 2];
  }
}

}  // namespace uam
