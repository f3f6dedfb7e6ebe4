// Uniform frames by recurrences (solver/frames.hpp: the recurrences and their error bound).
#include "solver/frames.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__SSE2__)
#include <emmintrin.h>
#define UAM_FRAMES_X86 1
#endif

namespace uam {
namespace {

using namespace frames_detail;
constexpr std::size_t c = kChains;

// A chain's frame: in 2D its top two rows (columns of two doubles, one SSE2 register each); in
// 3D the whole 4x4 frame (columns of four), whose last row the products keep exactly
// [0 0 0 1]: a's last row is exact zeros and a one (a frame) or zeros (a velocity), and b's is
// [0 0 0 beta], with beta - 1 = 1 where a frame is subtracted.
template <int D>
using ChainFrame = Eigen::Matrix<double, D == 2 ? 2 : 4, D + 1>;

template <int D>
ChainFrame<D> chain_frame(const Hom<D>& f) {
  if constexpr (D == 2) {
    return f.template topRows<2>();
  } else {
    return f;
  }
}

// a b - minus (minus ignored unless kMinus) for frames a, minus and b whose last row is
// [0 .. 0, beta]: the step exp(c h L) (beta = 1) or 2 C(c h) (beta = 2). Column by column,
// r.col(j) = sum_(i < D) a.col(i) b(i, j) (+ a.col(D) beta for j = D) - minus.col(j): b's
// zeros are skipped.
template <int D, bool kMinus>
[[gnu::always_inline]] inline ChainFrame<D> step_product(const ChainFrame<D>& a, const Hom<D>& b,
                                                         const ChainFrame<D>& minus) {
  ChainFrame<D> r;
  for (int j = 0; j <= D; ++j) {
    auto col = (a.col(0) * b(0, j)).eval();
    for (int i = 1; i < D; ++i) col += a.col(i) * b(i, j);
    if (j == D) col += a.col(D) * b(D, D);
    if constexpr (kMinus) col -= minus.col(j);
    r.col(j) = col;
  }
  return r;
}

// *out = the frame of x, with ordinary stores or, when `stream`, non-temporal ones.
template <int D>
[[gnu::always_inline]] inline void store(Hom<D>* out, const ChainFrame<D>& x, bool stream) {
  if constexpr (D == 2) {
    double* target = out->data();  // column-major 3x3: (x(0, j), x(1, j), last row) per column
#ifdef UAM_FRAMES_X86
    if (stream) {
      auto put = [&](int i, double v) {
        long long bits;
        std::memcpy(&bits, &v, sizeof bits);
        _mm_stream_si64(reinterpret_cast<long long*>(target) + i, bits);
      };
      for (int j = 0; j < 3; ++j) {
        put(3 * j, x(0, j));
        put(3 * j + 1, x(1, j));
        put(3 * j + 2, j == 2 ? 1.0 : 0.0);
      }
      return;
    }
#endif
    for (int j = 0; j < 3; ++j) {
      target[3 * j] = x(0, j);
      target[3 * j + 1] = x(1, j);
      target[3 * j + 2] = j == 2 ? 1.0 : 0.0;
    }
  } else {
#ifdef UAM_FRAMES_X86
    if (stream) {  // Hom<3> is 16-byte aligned (Eigen's fixed-size vectorisable type)
      for (int i = 0; i < 16; i += 2) _mm_stream_pd(out->data() + i, _mm_loadu_pd(x.data() + i));
      return;
    }
#endif
    *out = x;
  }
}

// out[i] for i < count: frame i is chain (i mod c)'s, each chain advanced by `step` after it.
// The chains and the step are copied in: the frames' stores could alias them (all doubles), and
// the compiler would then keep them in memory, each step waiting on the store before it.
template <int D>
void steady_chains(std::array<ChainFrame<D>, c>& chains, const Hom<D>& step_in, Hom<D>* out,
                   std::size_t count, bool stream) {
  std::array<ChainFrame<D>, c> x = chains;
  const Hom<D> step = step_in;
  std::size_t k = 0;
  for (; k + c <= count; k += c)
    for (std::size_t j = 0; j < c; ++j) {
      store<D>(out + k + j, x[j], stream);
      x[j] = step_product<D, false>(x[j], step, x[j]);
    }
  for (std::size_t j = 0; k + j < count; ++j) store<D>(out + k + j, x[j], stream);
  chains = x;
}

// The same for the three-term recurrence: chain j holds x[j] and the frame a step before it.
template <int D>
void three_term_chains(std::array<ChainFrame<D>, c>& chains,
                       std::array<ChainFrame<D>, c>& chains_before, const Hom<D>& two_c_in,
                       Hom<D>* out, std::size_t count, bool stream) {
  std::array<ChainFrame<D>, c> x = chains, before = chains_before;
  const Hom<D> two_c = two_c_in;
  std::size_t k = 0;
  for (; k + c <= count; k += c)
    for (std::size_t j = 0; j < c; ++j) {
      store<D>(out + k + j, x[j], stream);
      const ChainFrame<D> next = step_product<D, true>(x[j], two_c, before[j]);
      before[j] = x[j];
      x[j] = next;
    }
  for (std::size_t j = 0; k + j < count; ++j) store<D>(out + k + j, x[j], stream);
  chains = x;
  chains_before = before;
}

// The frames a run of the recurrences may span between direct evaluations (kMaxGrowth in
// frames.hpp): ln 2 / (g |h|) with g = 2 sqrt(|K|_F) of the linear block, an upper bound of the
// spread of the motion's growth rates (each |Re sqrt(lambda)| <= sqrt(rho(K)), for a SAM too,
// K = L^2), and of a non-normal K's transient growth as well: a tighter bound of rho(K) alone,
// |K^16|^(1/16), let a growing 3D uam-mid with |K|_F = 5e5 come out 1.3e-12 of the scale from
// direct evaluation. SIZE_MAX where the motion does not grow.
template <int D>
std::size_t frames_per_run(const ClosedFormMotion<D>& m, double h) {
  const double g = 2.0 * std::sqrt(m.local_acceleration().template topLeftCorner<D, D>().norm());
  const double frames = kMaxGrowthExponent / (g * std::abs(h));
  return frames >= 1e15 ? std::numeric_limits<std::size_t>::max()
                        : static_cast<std::size_t>(frames);  // also 0 for g h = inf
}

}  // namespace

template <int D>
void uniform_frames(const ClosedFormMotion<D>& m, double t0, double t1, std::size_t n,
                    Hom<D>* out) {
  if (n == 0) return;
  if (n == 1) {
    out[0] = m.pose(t0);
    return;
  }
  const bool stream = n * sizeof(Hom<D>) > kStreamingBytes;
  const double h = (t1 - t0) / static_cast<double>(n - 1);
  // The anchors' times are those a caller evaluates (uniform_time): a frame can change by
  // |F'| ulp(t) with t's last bit.
  auto time = [&](std::size_t k) { return uniform_time(k, n, t0, t1); };
  std::array<ChainFrame<D>, c> x, before;
  if (m.is_steady()) {
    // A(j h) for j < c, the chains' starts from an anchor, by products of A(h); the chains'
    // step A(c h) directly, as its error is repeated along each chain.
    std::array<Hom<D>, c> power;
    power[0] = Hom<D>::Identity();
    if constexpr (c > 1) power[1] = m.relative_pose(h);
    for (std::size_t j = 2; j < c; ++j) power[j] = power[j - 1] * power[1];
    const Hom<D> step = m.relative_pose(static_cast<double>(c) * h);
    const std::size_t run = std::clamp<std::size_t>(frames_per_run(m, h), 1, kSteadyAnchor);
    for (std::size_t k0 = 0; k0 < n; k0 += run) {
      const Hom<D> anchor = m.pose(time(k0));
      for (std::size_t j = 0; j < c; ++j) x[j] = chain_frame<D>(anchor * power[j]);
      steady_chains<D>(x, step, out + k0, std::min(n, k0 + run) - k0, stream);
    }
  } else if (const std::size_t run = frames_per_run(m, h); run < 2 * c) {
    for (std::size_t k = 0; k < n; ++k) out[k] = m.pose(time(k));  // too fast a growth
  } else {
    // Blocks of `block` frames (at most kBlock, within a run), a direct state every
    // `anchor_blocks` blocks (within a run too): the state's advance and the chains together
    // then amplify rounding by at most 4.
    const std::size_t block = std::min(kBlock, run / c * c);
    const std::size_t anchor_blocks = std::clamp<std::size_t>(run / block, 1, kAnchorBlocks);
    // C(j h), S(j h) for j < 2c, which start the chains of a block, by the same recurrence (C
    // and S both satisfy Y(a + b) + Y(a - b) = 2 Y(a) C(b)) from C(h) and S(h): each chain's
    // growth takes their rounding only ~32 times. The chains' own 2 C(c h) is evaluated
    // directly: its error is amplified ~32^2 times, and a recurrence's rounding is ~eps of C,
    // not of C - I = O((c h)^2) as the direct form's (motion.cpp, own_cosh_part).
    std::array<Hom<D>, 2 * c> cj, sj;
    cj[0] = Hom<D>::Identity();
    sj[0] = Hom<D>::Zero();
    cj[1] = m.cosh_part(h);
    sj[1] = m.sinhc_part(h);
    const Hom<D> two_c_h = 2.0 * cj[1];
    for (std::size_t j = 2; j < 2 * c; ++j) {
      cj[j] = two_c_h * cj[j - 1] - cj[j - 2];
      sj[j] = sj[j - 1] * two_c_h - sj[j - 2];
    }
    const Hom<D> two_c_step = 2.0 * m.cosh_part(static_cast<double>(c) * h);
    const double big = h * static_cast<double>(block);
    const Hom<D> c_big = m.cosh_part(big), s_big = m.sinhc_part(big);
    const Hom<D> ks_big = m.local_acceleration() * s_big;
    // The world state (F, F') at a block start, as chain frames: every factor on the right
    // (C, S, K S) has the last row [0 .. 0, beta] that step_product takes.
    const auto times = [](const ChainFrame<D>& a, const Hom<D>& b) {
      return step_product<D, false>(a, b, a);
    };
    ChainFrame<D> f = ChainFrame<D>::Zero(), df = ChainFrame<D>::Zero();
    for (std::size_t b = 0; b * block < n; ++b) {
      const std::size_t k0 = b * block;
      if (b % anchor_blocks == 0) {
        const MotionState<D> s = m.state(time(k0));
        f = chain_frame<D>(s.pose);
        df = chain_frame<D>(s.velocity);
      } else {
        const ChainFrame<D> next_f = times(f, c_big) + times(df, s_big);
        df = times(f, ks_big) + times(df, c_big);
        f = next_f;
      }
      for (std::size_t j = 0; j < c; ++j) {
        before[j] = times(f, cj[j]) + times(df, sj[j]);
        x[j] = times(f, cj[c + j]) + times(df, sj[c + j]);
      }
      const std::size_t count = std::min(n, k0 + block) - k0;
      for (std::size_t j = 0; j < c && j < count; ++j) store<D>(out + k0 + j, before[j], stream);
      if (count > c) three_term_chains<D>(x, before, two_c_step, out + k0 + c, count - c, stream);
    }
  }
#ifdef UAM_FRAMES_X86
  if (stream) _mm_sfence();  // the streamed frames ordered before the caller's reads
#endif
  out[0] = m.pose(t0);
  out[n - 1] = m.pose(t1);
}

template void uniform_frames<2>(const ClosedFormMotion<2>&, double, double, std::size_t, Hom<2>*);
template void uniform_frames<3>(const ClosedFormMotion<3>&, double, double, std::size_t, Hom<3>*);

}  // namespace uam
