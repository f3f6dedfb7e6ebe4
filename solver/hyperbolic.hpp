// Scalar functions of one eigenvalue that the eigenvector paths (eigen_basis.hpp) apply on the
// diagonal: the principal arccosh of an eigenvalue of G1 or c, and the hyperbolic functions of
// a root w = sqrt(k) of an eigenvalue k of K that build A(t) (motion.hpp, MATH.md):
//   C(t) = cosh(t w),  S(t) = sinh(t w) / w,
//   R(a) = sinh(a w) / sinh(w / 2),  R'(a) = w cosh(a w) / sinh(w / 2)   (uam-mid, t = a).
// All are even in w, so the sign of the root never matters.
#pragma once

#include <cmath>
#include <complex>

#include "solver/types.hpp"

namespace uam::hyperbolic {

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

/// cosh(t w) and sinh(t w) / w (t at w = 0): one complex exponential, or csinh where
/// e^{tw} - e^{-tw} would cancel.
inline void cosh_sinhc(cplx w, double t, cplx* c, cplx* s) {
  if (w == cplx(0.0)) {
    *c = 1.0;
    *s = t;
    return;
  }
  const cplx z = t * w;
  if (std::abs(z.real()) + std::abs(z.imag()) < 0.5) {
    *c = std::cosh(z);
    *s = std::sinh(z) / w;
    return;
  }
  const cplx e = std::exp(z), inv = 1.0 / e;
  *c = 0.5 * (e + inv);
  *s = 0.5 * (e - inv) / w;
}

/// Beyond this real part of w, sinh(w / 2) and sinh(a w) are formed from e^{-w} (no overflow;
/// e^{-32} = 1.3e-14 keeps 1 - e^{-w} free of cancellation). Below it csinh of each is
/// accurate to a few ulps, so their ratio is too, down to w -> 0.
inline constexpr double kExponentialForm = 64.0;

/// R(a) = sinh(a w) / sinh(w / 2) (2a at w = 0), |R| <= 1 for |a| <= 1/2 and Re w >= 0.
inline cplx sinh_ratio(double a, cplx w) {
  if (w.real() < 0.0) w = -w;
  if (w == cplx(0.0)) return 2.0 * a;
  if (w.real() <= kExponentialForm) return std::sinh(a * w) / std::sinh(0.5 * w);
  const double b = std::abs(a);
  const cplx r = std::exp((b - 0.5) * w) * (1.0 - std::exp(-2.0 * b * w)) / (1.0 - std::exp(-w));
  return a < 0.0 ? -r : r;
}

/// R'(a) = w cosh(a w) / sinh(w / 2) (2 at w = 0): the t-derivative of R.
inline cplx sinh_ratio_derivative(double a, cplx w) {
  if (w.real() < 0.0) w = -w;
  if (w == cplx(0.0)) return 2.0;
  if (w.real() <= kExponentialForm) return w * std::cosh(a * w) / std::sinh(0.5 * w);
  const double b = std::abs(a);
  return w * std::exp((b - 0.5) * w) * (1.0 + std::exp(-2.0 * b * w)) / (1.0 - std::exp(-w));
}

}  // namespace uam::hyperbolic
