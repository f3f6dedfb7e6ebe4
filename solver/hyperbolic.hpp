// Scalar functions of one eigenvalue that the eigenvector path (eigen_basis.hpp) puts on the
// diagonal. A homogeneous generator X = [[M, x], [0, 0]] (L or K) has
//   f(X) = [[f(M), f[M, 0] x], [0, f(0)]],   f[k, 0] = (f(k) - f(0)) / k   (docs/math.md),
// so each function comes as a Lifted pair: its value f(k) at an eigenvalue k of M and its
// divided difference with the corner eigenvalue 0. The functions of a UAM are written in a root
// w = sqrt(k) and are even in w (its sign never matters):
//   C(t) = cosh(t w),  S(t) = sinh(t w) / w,  k S(t) = w sinh(t w),
//   R(a) = sinh(a w) / sinh(w / 2),  R'(a) = w cosh(a w) / sinh(w / 2)   (uam-mid, motion.hpp);
// a SAM's is exp(t l) at an eigenvalue l of L. Where |t w| <= kSeriesReach the divided
// differences (and values) are power series with no cancellation, beyond it the direct
// quotients lose at most a digit.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "solver/thresholds.hpp"
#include "solver/types.hpp"

namespace uam::hyperbolic {

/// f(k) and f[k, 0] = (f(k) - f(0)) / k.
struct Lifted {
  cplx value;
  cplx over_node;
};

/// arccosh z with Re >= 0 (the principal branch, cut (-inf, -1] excluded by the caller): on
/// [1, inf) in the log1p form accurate near 1, on [-1, 1) i acos z, elsewhere std::acosh.
inline cplx principal_acosh(cplx z) {
  if (z.imag() == 0.0) {
    const double x = z.real();
    if (x >= 1.0) {
      const double e = x - 1.0;
      return std::log1p(e + std::sqrt(e * (2.0 + e)));
    }
    if (x >= -1.0) return cplx(0.0, std::acos(x));
  }
  return std::acosh(z);
}

/// Up to this |z| the series below are summed (thresholds::kHyperbolicSeriesReach), with
/// kSeriesTerms terms.
inline constexpr double kSeriesReach = thresholds::kHyperbolicSeriesReach;
inline constexpr int kSeriesTerms = thresholds::kHyperbolicSeriesTerms;

namespace detail {
// c_j = 1 / (2j + offset)!, j < kSeriesTerms.
constexpr std::array<double, kSeriesTerms> even_coefficients(int offset) {
  std::array<double, kSeriesTerms> c{};
  double factorial = 1.0;
  for (int i = 2; i <= offset; ++i) factorial *= i;
  for (int j = 0; j < kSeriesTerms; ++j) {
    c[j] = 1.0 / factorial;
    factorial *= double(2 * j + offset + 1) * double(2 * j + offset + 2);
  }
  return c;
}
inline constexpr std::array<double, kSeriesTerms> kCoshExcess = even_coefficients(2);
inline constexpr std::array<double, kSeriesTerms> kSinhcExcess = even_coefficients(3);
}  // namespace detail

/// 1 / z as conj(z) / (re^2 + im^2) where that square is a normal double (|z| between ~1e-154
/// and ~1e154: no under- or overflow, a few ulps like the library's), else the library's
/// division (whose scaling and Inf/NaN cases cost a call per quotient).
inline cplx reciprocal(cplx z) {
  const double n = z.real() * z.real() + z.imag() * z.imag();
  if (n >= std::numeric_limits<double>::min() && n <= std::numeric_limits<double>::max()) {
    const double inv = 1.0 / n;
    return {z.real() * inv, -z.imag() * inv};
  }
  return 1.0 / z;
}

namespace detail {
// sum_j c_j u^j, |u| <= kSeriesReach^2 = 4, with the terms the size of u needs: the last one
// dropped, u^n / (2n + 2)!, is below eps / 8 of the first (n = 8 for |u| <= 1/4, 10 for |u| <= 1,
// 12 for |u| <= 4). It is summed as E(u^2) + u O(u^2) (even and odd coefficients): two independent
// Horner chains of half the length, so the sum's latency (the cost of an evaluation) halves. A real
// u (u = t^2 k at a real eigenvalue k of the generator: w real or imaginary) is summed in real
// arithmetic. Both are forced inline: these header functions are emitted in every file that
// uses them, the linker keeps one copy of each, and a copy that calls horner out of line made
// the generic uam-rest evaluation a third slower (48 -> 64 ns).
template <class T>
[[gnu::always_inline]] inline T horner_split(const std::array<double, kSeriesTerms>& c, int n,
                                             T u) {
  const T v = u * u;
  const int last_even = (n - 1) & ~1, last_odd = (n - 2) | 1;
  T even = c[last_even], odd = c[last_odd];
  for (int j = last_even - 2; j >= 0; j -= 2) even = even * v + c[j];
  for (int j = last_odd - 2; j >= 1; j -= 2) odd = odd * v + c[j];
  return even + u * odd;
}
[[gnu::always_inline]] inline cplx horner(const std::array<double, kSeriesTerms>& c, cplx u) {
  const double s = l1_size(u);
  const int n = s <= 0.25 ? 8 : s <= 1.0 ? 10 : kSeriesTerms;
  if (u.imag() == 0.0) return horner_split<double>(c, n, u.real());
  return horner_split<cplx>(c, n, u);
}
}  // namespace detail

/// gamma(z) = (cosh z - 1) / z^2 = sum z^2j / (2j + 2)!  (1/2 at 0).
inline cplx cosh_excess(cplx z) {
  if (l1_size(z) <= kSeriesReach) return detail::horner(detail::kCoshExcess, z * z);
  return (std::cosh(z) - 1.0) * reciprocal(z * z);
}
/// sigma(z) = (sinh z / z - 1) / z^2 = sum z^2j / (2j + 3)!  (1/6 at 0).
inline cplx sinhc_excess(cplx z) {
  if (l1_size(z) <= kSeriesReach) return detail::horner(detail::kSinhcExcess, z * z);
  return (std::sinh(z) * reciprocal(z) - 1.0) * reciprocal(z * z);
}
/// sinh z / z (1 at 0).
inline cplx sinhc(cplx z) {
  if (l1_size(z) <= kSeriesReach) return 1.0 + z * z * detail::horner(detail::kSinhcExcess, z * z);
  return std::sinh(z) * reciprocal(z);
}

/// exp(t l) and (exp(t l) - 1) / l = t (e^z - 1) / z, z = t l = x + i y. Near 0, from
///   e^z - 1 = expm1(x) cos y - 2 sin^2(y / 2) + i e^x sin y,
/// with cos y = 1 - 2 s^2 and sin y = 2 s c (s, c: sine and cosine of y / 2): free of
/// cancellation, one expm1 and one sine-cosine pair (no complex exp, no series).
inline Lifted exp_lifted(cplx l, double t) {
  const cplx z = t * l;
  if (l1_size(z) <= kSeriesReach) {
    const double em = std::expm1(z.real());
    const double s = std::sin(0.5 * z.imag()), c = std::cos(0.5 * z.imag()), s2 = 2.0 * s * s;
    const cplx e_minus_1(em * (1.0 - s2) - s2, (em + 1.0) * 2.0 * s * c);
    return {1.0 + e_minus_1, z == 0.0 ? cplx(t) : t * e_minus_1 * reciprocal(z)};
  }
  const cplx e = std::exp(z);
  return {e, (e - 1.0) / l};
}

/// C(t) = cosh(t w) and (C - 1) / w^2 = t^2 gamma(t w). (`value` - 1 is w^2 `over_node`, the
/// form uniform_frames needs: its three-term recurrence amplifies the error of C(h) - I.)
/// Beyond the series reach both come from one cosh(z) (cosh_excess's quotient). cosh_excess and
/// sinhc_excess keep bodies of their own, so that R(a), which calls them in its series, computes
/// only the one it needs (docs/performance.md).
inline Lifted cosh_lifted(cplx w, double t) {
  const cplx z = t * w;
  if (l1_size(z) <= kSeriesReach) {
    const cplx g = t * t * detail::horner(detail::kCoshExcess, z * z);
    return {1.0 + w * w * g, g};
  }
  const cplx c = std::cosh(z);
  return {c, t * t * (c - 1.0) * reciprocal(z * z)};
}
/// S(t) = sinh(t w) / w and (S - t) / w^2 = t^3 sigma(t w); beyond the series reach both from
/// one sinh(z) (sinhc_excess's quotient).
inline Lifted sinhc_lifted(cplx w, double t) {
  const cplx z = t * w;
  if (l1_size(z) <= kSeriesReach) {
    const cplx sigma = detail::horner(detail::kSinhcExcess, z * z);
    return {t * (1.0 + z * z * sigma), t * t * t * sigma};
  }
  const cplx sinhc_z = std::sinh(z) * reciprocal(z);
  return {t * sinhc_z, t * t * t * (sinhc_z - 1.0) * reciprocal(z * z)};
}
/// k S(t) = w sinh(t w) and its quotient by k, S(t) (k S vanishes at k = 0).
inline Lifted k_sinhc_lifted(cplx w, double t) {
  const cplx s = t * sinhc(t * w);
  return {w * w * s, s};
}

/// Beyond this real part of w, sinh(w / 2) and sinh(a w) are formed from e^{-w}
/// (thresholds::kHyperbolicExponentialForm).
inline constexpr double kExponentialForm = thresholds::kHyperbolicExponentialForm;

/// What R(a) and R'(a) need of a root w, whatever a: computed once per motion.
struct RatioRoot {
  cplx w, w2, inv_w2;       // Re w >= 0
  bool series = true;       // |w| <= kSeriesReach
  cplx quarter_sigma_half;  // sigma(w / 2) / 4
  cplx inv_sinhc_half;      // 1 / sinhc(w / 2)
  cplx inv_sinh_half;       // 1 / sinh(w / 2), Re w <= kExponentialForm
};

inline RatioRoot ratio_root(cplx w) {
  RatioRoot r;
  r.w = w.real() < 0.0 ? -w : w;
  r.w2 = r.w * r.w;
  r.series = l1_size(r.w) <= kSeriesReach;
  if (r.series) {
    const cplx sigma_half = sinhc_excess(0.5 * r.w);  // sinhc(w / 2) = 1 + (w / 2)^2 sigma
    r.quarter_sigma_half = 0.25 * sigma_half;
    r.inv_sinhc_half = reciprocal(1.0 + r.w2 * r.quarter_sigma_half);
  } else {
    r.inv_w2 = reciprocal(r.w2);
    if (r.w.real() <= kExponentialForm) r.inv_sinh_half = reciprocal(std::sinh(0.5 * r.w));
  }
  return r;
}

/// R(a) = sinh(a w) / sinh(w / 2) (2a at w = 0, |R| <= 1 for |a| <= 1/2) and
/// (R - 2a) / w^2 = 2a (a^2 sigma(a w) - sigma(w / 2) / 4) / sinhc(w / 2) near 0.
/// Exact at the poses' times a = 0, +-1/2: R = 2a, (R - 2a) / w^2 = 0 (so A(1/2) = Gm and
/// A(1) = G1 up to the spectral sum's rounding).
inline Lifted ratio_lifted(double a, const RatioRoot& r) {
  if (a == 0.0 || std::abs(a) == 0.5) return {2.0 * a, 0.0};
  if (r.series) {
    const cplx g =
        2.0 * a * (a * a * sinhc_excess(a * r.w) - r.quarter_sigma_half) * r.inv_sinhc_half;
    return {2.0 * a + r.w2 * g, g};
  }
  cplx v;
  if (r.w.real() <= kExponentialForm) {
    v = std::sinh(a * r.w) * r.inv_sinh_half;
  } else {
    const double b = std::abs(a);
    v = std::exp((b - 0.5) * r.w) * (1.0 - std::exp(-2.0 * b * r.w)) / (1.0 - std::exp(-r.w));
    if (a < 0.0) v = -v;
  }
  return {v, (v - 2.0 * a) * r.inv_w2};
}

/// R'(a) = w cosh(a w) / sinh(w / 2) (2 at w = 0) and (R' - 2) / w^2 =
/// 2 (a^2 gamma(a w) - sigma(w / 2) / 4) / sinhc(w / 2) near 0.
inline Lifted ratio_derivative_lifted(double a, const RatioRoot& r) {
  if (r.series) {
    const cplx gamma_term = a == 0.0 ? cplx(0.0) : a * a * cosh_excess(a * r.w);
    const cplx g = 2.0 * (gamma_term - r.quarter_sigma_half) * r.inv_sinhc_half;
    return {2.0 + r.w2 * g, g};
  }
  cplx v;
  if (r.w.real() <= kExponentialForm) {
    v = r.w * std::cosh(a * r.w) * r.inv_sinh_half;
  } else {
    const double b = std::abs(a);
    v = r.w * std::exp((b - 0.5) * r.w) * (1.0 + std::exp(-2.0 * b * r.w)) / (1.0 - std::exp(-r.w));
  }
  return {v, (v - 2.0) * r.inv_w2};
}

}  // namespace uam::hyperbolic
