#include "solver/mittag_leffler.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "solver/taylor_series.hpp"
#include "solver/thresholds.hpp"

namespace uam::mittag_leffler {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// The power series is summed while |x|^(1/n) <= kSeriesReach: its terms peak near e^4 / n times
// the sum of their sizes there, losing at most two digits, as the n exponentials of the
// roots-of-unity form do at the same size; beyond it the exponentials lose none of theirs.
constexpr double kSeriesReach = 4.0;
// Terms of the series up to x^j / (n j)! with n j <= kSeriesDegree: at |x| = 4^n the first one
// left out is below 4^85 / 85! ~ 1e-77 (the sum is at least about 1e-2 there).
constexpr int kSeriesDegree = 84;
// The continuation of the inverse takes a step when Newton converges to kStepTolerance (relative)
// and lands within kPredictorAgreement of the step from the Euler predictor: a corrector that
// moves further may have left the branch.
constexpr double kStepTolerance = 1e-13;
constexpr double kPredictorAgreement = 0.25;
constexpr int kMaxContinuationSteps = 20000;
// Steps shrink by 4 at each rejection: 40 in a row (a step 1e-24 of the last accepted one) only
// happen at a critical value on the path, where the branch ends.
constexpr int kMaxRejectedSteps = 40;
// The Taylor coefficients of the inverse come from kCauchyPoints values on a circle of
// kCauchyRadius times its convergence radius: aliasing leaves 0.5^128 relative, rounding eps 2^k
// in the k-th coefficient, which the divided differences weigh by at most 2^-k.
constexpr int kCauchyPoints = 128;
constexpr double kCauchyRadius = 0.5;

double series_reach(int n) { return std::pow(kSeriesReach, n); }

// 1 / (n j)! for j = 0 .. kSeriesDegree / n.
const std::vector<double>& inverse_factorials(int n) {
  static const std::array<std::vector<double>, kMaxOrder + 1> table = [] {
    std::array<std::vector<double>, kMaxOrder + 1> t;
    for (int order = 1; order <= kMaxOrder; ++order) {
      double c = 1.0;
      t[order].push_back(c);
      for (int j = 1; order * j <= kSeriesDegree; ++j) {
        for (int i = order * (j - 1) + 1; i <= order * j; ++i) c /= double(i);
        t[order].push_back(c);
      }
    }
    return t;
  }();
  return table[n];
}

// The n-th roots of unity w^k = exp(2 pi i k / n), w^0 = 1 exactly.
cplx unit_root(int n, int k) { return k == 0 ? cplx(1.0) : std::polar(1.0, 2.0 * kPi * k / n); }

// The continuation of a root of F_n(x) = z from (z_from, x_from) along the segment to z_to
// (Euler predictor, Newton corrector, steps halved where the corrector strays), then polished.
std::optional<cplx> follow(int n, cplx z_from, cplx x_from, cplx z_to) {
  cplx x = x_from, at = z_from;
  double s = 0.0, ds = std::min(1.0, 0.5 / std::max(std::abs(z_to - z_from), 1e-300));
  int rejected = 0;
  for (int steps = 0; s < 1.0; ++steps) {
    if (steps > kMaxContinuationSteps) return std::nullopt;
    const double s1 = std::min(1.0, s + ds);
    const cplx target = s1 == 1.0 ? z_to : z_from + s1 * (z_to - z_from);
    const cplx predicted = x + (target - at) / derivatives(n, x).first;
    cplx xi = predicted;
    bool converged = false;
    for (int it = 0; it < 8 && !converged; ++it) {
      const Derivatives d = derivatives(n, xi);
      const cplx step = (d.value - target) / d.first;
      xi -= step;
      if (!std::isfinite(xi.real()) || !std::isfinite(xi.imag())) break;
      converged = std::abs(step) <= kStepTolerance * std::max(1.0, std::abs(xi));
    }
    const double tolerance =
        kPredictorAgreement * std::abs(xi - x) + kStepTolerance * std::max(1.0, std::abs(x));
    if (converged && std::abs(xi - predicted) <= tolerance) {
      x = xi, at = target, s = s1;
      ds *= 2.0;
      rejected = 0;
    } else {
      ds *= 0.25;
      if (++rejected > kMaxRejectedSteps) return std::nullopt;
    }
  }
  for (int it = 0; it < 4; ++it) {
    const Derivatives d = derivatives(n, x);
    const cplx step = (d.value - z_to) / d.first;
    if (!std::isfinite(step.real()) || !std::isfinite(step.imag())) break;
    x -= step;
    if (std::abs(step) <= 2.0 * thresholds::kEps * std::abs(x)) break;
  }
  return x;
}

// The real root of F_n(x) = z in [lo, hi], where F_n increases (or decreases, `increasing`
// false) from below z to above it: Newton safeguarded by bisection.
double monotone_root(int n, double z, double lo, double hi, double x, bool increasing) {
  for (int it = 0; it < 400; ++it) {
    const Derivatives d = derivatives(n, x);
    const double g = d.value.real() - z;
    if (g == 0.0) return x;
    if ((g < 0.0) == increasing)
      lo = x;
    else
      hi = x;
    double next = x - g / d.first.real();
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 2.0 * thresholds::kEps * std::abs(x) ||
        hi - lo <= 2.0 * thresholds::kEps * std::max(std::abs(lo), std::abs(hi)))
      return next;
    x = next;
  }
  return x;
}

// F_n(-s^n) along the negative axis, as a function of s >= 0.
double on_negative_axis(int n, double s) { return derivatives(n, -std::pow(s, n)).value.real(); }
double slope_on_negative_axis(int n, double s) {
  return derivatives(n, -std::pow(s, n)).first.real();
}

// s at a sign change of F_n' in (a, b) along the negative axis, by bisection.
double critical_between(int n, double a, double b) {
  const bool rising_at_a = slope_on_negative_axis(n, a) > 0.0;
  for (int it = 0; it < 200 && b - a > 2.0 * thresholds::kEps * b; ++it) {
    const double mid = 0.5 * (a + b);
    if ((slope_on_negative_axis(n, mid) > 0.0) == rising_at_a)
      a = mid;
    else
      b = mid;
  }
  return 0.5 * (a + b);
}

// The oscillation of F_n(-s^n): the two dominant exponentials exp(s e^(+-i pi/n)) turn at the
// rate sin(pi / n) in s; a scan step of 1/32 of that period cannot step over a critical point.
double scan_step(int n) { return 2.0 * kPi / std::sin(kPi / n) / 32.0; }

// The critical points s_i of F_n(-s^n), s_0 = 0 first (value 1), up to where F_n leaves double
// range (s cos(pi / n) ~ 700), with their values.
struct Extrema {
  std::vector<double> s, value;
};

const Extrema& extrema(int n) {
  static const std::array<Extrema, kMaxOrder + 1> table = [] {
    std::array<Extrema, kMaxOrder + 1> t;
    for (int order = 3; order <= kMaxOrder; ++order) {
      Extrema& e = t[order];
      e.s.push_back(0.0);
      e.value.push_back(1.0);
      const double step = scan_step(order), last = 690.0 / std::cos(kPi / order);
      double a = 0.0, slope_a = -1.0;  // F_n' > 0 just below 0 in x: F_n(-s^n) falls in s
      for (double b = step; b < last; b += step) {
        const double slope_b = -slope_on_negative_axis(order, b);
        if ((slope_a > 0.0) != (slope_b > 0.0)) {
          const double s = critical_between(order, a, b);
          e.s.push_back(s);
          e.value.push_back(on_negative_axis(order, s));
        }
        a = b, slope_a = slope_b;
      }
    }
    return t;
  }();
  return table[n];
}

}  // namespace

Derivatives derivatives(int n, cplx x) {
  Derivatives out;
  if (std::abs(x) <= series_reach(n)) {
    // Horner for P, P' and P'' / 2 together.
    const std::vector<double>& c = inverse_factorials(n);
    cplx p = c.back(), d1 = 0.0, d2 = 0.0;
    for (int j = static_cast<int>(c.size()) - 2; j >= 0; --j) {
      d2 = d2 * x + d1;
      d1 = d1 * x + p;
      p = p * x + c[j];
    }
    out = {p, d1, 2.0 * d2};
  } else {
    // F = S0, dF/dx = S1 / (n y^(n-1)), d2F/dx2 = (S2 - (n - 1) S1 / y) / (n y^(n-1))^2 with
    // Sm = (1/n) sum_k w^(mk) exp(w^k y) (dSm/dy = Sm+1, dy/dx = 1 / (n y^(n-1))).
    const cplx y = std::pow(x, 1.0 / n);
    cplx s0 = 0.0, s1 = 0.0, s2 = 0.0;
    for (int k = 0; k < n; ++k) {
      const cplx w = unit_root(n, k), e = std::exp(w * y);
      s0 += e, s1 += w * e, s2 += w * w * e;
    }
    s0 /= double(n), s1 /= double(n), s2 /= double(n);
    cplx q = double(n);
    for (int k = 1; k < n; ++k) q *= y;
    out = {s0, s1 / q, (s2 - double(n - 1) * s1 / y) / (q * q)};
  }
  if (x.imag() == 0.0) {
    out.value = out.value.real(), out.first = out.first.real(), out.second = out.second.real();
  }
  return out;
}

CriticalPoint first_critical_point(int n) {
  static const std::array<CriticalPoint, kMaxOrder + 1> table = [] {
    std::array<CriticalPoint, kMaxOrder + 1> t{};
    t[1] = {-kInf, 0.0};
    for (int order = 2; order <= kMaxOrder; ++order) {
      const double step = scan_step(order);
      double a = 0.0, b = step;
      while (slope_on_negative_axis(order, b) > 0.0) a = b, b += step;
      const double s = critical_between(order, a, b);
      t[order] = {-std::pow(s, order), on_negative_axis(order, s)};
    }
    return t;
  }();
  return table[n];
}

std::optional<cplx> principal_inverse(int n, cplx z) {
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return std::nullopt;
  if (n == 1) {
    if (z.imag() == 0.0) {
      if (z.real() <= 0.0) return std::nullopt;
      return std::log(z.real());
    }
    return std::log(z);
  }
  if (z.imag() < 0.0) {
    // F_n is real on the real axis: the branch is symmetric, F_n^-1(conj z) = conj F_n^-1(z).
    const std::optional<cplx> up = principal_inverse(n, std::conj(z));
    if (!up) return std::nullopt;
    return std::conj(*up);
  }
  if (z.imag() > 0.0) return follow(n, 1.0, 0.0, z);
  const double r = z.real();
  if (r == 1.0) return 0.0;
  if (r > 1.0) {
    // F_n increases on [0, inf) from 1; bracket z, start from the series' first term or from
    // the dominant exponential, F_n(x) ~ exp(x^(1/n)) / n.
    double hi = 1.0;
    while (derivatives(n, hi).value.real() < r) {
      hi *= 2.0;
      if (!std::isfinite(hi)) return std::nullopt;
    }
    double start = r < 2.0 ? (r - 1.0) / inverse_factorials(n)[1] : std::pow(std::log(n * r), n);
    start = std::clamp(start, 0.0, hi);
    return monotone_root(n, r, 0.0, hi, start, true);
  }
  const CriticalPoint c = first_critical_point(n);
  if (r <= c.value) return std::nullopt;
  // F_n increases on (x_c, 0] from lambda_c to 1.
  return monotone_root(n, r, c.x, 0.0, std::max(c.x, (r - 1.0) / inverse_factorials(n)[1]), true);
}

std::optional<RealRoot> nearest_real_root(int n, double z) {
  if (n < 3 || !std::isfinite(z) || z > first_critical_point(n).value) return std::nullopt;
  const Extrema& e = extrema(n);
  for (std::size_t i = 1; i + 1 < e.s.size(); ++i) {
    const double a = e.value[i], b = e.value[i + 1];
    if (z < std::min(a, b) || z > std::max(a, b)) continue;
    // F_n(-s^n) is monotone in s on [s_i, s_i+1]: bisection in s.
    double lo = e.s[i], hi = e.s[i + 1];
    const bool falling = b < a;  // in s
    for (int it = 0; it < 200 && hi - lo > 2.0 * thresholds::kEps * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      if ((on_negative_axis(n, mid) > z) == falling)
        lo = mid;
      else
        hi = mid;
    }
    const double s = 0.5 * (lo + hi);
    return RealRoot{-std::pow(s, n), std::min(std::abs(z - a), std::abs(z - b))};
  }
  return std::nullopt;
}

// ---- d^m/dt^m F_n(t^n u) ---------------------------------------------------------------------

namespace {

// The series coefficients a_j of d^m/dt^m F_n(t^n u) = sum_{n j >= m} t^(n j - m) u^j /
// (n j - m)!, j = 0 .. count - 1.
void series_coefficients(int n, double t, int m, int count, cplx* out) {
  const int j0 = (m + n - 1) / n;
  for (int j = 0; j < std::min(j0, count); ++j) out[j] = 0.0;
  if (j0 >= count) return;
  int e = n * j0 - m;  // the power of t, and the factorial's argument
  double a = std::pow(t, e);
  for (int i = 2; i <= e; ++i) a /= double(i);
  const double tn = std::pow(t, n);
  for (int j = j0; j < count; ++j) {
    out[j] = a;
    a *= tn;
    for (int i = e + 1; i <= e + n; ++i) a /= double(i);
    e += n;
  }
}

}  // namespace

cplx MittagLefflerKernel::value(cplx u) const {
  const double tn = std::pow(std::abs(t_), n_);
  if (tn * std::abs(u) <= series_reach(n_)) {
    std::array<cplx, kSeriesDegree + 2> a;
    const int count = kSeriesDegree / n_ + 2;
    series_coefficients(n_, t_, m_, count, a.data());
    cplx sum = 0.0;
    for (int j = count - 1; j >= 0; --j) sum = sum * u + a[j];
    return u.imag() == 0.0 ? cplx(sum.real()) : sum;
  }
  const cplx r = std::pow(u, 1.0 / n_);
  cplx sum = 0.0;
  for (int k = 0; k < n_; ++k) {
    const cplx w = unit_root(n_, k) * r;
    cplx term = std::exp(t_ * w);
    for (int i = 0; i < m_; ++i) term *= w;
    for (int i = 0; i > m_; --i) term /= w;
    sum += term;
  }
  sum /= double(n_);
  return u.imag() == 0.0 ? cplx(sum.real()) : sum;
}

// Entire in u, but the Taylor coefficients away from 0 come from u^(1/n), singular at 0; near 0
// (|t^n u| within the series' reach) the series about 0 itself is used.
double MittagLefflerKernel::cluster_radius(cplx u) const {
  const double tn = std::pow(std::abs(t_), n_);
  if (tn == 0.0) return kInf;
  return std::max(std::abs(u), 1.0 / tn);
}

TaylorCentre MittagLefflerKernel::centre(cplx mean, double spread) const {
  const double tn = std::pow(std::abs(t_), n_);
  if (tn * (std::abs(mean) + spread) <= series_reach(n_))
    return {cplx(0.0), tn == 0.0 ? kInf : 2.0 * series_reach(n_) / tn};
  return {mean, std::abs(mean)};
}

void MittagLefflerKernel::taylor(cplx c, int order, cplx* out) const {
  if (c == cplx(0.0)) {
    series_coefficients(n_, t_, m_, order + 1, out);
    return;
  }
  const TaylorSeries r = pow(TaylorSeries::variable(order, c), 1.0 / n_);
  TaylorSeries sum(order, 0.0);
  for (int k = 0; k < n_; ++k) {
    const TaylorSeries w = unit_root(n_, k) * r;
    TaylorSeries term = exp(t_ * w);
    for (int i = 0; i < m_; ++i) term = term * w;
    for (int i = 0; i > m_; --i) term = term / w;
    sum = sum + term;
  }
  for (int k = 0; k <= order; ++k) out[k] = sum[k] / double(n_);
}

// ---- F_n^-1 ------------------------------------------------------------------------------------

bool MittagLefflerInverseKernel::on_continued_branch(cplx z) const {
  return continued_ && n_ >= 3 && z.imag() == 0.0 && z.real() <= first_critical_point(n_).value;
}

cplx MittagLefflerInverseKernel::value(cplx z) const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (on_continued_branch(z)) {
    const std::optional<RealRoot> root = nearest_real_root(n_, z.real());
    return root ? cplx(root->x) : cplx(kNaN);
  }
  return principal_inverse(n_, z).value_or(cplx(kNaN));
}

double MittagLefflerInverseKernel::cluster_radius(cplx z) const {
  if (on_continued_branch(z)) {
    const std::optional<RealRoot> root = nearest_real_root(n_, z.real());
    return root ? root->reach : 0.0;
  }
  return distance_to_ray(z, first_critical_point(n_).value);
}

TaylorCentre MittagLefflerInverseKernel::centre(cplx mean, double) const {
  return {mean, cluster_radius(mean)};
}

void MittagLefflerInverseKernel::taylor(cplx c, int order, cplx* out) const {
  taylor_in_units(c, order, 1.0, out);
}

void MittagLefflerInverseKernel::taylor_in_units(cplx c, int order, double unit, cplx* out) const {
  // Cauchy's formula a_k = (1 / N) sum_j f(c + r e^(i theta_j)) e^(-i k theta_j) / r^k, the values
  // followed around the circle from f(c) on the branch of c (its disc holds no critical value).
  const cplx x0 = value(c);
  const double r = kCauchyRadius * cluster_radius(c);
  out[0] = x0;
  if (order == 0) return;
  std::array<cplx, kCauchyPoints> f;
  cplx z_prev = c, x_prev = x0;
  for (int j = 0; j < kCauchyPoints; ++j) {
    const cplx z = c + std::polar(r, 2.0 * kPi * j / kCauchyPoints);
    const std::optional<cplx> x = follow(n_, z_prev, x_prev, z);
    f[j] = x.value_or(cplx(std::numeric_limits<double>::quiet_NaN()));
    z_prev = z, x_prev = f[j];
  }
  for (int k = 1; k <= order; ++k) {
    cplx sum = 0.0;
    for (int j = 0; j < kCauchyPoints; ++j)
      sum += f[j] * std::polar(1.0, -2.0 * kPi * double((k * j) % kCauchyPoints) / kCauchyPoints);
    out[k] = sum / double(kCauchyPoints) * std::pow(unit / r, k);
  }
}

}  // namespace uam::mittag_leffler
