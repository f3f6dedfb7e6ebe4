// Truncated power series in one complex variable: the Taylor coefficients of a function about a
// centre, propagated through +, *, /, powers and exp. Used only for the Taylor coefficients
// that clustered eigenvalues need (solver/kernels.cpp); cost O(order^2) per operation.
// Coefficients live in a fixed array (no allocation; the order never exceeds
// thresholds::kMaxTaylorOrder), and the inner products multiply complex numbers by hand: the
// operator* of std::complex calls the IEEE-complete __muldc3, which dominated the solve time.
#pragma once

#include <array>

#include "solver/thresholds.hpp"
#include "solver/types.hpp"

namespace uam {

class Jet {
 public:
  /// The series c + 0 eps + ... to `order` (coefficients 0..order).
  Jet(int order, cplx c) : n_(order) {
    for (int k = 1; k <= order; ++k) a_[k] = 0.0;
    a_[0] = c;
  }
  /// The identity centred at `c`: c + eps.
  static Jet variable(int order, cplx c) {
    Jet j(order, c);
    if (order >= 1) j.a_[1] = 1.0;
    return j;
  }

  int order() const { return n_; }
  cplx operator[](int k) const { return a_[k]; }
  cplx& operator[](int k) { return a_[k]; }

  friend Jet operator+(Jet x, const Jet& y) {
    for (int k = 0; k <= x.order(); ++k) x.a_[k] += y.a_[k];
    return x;
  }
  friend Jet operator-(Jet x, const Jet& y) {
    for (int k = 0; k <= x.order(); ++k) x.a_[k] -= y.a_[k];
    return x;
  }
  friend Jet operator*(cplx s, Jet x) {
    for (int k = 0; k <= x.n_; ++k) x.a_[k] = mul(s, x.a_[k]);
    return x;
  }
  friend Jet operator*(const Jet& x, const Jet& y) {
    Jet r(x.order(), 0.0);
    for (int k = 0; k <= x.order(); ++k) {
      double re = 0.0, im = 0.0;
      for (int i = 0; i <= k; ++i) fma_into(x.a_[i], y.a_[k - i], &re, &im);
      r.a_[k] = cplx(re, im);
    }
    return r;
  }
  /// x / y, requires y[0] != 0.
  friend Jet operator/(const Jet& x, const Jet& y) {
    Jet r(x.order(), 0.0);
    for (int k = 0; k <= x.order(); ++k) {
      double re = 0.0, im = 0.0;
      for (int i = 1; i <= k; ++i) fma_into(y.a_[i], r.a_[k - i], &re, &im);
      r.a_[k] = (x.a_[k] - cplx(re, im)) / y.a_[0];
    }
    return r;
  }
  /// x^alpha with the principal power at x[0] != 0:
  /// k x0 r_k = sum_{i=1..k} (alpha i - (k - i)) x_i r_{k-i}.
  friend Jet pow(const Jet& x, double alpha) {
    Jet r(x.order(), std::pow(x.a_[0], alpha));
    for (int k = 1; k <= x.order(); ++k) {
      double re = 0.0, im = 0.0;
      for (int i = 1; i <= k; ++i) fma_into((alpha * i - (k - i)) * x.a_[i], r.a_[k - i], &re, &im);
      r.a_[k] = cplx(re, im) / (double(k) * x.a_[0]);
    }
    return r;
  }
  /// exp(x): k r_k = sum_{i=1..k} i x_i r_{k-i}.
  friend Jet exp(const Jet& x) {
    Jet r(x.order(), std::exp(x.a_[0]));
    for (int k = 1; k <= x.order(); ++k) {
      double re = 0.0, im = 0.0;
      for (int i = 1; i <= k; ++i) fma_into(double(i) * x.a_[i], r.a_[k - i], &re, &im);
      r.a_[k] = cplx(re, im) / double(k);
    }
    return r;
  }
  /// The antiderivative with constant term c.
  Jet integral(cplx c) const {
    Jet r(order(), c);
    for (int k = 1; k <= order(); ++k) r.a_[k] = a_[k - 1] / double(k);
    return r;
  }

 private:
  static cplx mul(cplx a, cplx b) {
    return cplx(a.real() * b.real() - a.imag() * b.imag(),
                a.real() * b.imag() + a.imag() * b.real());
  }
  // (re, im) += a b, the plain formula (finite inputs: no IEEE infinity recovery needed).
  static void fma_into(cplx a, cplx b, double* re, double* im) {
    *re += a.real() * b.real() - a.imag() * b.imag();
    *im += a.real() * b.imag() + a.imag() * b.real();
  }

  int n_;
  std::array<cplx, thresholds::kMaxTaylorOrder + 1> a_;
};

}  // namespace uam
