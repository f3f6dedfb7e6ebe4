// The eigenvector path's scalar functions (solver/hyperbolic.hpp) against quadruple precision
// (__float128): each value f(k) and divided difference f[k, 0] = (f(k) - f(0)) / k, for roots
// w = sqrt(k) on both sides of the series reach (|w| = 2) and into the exponential form
// (Re w > 64), at the times the motions use.
#include <gtest/gtest.h>
#include <quadmath.h>

#include <cmath>
#include <functional>

#include "solver/hyperbolic.hpp"

namespace uam {
namespace {

using qcplx = __complex128;
using QFunction = std::function<qcplx(qcplx)>;  // of the root w

qcplx to_q(cplx z) {
  qcplx q;
  __real__ q = z.real();
  __imag__ q = z.imag();
  return q;
}
cplx to_d(qcplx q) { return {static_cast<double>(crealq(q)), static_cast<double>(cimagq(q))}; }

// Relative to the quotient's own scale (|f(k)| + |f(0)|) / |k| (the size of the terms it
// differences) or its value, whichever is larger.
constexpr double kTolerance = 1e-13;

const cplx kRoots[] = {{1e-4, 0.0}, {1e-3, 1e-3}, {0.3, 0.2},  {0.0, 1.2}, {1.9, 0.05},
                       {2.05, 0.0}, {0.7, 1.4},   {0.0, 5.0},  {3.0, 4.0}, {10.0, 3.0},
                       {0.0, 3.1},  {70.0, 1.0},  {1.0, -0.5}, {-0.4, 0.9}};

void expect_lifted(hyperbolic::Lifted ours, const QFunction& f, cplx w, const char* what,
                   double param) {
  const qcplx qw = to_q(w), k = qw * qw, f0 = f(to_q(cplx(0.0)));
  // f(0) by the limit w -> 0 is given in closed form by each caller through f at 0.
  const qcplx value = f(qw);
  const qcplx quotient = (value - f0) / k;
  const double value_scale = std::max(1.0, std::abs(to_d(value)));
  EXPECT_LE(std::abs(ours.value - to_d(value)), kTolerance * value_scale)
      << what << "(" << param << ") at w = " << w << ": " << ours.value << " vs " << to_d(value);
  const double quotient_scale = std::max(
      std::abs(to_d(quotient)), (std::abs(to_d(value)) + std::abs(to_d(f0))) / std::abs(to_d(k)));
  EXPECT_LE(std::abs(ours.over_node - to_d(quotient)), kTolerance * quotient_scale)
      << what << "(" << param << ") over node at w = " << w << ": " << ours.over_node << " vs "
      << to_d(quotient);
}

// Quad-precision forms that are exact at w = 0 too.
qcplx q_sinhc(qcplx z) {
  if (crealq(z) == 0 && cimagq(z) == 0) return 1;
  return csinhq(z) / z;
}

TEST(Hyperbolic, CoshSinhcAndKSinhcMatchQuadPrecision) {
  for (cplx w : kRoots)
    for (double t : {0.1, 0.5, 1.0, 2.0}) {
      const __float128 qt = t;
      expect_lifted(
          hyperbolic::cosh_lifted(w, t), [&](qcplx r) { return ccoshq(qt * r); }, w, "cosh", t);
      expect_lifted(
          hyperbolic::sinhc_lifted(w, t), [&](qcplx r) { return qt * q_sinhc(qt * r); }, w, "sinhc",
          t);
      expect_lifted(
          hyperbolic::k_sinhc_lifted(w, t), [&](qcplx r) { return r * r * qt * q_sinhc(qt * r); },
          w, "k sinhc", t);
    }
}

TEST(Hyperbolic, ExpMatchesQuadPrecision) {
  // exp(t l) as a function of the eigenvalue l itself: f[l, 0] = (e^{t l} - 1) / l.
  for (cplx l : kRoots)
    for (double t : {0.1, 0.5, 1.0, -0.7}) {
      if (std::abs(t * l) > 40.0) continue;
      const __float128 qt = t;
      const hyperbolic::Lifted ours = hyperbolic::exp_lifted(l, t);
      const qcplx ql = to_q(l), value = cexpq(qt * ql), quotient = (value - 1) / ql;
      EXPECT_LE(std::abs(ours.value - to_d(value)),
                kTolerance * std::max(1.0, std::abs(to_d(value))))
          << "exp at l = " << l << " t = " << t;
      EXPECT_LE(std::abs(ours.over_node - to_d(quotient)),
                kTolerance *
                    std::max(std::abs(to_d(quotient)), (std::abs(to_d(value)) + 1.0) / std::abs(l)))
          << "exp over node at l = " << l << " t = " << t;
    }
}

TEST(Hyperbolic, SinhRatioAndItsDerivativeMatchQuadPrecision) {
  for (cplx w : kRoots) {
    const hyperbolic::RatioRoot root = hyperbolic::ratio_root(w);
    for (double a : {0.0, 0.1, 0.25, 0.5, -0.3, -0.5, 1.3}) {
      const __float128 qa = a;
      // R(a) = sinh(a w) / sinh(w / 2) = 2a sinhc(a w) / sinhc(w / 2): exact at w = 0.
      expect_lifted(
          hyperbolic::ratio_lifted(a, root),
          [&](qcplx r) { return 2 * qa * q_sinhc(qa * r) / q_sinhc(r / 2); }, w, "R", a);
      expect_lifted(
          hyperbolic::ratio_derivative_lifted(a, root),
          [&](qcplx r) { return 2 * ccoshq(qa * r) / q_sinhc(r / 2); }, w, "R'", a);
    }
  }
}

TEST(Hyperbolic, PrincipalArccoshMatchesQuadPrecisionRelatively) {
  // Relative accuracy near z = 1 (theta ~ sqrt(2 (z - 1))) is what K's small eigenvalues need.
  for (cplx z : {cplx(1.0), cplx(1.0 + 1e-12), cplx(1.0 - 1e-12), cplx(0.3), cplx(-0.99), cplx(5.0),
                 cplx(2.0, 1e-9), cplx(1.0, 1e-10), cplx(-3.0, 0.5), cplx(0.5, -2.0)}) {
    const cplx th = hyperbolic::principal_acosh(z);
    const cplx ref = to_d(cacoshq(to_q(z)));
    EXPECT_GE(th.real(), 0.0) << z;
    EXPECT_LE(std::abs(th - ref), 8.0 * 2.220446049250313e-16 * std::abs(ref))
        << z << ": " << th << " vs " << ref;
  }
}

TEST(Hyperbolic, ReciprocalIsAccurateAtEverySize) {
  // conj(z) / |z|^2 where |z|^2 is normal, the library's division beyond (|z| below ~1e-154 or
  // above ~1e154, where |z|^2 under- or overflows): both within a few ulps of 1 / z.
  for (double size : {1e-300, 1e-160, 1e-154, 1e-150, 1e-3, 1.0, 3.7, 1e150, 1e154, 1e160, 1e300})
    for (cplx dir : {cplx(1.0, 0.0), cplx(0.0, -1.0), cplx(0.6, 0.8), cplx(-1e-9, 1.0)}) {
      const cplx z = size * dir;
      const qcplx ref = 1 / to_q(z);
      const cplx ours = hyperbolic::reciprocal(z);
      ASSERT_TRUE(std::isfinite(ours.real()) && std::isfinite(ours.imag())) << z;
      EXPECT_LE(std::abs(ours - to_d(ref)), 4.0 * 2.220446049250313e-16 * std::abs(to_d(ref)))
          << z << ": " << ours << " vs " << to_d(ref);
    }
}

}  // namespace
}  // namespace uam
