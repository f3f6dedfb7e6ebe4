// Truncated power series in one complex variable: the Taylor coefficients of a function about a
// centre, propagated through +, *, /, powers and exp. Used only for the Taylor coefficients
// that clustered eigenvalues need (solver/kernels.cpp); cost O(order^2) per operation.
#pragma once

#include <vector>

#include "solver/types.hpp"

namespace uam {

class TaylorSeries {
 public:
  /// The series c + 0 eps + ... to `order` (coefficients 0..order).
  TaylorSeries(int order, cplx c) : a_(order + 1, cplx(0.0)) { a_[0] = c; }
  /// The identity centred at `c`: c + eps.
  static TaylorSeries variable(int order, cplx c) {
    TaylorSeries j(order, c);
    if (order >= 1) j.a_[1] = 1.0;
    return j;
  }

  int order() const { return static_cast<int>(a_.size()) - 1; }
  cplx operator[](int k) const { return a_[k]; }
  cplx& operator[](int k) { return a_[k]; }

  friend TaylorSeries operator+(TaylorSeries x, const TaylorSeries& y) {
    for (int k = 0; k <= x.order(); ++k) x.a_[k] += y.a_[k];
    return x;
  }
  friend TaylorSeries operator-(TaylorSeries x, const TaylorSeries& y) {
    for (int k = 0; k <= x.order(); ++k) x.a_[k] -= y.a_[k];
    return x;
  }
  friend TaylorSeries operator*(cplx s, TaylorSeries x) {
    for (auto& v : x.a_) v *= s;
    return x;
  }
  friend TaylorSeries operator*(const TaylorSeries& x, const TaylorSeries& y) {
    TaylorSeries r(x.order(), 0.0);
    for (int k = 0; k <= x.order(); ++k)
      for (int i = 0; i <= k; ++i) r.a_[k] += x.a_[i] * y.a_[k - i];
    return r;
  }
  /// x / y, requires y[0] != 0.
  friend TaylorSeries operator/(const TaylorSeries& x, const TaylorSeries& y) {
    TaylorSeries r(x.order(), 0.0);
    for (int k = 0; k <= x.order(); ++k) {
      cplx v = x.a_[k];
      for (int i = 1; i <= k; ++i) v -= y.a_[i] * r.a_[k - i];
      r.a_[k] = v / y.a_[0];
    }
    return r;
  }
  /// x^alpha with the principal power at x[0] != 0:
  /// k x0 r_k = sum_{i=1..k} (alpha i - (k - i)) x_i r_{k-i}.
  friend TaylorSeries pow(const TaylorSeries& x, double alpha) {
    TaylorSeries r(x.order(), std::pow(x.a_[0], alpha));
    for (int k = 1; k <= x.order(); ++k) {
      cplx v = 0.0;
      for (int i = 1; i <= k; ++i) v += (alpha * i - (k - i)) * x.a_[i] * r.a_[k - i];
      r.a_[k] = v / (double(k) * x.a_[0]);
    }
    return r;
  }
  /// exp(x): k r_k = sum_{i=1..k} i x_i r_{k-i}.
  friend TaylorSeries exp(const TaylorSeries& x) {
    TaylorSeries r(x.order(), std::exp(x.a_[0]));
    for (int k = 1; k <= x.order(); ++k) {
      cplx v = 0.0;
      for (int i = 1; i <= k; ++i) v += double(i) * x.a_[i] * r.a_[k - i];
      r.a_[k] = v / double(k);
    }
    return r;
  }
  /// The antiderivative with constant term c.
  TaylorSeries integral(cplx c) const {
    TaylorSeries r(order(), c);
    for (int k = 1; k <= order(); ++k) r.a_[k] = a_[k - 1] / double(k);
    return r;
  }

 private:
  std::vector<cplx> a_;
};

}  // namespace uam
