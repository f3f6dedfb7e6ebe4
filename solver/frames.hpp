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

namespace frames_detail {
// a * b - c (c ignored when kMinus is false) for frames a, c (last row [0 .. 0, 1]) and b = the
// step exp(h L) or 2 C(h) (so that the result's last row is again [0 .. 0, 1]). In 2D only the
// top two rows are summed, written out: the compiler keeps the six sums in registers (Eigen's
// unvectorised 3x3 product took 2.5x as long per frame).
template <int D, bool kMinus>
Hom<D> top_rows(const Hom<D>& a, const Hom<D>& b, const Hom<D>& c) {
  if constexpr (D == 3) {  // Eigen's vectorised 4x4 product is faster than the sums below
    if constexpr (kMinus) {
      return a * b - c;
    } else {
      return a * b;
    }
  }
  Hom<D> r;
  for (int col = 0; col <= D; ++col)
    for (int row = 0; row < D; ++row) {
      double sum = kMinus ? -c(row, col) : 0.0;
      for (int j = 0; j <= D; ++j) sum += a(row, j) * b(j, col);
      r(row, col) = sum;
    }
  return with_last_row<D>(r, 1.0);
}
}  // namespace frames_detail

/// out[k] = F(t0 + k (t1 - t0) / (n - 1)) for k < n (out[0] = F(t0) when n == 1).
template <int D>
void uniform_frames(const ClosedFormMotion<D>& m, double t0, double t1, std::size_t n,
                    Hom<D>* out) {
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
    for (std::size_t k0 = 0; k0 < n; k0 += kSteadyAnchor) {
      out[k0] = m.pose(time(k0));
      const std::size_t end = std::min(n, k0 + kSteadyAnchor);
      for (std::size_t k = k0 + 1; k < end; ++k)
        out[k] = top_rows<D, false>(out[k - 1], step, step);
    }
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
    for (std::size_t k = k0 + 2; k < end; ++k)
      out[k] = top_rows<D, true>(out[k - 1], two_c_h, out[k - 2]);
  }
}

}  // namespace uam
