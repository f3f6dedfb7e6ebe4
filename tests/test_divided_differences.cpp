// Divided differences of the solver's kernels against quadruple-precision Newton quotients
// (__float128: 34 digits, so quotients over nodes 1e-4 apart keep ~20) and exact confluent
// limits, including nodes on both sides of the clustering threshold.
#include <gtest/gtest.h>
#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "solver/divided_differences.hpp"
#include "solver/thresholds.hpp"

namespace uam {
namespace {

using qcplx = __complex128;

// The kernels again, in quad precision (principal branches, real on the real line).
qcplx q_exp(qcplx z, double t) { return cexpq(static_cast<__float128>(t) * z); }
qcplx q_log(qcplx z) { return clogq(z); }
qcplx q_acosh2(qcplx z) {
  const qcplx th = cacoshq(z);
  return th * th;
}
qcplx q_cosh_sqrt(qcplx u, double t) { return ccoshq(static_cast<__float128>(t) * csqrtq(u)); }

qcplx to_q(cplx z) {
  qcplx q;
  __real__ q = z.real();
  __imag__ q = z.imag();
  return q;
}

// f[z_0..z_k] by the Newton recurrence in quad precision (nodes distinct).
template <class F>
std::vector<cplx> quad_newton(F f, const Spectrum& s) {
  std::vector<qcplx> table(s.size);
  for (int i = 0; i < s.size; ++i) table[i] = f(to_q(s.node[i]));
  std::vector<cplx> out;
  out.push_back(cplx(static_cast<double>(crealq(table[0])), static_cast<double>(cimagq(table[0]))));
  for (int k = 1; k < s.size; ++k) {
    for (int i = s.size - 1; i >= k; --i)
      table[i] = (table[i] - table[i - 1]) / (to_q(s.node[i]) - to_q(s.node[i - k]));
    out.push_back(
        cplx(static_cast<double>(crealq(table[k])), static_cast<double>(cimagq(table[k]))));
  }
  return out;
}

Spectrum nodes(std::initializer_list<cplx> zs, bool pair) {
  Spectrum s;
  for (cplx z : zs) s.node[s.size++] = z;
  s.has_pair = pair;
  return s;
}

// Relative to the largest divided difference of the same order or 1.
template <class F>
void expect_matches_quad(const Kernel& kernel, F f, const Spectrum& s, double tol) {
  const auto ours = newton_coefficients(kernel, s);
  const auto ref = quad_newton(f, s);
  for (int k = 0; k < s.size; ++k)
    EXPECT_LT(std::abs(ours[k] - ref[k]), tol * std::max(1.0, std::abs(ref[k])))
        << "order " << k << " ours " << ours[k] << " quad " << ref[k];
}

// Gaps from far apart to 1e-5, across kClusterFraction: the two evaluation paths join smoothly.
constexpr double kGaps[] = {1.0, 0.3, 0.1, 0.03, 1e-2, 3e-3, 1e-3, 1e-4, 1e-5};
constexpr double kTolerance = 1e-13;

TEST(DividedDifferences, ExpAcrossTheClusterThreshold) {
  for (double t : {0.5, 1.0, -1.3})
    for (double gap : kGaps) {
      const ExpKernel k(t);
      auto f = [t](qcplx z) { return q_exp(z, t); };
      expect_matches_quad(k, f, nodes({0.7, 0.7 + gap, 0.7 + 2.3 * gap, 0.0}, false), kTolerance);
      expect_matches_quad(k, f, nodes({cplx(0.2, gap), cplx(0.2, -gap), 0.2 + gap, 0.0}, true),
                          kTolerance);
    }
}

TEST(DividedDifferences, LogAcrossTheClusterThreshold) {
  const LogKernel k;
  auto f = [](qcplx z) { return q_log(z); };
  for (double gap : kGaps) {
    expect_matches_quad(k, f, nodes({1.0, 1.0 + gap, 1.0 - 0.7 * gap, 3.7}, false), kTolerance);
    expect_matches_quad(
        k, f, nodes({cplx(-0.8, 0.3 + gap), cplx(-0.8, -0.3 - gap), 2.0, 1.0}, true), kTolerance);
    expect_matches_quad(k, f, nodes({cplx(3.0, gap), cplx(3.0, -gap), 3.0 + gap, 1.0}, true),
                        kTolerance);
  }
}

TEST(DividedDifferences, AcoshSquaredAcrossTheClusterThreshold) {
  const AcoshSquaredKernel k;
  auto f = [](qcplx z) { return q_acosh2(z); };
  for (double gap : kGaps) {
    expect_matches_quad(k, f, nodes({1.0 + gap, 1.0 - gap, 1.0}, false), kTolerance);
    expect_matches_quad(k, f, nodes({cplx(0.0, gap), cplx(0.0, -gap), 1.0}, true), kTolerance);
    expect_matches_quad(k, f, nodes({2.5, 2.5 + gap, 2.5 - 0.5 * gap, 1.0}, false), kTolerance);
    expect_matches_quad(k, f, nodes({cplx(-0.9, gap), cplx(-0.9, -gap), 0.5, 1.0}, true),
                        kTolerance);
  }
}

TEST(DividedDifferences, CoshSqrtAcrossTheClusterThreshold) {
  for (double t : {0.25, 1.0, 1.5})
    for (double gap : kGaps) {
      const CoshSqrtKernel k(t);
      auto f = [t](qcplx u) { return q_cosh_sqrt(u, t); };
      expect_matches_quad(k, f, nodes({-2.0, -2.0 + gap, -2.0 - gap, 0.0}, false), kTolerance);
      expect_matches_quad(k, f, nodes({60.0, 60.0 + gap, 60.0 - gap, 0.0}, false), kTolerance);
      expect_matches_quad(k, f, nodes({cplx(-9.0, gap), cplx(-9.0, -gap), 0.0}, true), kTolerance);
    }
}

// Exactly repeated nodes: the confluent limits f[x, x] = f'(x), f[x, x, x] = f''(x) / 2.
TEST(DividedDifferences, RepeatedNodesGiveDerivatives) {
  const ExpKernel e(0.8);
  const auto d = newton_coefficients(e, nodes({2.0, 2.0, 2.0, 2.0}, false));
  const double v = std::exp(1.6);
  EXPECT_NEAR(d[1].real(), 0.8 * v, 1e-15 * v);
  EXPECT_NEAR(d[2].real(), 0.32 * v, 1e-15 * v);
  EXPECT_NEAR(d[3].real(), 0.8 * 0.8 * 0.8 / 6 * v, 1e-15 * v);
  const LogKernel l;
  const auto dl = newton_coefficients(l, nodes({4.0, 4.0, 1.0}, false));
  EXPECT_NEAR(dl[1].real(), 0.25, 1e-16);
  EXPECT_NEAR(dl[2].real(), (0.25 - std::log(4.0) / 3.0) / 3.0, 1e-16);
  const AcoshSquaredKernel a;
  const auto da = newton_coefficients(a, nodes({1.0, 1.0, 1.0}, false));
  EXPECT_NEAR(da[1].real(), 2.0, 1e-15);         // (acosh^2)'(1) = 2
  EXPECT_NEAR(da[2].real(), -1.0 / 3.0, 1e-15);  // (acosh^2)''(1) / 2 = -1/3
}

// A conjugate pair gives real divided differences from the first order on.
TEST(DividedDifferences, ConjugatePairsGiveRealCoefficients) {
  const LogKernel l;
  const auto d = newton_coefficients(l, nodes({cplx(-1.0, 1e-6), cplx(-1.0, -1e-6), 1.0}, true));
  EXPECT_EQ(d[1].imag(), 0.0);
  EXPECT_NEAR(d[1].real(), std::atan2(1e-6, -1.0) / 1e-6, 1e-9);  // arg z / Im z
}

// one_real_cluster, the shear regime's shortcut, gives the very doubles of DividedDifferences
// wherever it answers, on nodes equal to rounding and spread up to the cluster threshold, for
// every kernel; it declines complex and widely spread spectra.
TEST(DividedDifferences, OneRealClusterGivesTheGeneralPathsDoubles) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-4.0, 1.0);
  const ExpKernel e(0.7);
  const CoshSqrtKernel c(1.3);
  const SinhcSqrtKernel sc(0.4);
  const SinhRatioKernel r(0.3, 0.5, false), dr(-0.2, 0.5, true);
  const LogKernel l;
  const AcoshSquaredKernel a;
  const Kernel* kernels[] = {&e, &c, &sc, &r, &dr, &l, &a};
  int answered = 0, declined = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 3 + trial % 2;  // 2D and 3D: the linear block's nodes and the corner
    const double centre = (trial % 3 == 0 ? 0.0 : 1.0) + std::pow(10.0, uniform(rng)) * normal(rng);
    const double spread = trial % 4 == 0 ? thresholds::kEps : std::pow(10.0, 3.0 * uniform(rng));
    Spectrum s;
    for (int i = 0; i < n; ++i)
      s.push_real(centre * (1.0 + spread * normal(rng)) + spread * normal(rng));
    if (trial % 5 == 0) s.node[1] = s.node[0];  // exactly repeated (a Jordan block)
    for (const Kernel* k : kernels) {
      const auto fast = one_real_cluster(*k, s);
      if (!fast) {
        ++declined;
        continue;
      }
      ++answered;
      DividedDifferences dd(*k, s);
      const unsigned corner = 1u << (n - 1);
      for (int j = 0; j + 1 < n; ++j) {
        const unsigned leading = (1u << (j + 1)) - 1u;
        ASSERT_EQ(fast->leading[j], dd.of(leading).real()) << "trial " << trial << " j " << j;
        ASSERT_EQ(fast->with_corner[j], dd.of(leading | corner).real())
            << "trial " << trial << " j " << j;
      }
      ASSERT_EQ(fast->corner, dd.of(corner).real()) << "trial " << trial;
    }
  }
  EXPECT_GT(answered, 4000);
  EXPECT_GT(declined, 4000);
  EXPECT_FALSE(one_real_cluster(e, nodes({0.0, 40.0, -30.0}, false)));
  EXPECT_FALSE(one_real_cluster(e, nodes({cplx(0.1, 1e-9), cplx(0.1, -1e-9), 0.1}, true)));
}

// Kernels with the same clusters share one_real_cluster's offsets: each kernel's differences
// are the doubles it gives alone. R(t), R(t - 1/2) and their derivatives for t in [0, 1] (the
// midpoint UAM's four kernels) say they share; with max(|a|, b) or b different they do not.
TEST(DividedDifferences, KernelsWithTheSameClustersShareTheOffsetsAndKeepTheirDoubles) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(-4.0, 1.0), time(0.0, 1.0);
  int shared = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 3 + trial % 2;
    const double centre = (trial % 3 == 0 ? 0.0 : 1.0) + std::pow(10.0, uniform(rng)) * normal(rng);
    const double spread = trial % 4 == 0 ? thresholds::kEps : std::pow(10.0, 3.0 * uniform(rng));
    Spectrum s;
    for (int i = 0; i < n; ++i)
      s.push_real(centre * (1.0 + spread * normal(rng)) + spread * normal(rng));
    if (trial % 5 == 0) s.node[1] = s.node[0];
    const double t = time(rng);
    const double t0 = t <= 0.5 ? t : t - 0.5, t1 = t <= 0.5 ? t - 0.5 : t - 1.0;
    const SinhRatioKernel r0(t0, 0.5, false), r1(t1, 0.5, false), dr0(t0, 0.5, true),
        dr1(t1, 0.5, true);
    const Kernel* kernels[] = {&r0, &r1, &dr0, &dr1};
    for (const Kernel* k : kernels) {
      ASSERT_TRUE(r0.same_clusters(*k));
      const cplx u(std::pow(10.0, uniform(rng)) * normal(rng), trial % 2 * normal(rng));
      ASSERT_EQ(k->cluster_radius(u), r0.cluster_radius(u));
      const TaylorCentre mine = k->centre(u, spread), theirs = r0.centre(u, spread);
      ASSERT_EQ(mine.point, theirs.point);
      ASSERT_EQ(mine.radius, theirs.radius);
    }
    HomogeneousDifferences together[4];
    if (!one_real_cluster(kernels, s, together)) {
      for (const Kernel* k : kernels) ASSERT_FALSE(one_real_cluster(*k, s)) << "trial " << trial;
      continue;
    }
    ++shared;
    for (int i = 0; i < 4; ++i) {
      const auto alone = one_real_cluster(*kernels[i], s);
      ASSERT_TRUE(alone) << "trial " << trial << " kernel " << i;
      for (int j = 0; j + 1 < n; ++j) {
        ASSERT_EQ(together[i].leading[j], alone->leading[j]) << "trial " << trial << " " << i;
        ASSERT_EQ(together[i].with_corner[j], alone->with_corner[j]) << "trial " << trial;
      }
      ASSERT_EQ(together[i].corner, alone->corner) << "trial " << trial;
    }
  }
  EXPECT_GT(shared, 1000);
  const SinhRatioKernel r(0.3, 0.5, false), later(1.7, 0.5, false), wider(0.3, 0.7, false);
  EXPECT_FALSE(r.same_clusters(later));
  EXPECT_FALSE(r.same_clusters(wider));
  EXPECT_FALSE(r.same_clusters(CoshSqrtKernel(0.3)));
  const Kernel* mixed[] = {&r, &later};
  HomogeneousDifferences out[2];
  EXPECT_FALSE(one_real_cluster(mixed, nodes({0.1, 0.1, 0.1}, false), out));
}

// values() of kernels with the same clusters: each kernel's value(), to the bit, near 0 (the
// series), on and off the real line, and far out (e^(a w) combined with e^(-b w)).
TEST(DividedDifferences, SinhRatioValuesOfSeveralKernelsAreEachKernelsValue) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> size(-8.0, 7.0), time(0.0, 1.0);
  int finite = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // t in [0, 1]: R(t), R(t - 1/2); far out, R(a) and R(-a) (the same max(|a|, b)).
    const bool far = trial % 7 == 0;
    const double t = far ? 1.0 + 1e3 * time(rng) : time(rng);
    const double t0 = far || t <= 0.5 ? t : t - 0.5, t1 = far ? -t : t <= 0.5 ? t - 0.5 : t - 1.0;
    const SinhRatioKernel r0(t0, 0.5, false), r1(t1, 0.5, false), dr0(t0, 0.5, true),
        dr1(t1, 0.5, true);
    const Kernel* kernels[] = {&r0, &r1, &dr0, &dr1};
    const double scale = std::pow(10.0, size(rng));
    const cplx u(scale * normal(rng), trial % 3 == 0 ? 0.0 : scale * normal(rng));
    cplx out[4];
    for (const Kernel* k : kernels) ASSERT_TRUE(r0.same_clusters(*k));
    r0.values(kernels, u, out);
    finite += std::isfinite(out[0].real()) ? 1 : 0;
    for (int i = 0; i < 4; ++i) {
      const cplx alone = kernels[i]->value(u);
      // Far out both may overflow to NaN alike (value()'s callers report that as overflow).
      auto same = [](double a, double b) { return std::isnan(a) ? std::isnan(b) : a == b; };
      ASSERT_TRUE(same(out[i].real(), alone.real())) << "trial " << trial << " kernel " << i;
      ASSERT_TRUE(same(out[i].imag(), alone.imag())) << "trial " << trial << " kernel " << i;
    }
  }
  EXPECT_GT(finite, 15000);
}

// On the real line the ratio is summed in real arithmetic (sin / sin for u < 0): against the
// complex form in quad precision, away from the poles (|sin(b s)| >= 0.1), within 8 eps of the
// rounding its arguments carry, 1 + |a| sqrt|u| + b sqrt|u|, times the size of its parts.
TEST(DividedDifferences, SinhRatioOnTheRealLineMatchesItsQuadPrecisionValue) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> size(-2.0, 3.0), time(-1.0, 1.0);
  int checked = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double a = time(rng), b = 0.5;
    const double u = (trial % 2 == 0 ? -1.0 : 1.0) * std::pow(10.0, size(rng));
    const double s = std::sqrt(std::abs(u));
    if (u < 0.0 && std::abs(std::sin(b * s)) < 0.1) continue;
    for (bool derivative : {false, true}) {
      const SinhRatioKernel r(a, b, derivative);
      const cplx ours = r.value(cplx(u, 0.0));
      const qcplx w = csqrtq(to_q(cplx(u, 0.0)));
      const qcplx qa = static_cast<__float128>(a), qb = static_cast<__float128>(b);
      const qcplx ref =
          derivative ? w * ccoshq(qa * w) / csinhq(qb * w) : csinhq(qa * w) / csinhq(qb * w);
      const double want = static_cast<double>(crealq(ref));
      // The size of the parts: for u < 0 the numerator's (at most 1, or s) over |sin(b s)|.
      const double parts =
          u < 0.0 ? (derivative ? s : 1.0) / std::abs(std::sin(b * s)) : std::abs(want);
      const double error =
          std::abs(ours.real() - want) / (std::max({1.0, std::abs(want), parts}) *
                                          thresholds::kEps * (1.0 + (std::abs(a) + b) * s));
      worst = std::max(worst, error);
      ASSERT_EQ(ours.imag(), 0.0);
      ASSERT_LE(error, 8.0) << "u " << u << " a " << a << " derivative " << derivative << " ours "
                            << ours.real() << " quad " << want;
      ++checked;
    }
  }
  std::printf("worst: %.3g eps\n", worst);
  EXPECT_GT(checked, 30000);
}

}  // namespace
}  // namespace uam
