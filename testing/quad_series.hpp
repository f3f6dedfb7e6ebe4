// An independent reference for the tests: the motion's power series evaluated in quadruple
// precision (__float128, 113-bit significand), with none of the solver's machinery:
//   C(t) = sum_k (t^2 K)^k / (2k)!,  S(t) = sum_k t^(2k+1) K^k / (2k+1)!,  A = C + V S,
//   SAM: A(t) = exp(t L) = sum_k (t L)^k / k!  (scaled and squared).
#pragma once

#include <quadmath.h>

#include <array>

#include "solver/types.hpp"

namespace uam::testing {

template <int N>
struct QuadMatrix {
  std::array<std::array<__float128, N>, N> a{};

  static QuadMatrix identity() {
    QuadMatrix m;
    for (int i = 0; i < N; ++i) m.a[i][i] = 1;
    return m;
  }
  static QuadMatrix from(const Eigen::Matrix<double, N, N>& x) {
    QuadMatrix m;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) m.a[i][j] = x(i, j);
    return m;
  }
  Eigen::Matrix<double, N, N> to_double() const {
    Eigen::Matrix<double, N, N> x;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) x(i, j) = static_cast<double>(a[i][j]);
    return x;
  }
  friend QuadMatrix operator*(const QuadMatrix& x, const QuadMatrix& y) {
    QuadMatrix r;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        __float128 s = 0;
        for (int k = 0; k < N; ++k) s += x.a[i][k] * y.a[k][j];
        r.a[i][j] = s;
      }
    return r;
  }
  friend QuadMatrix operator+(QuadMatrix x, const QuadMatrix& y) {
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) x.a[i][j] += y.a[i][j];
    return x;
  }
  friend QuadMatrix operator*(__float128 s, QuadMatrix x) {
    for (auto& row : x.a)
      for (auto& v : row) v *= s;
    return x;
  }
  __float128 max_abs() const {
    __float128 m = 0;
    for (const auto& row : a)
      for (auto v : row) m = fmaxq(m, fabsq(v));
    return m;
  }
};

/// sum_k c_k X^k with c_k = coefficient(k), until the terms fall below 1e-40 of the sum.
template <int N, class Coefficient>
QuadMatrix<N> power_series(const QuadMatrix<N>& x, Coefficient coefficient) {
  QuadMatrix<N> sum = coefficient(0) * QuadMatrix<N>::identity();
  QuadMatrix<N> power = QuadMatrix<N>::identity();
  for (int k = 1; k < 400; ++k) {
    power = power * x;
    const QuadMatrix<N> term = coefficient(k) * power;
    sum = sum + term;
    if (term.max_abs() < static_cast<__float128>(1e-40) * (1 + sum.max_abs()) && k > 4) break;
  }
  return sum;
}

/// A(t) = C(t) + V S(t) of a UAM with local acceleration K and initial velocity V, with the
/// size of its largest intermediate, max(|C|, |V| |S|) (entrywise maxima): the scale that the
/// rounding of any evaluation of A is proportional to.
template <int N>
struct QuadUamPose {
  Eigen::Matrix<double, N, N> pose;
  double intermediate_scale;
};

template <int N>
QuadUamPose<N> quad_uam_pose(const Eigen::Matrix<double, N, N>& k,
                             const Eigen::Matrix<double, N, N>& v, double t) {
  const QuadMatrix<N> kq = QuadMatrix<N>::from(k);
  const __float128 tq = t, t2 = tq * tq;
  const QuadMatrix<N> c = power_series<N>(kq, [&](int n) {
    __float128 r = 1;
    for (int i = 1; i <= n; ++i) r *= t2 / ((2 * i - 1) * (2 * i));
    return r;
  });
  const QuadMatrix<N> s = power_series<N>(kq, [&](int n) {
    __float128 r = tq;
    for (int i = 1; i <= n; ++i) r *= t2 / ((2 * i) * (2 * i + 1));
    return r;
  });
  const QuadMatrix<N> vq = QuadMatrix<N>::from(v);
  const double scale = static_cast<double>(fmaxq(c.max_abs(), vq.max_abs() * s.max_abs() * N));
  return {(c + vq * s).to_double(), scale};
}

/// exp(t L) by scaling (to norm <= 1/2), Taylor series and squaring, in quad precision.
template <int N>
Eigen::Matrix<double, N, N> quad_exp(const Eigen::Matrix<double, N, N>& l, double t) {
  QuadMatrix<N> x = static_cast<__float128>(t) * QuadMatrix<N>::from(l);
  int squarings = 0;
  while (x.max_abs() * N > 0.5) x = static_cast<__float128>(0.5) * x, ++squarings;
  QuadMatrix<N> e = power_series<N>(x, [](int n) {
    __float128 r = 1;
    for (int i = 1; i <= n; ++i) r /= i;
    return r;
  });
  for (int i = 0; i < squarings; ++i) e = e * e;
  return e.to_double();
}

}  // namespace uam::testing
