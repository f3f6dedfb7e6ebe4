#include "solver/kernels.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "solver/taylor_series.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

// ---- log ---------------------------------------------------------------------------------

cplx LogKernel::value(cplx z) const {
  if (z.imag() == 0.0 && z.real() > 0.0) return std::log(z.real());
  return std::log(z);
}

double LogKernel::cluster_radius(cplx z) const { return distance_to_ray(z, 0.0); }

TaylorCentre LogKernel::centre(cplx mean, double) const {
  return {mean, distance_to_ray(mean, 0.0)};
}

void LogKernel::taylor(cplx c, int order, cplx* out) const {
  out[0] = value(c);
  const cplx inv = 1.0 / c;
  cplx p = inv;  // c^-k
  for (int k = 1; k <= order; ++k, p *= inv) out[k] = (k % 2 == 1 ? 1.0 : -1.0) * p / double(k);
}

void LogKernel::taylor_in_units(cplx c, int order, double unit, cplx* out) const {
  out[0] = value(c);
  const cplx ratio = unit / c;
  cplx p = ratio;  // (u / c)^k
  for (int k = 1; k <= order; ++k, p *= ratio) out[k] = (k % 2 == 1 ? 1.0 : -1.0) * p / double(k);
}

// ---- arccosh^2 -----------------------------------------------------------------------------

cplx AcoshSquaredKernel::value(cplx z) const {
  if (z.imag() == 0.0) {
    const double x = z.real();
    if (x >= 1.0) {
      const double e = x - 1.0;  // acosh(1 + e) = log1p(e + sqrt(e (2 + e))), accurate near 1
      const double th = std::log1p(e + std::sqrt(e * (2.0 + e)));
      return th * th;
    }
    if (x >= -1.0) {
      const double th = std::acos(x);  // acosh(x) = i acos(x) on [-1, 1]
      return -th * th;
    }
  }
  const cplx th = std::acosh(z);
  return th * th;
}

double AcoshSquaredKernel::cluster_radius(cplx z) const { return distance_to_ray(z, -1.0); }

TaylorCentre AcoshSquaredKernel::centre(cplx mean, double spread) const {
  // The series about 1 converges up to the branch point -1 (radius 2). Away from 1 the
  // coefficients come from sqrt(z - 1) sqrt(z + 1), singular at 1 as well: keep 1 outside twice
  // the spread, or expand about 1 itself.
  const double to_one = modulus(mean - 1.0);
  if (to_one <= std::max(thresholds::kAcoshCentreAtOne, 2.0 * spread)) return {cplx(1.0), 2.0};
  return {mean, std::min(distance_to_ray(mean, -1.0), to_one)};
}

void AcoshSquaredKernel::taylor(cplx c, int order, cplx* out) const {
  if (c == cplx(1.0)) {
    // (x^2 - 1) y'' + x y' = 2 at x = 1 gives a_{k+1} = -k^2 a_k / ((2k + 1)(k + 1)), a_1 = 2.
    out[0] = 0.0;
    if (order >= 1) out[1] = 2.0;
    for (int k = 1; k < order; ++k)
      out[k + 1] = -double(k) * k * out[k] / ((2.0 * k + 1) * (k + 1));
    return;
  }
  // theta = acosh z, theta' = 1 / (sqrt(z - 1) sqrt(z + 1)) (principal roots), y = theta^2.
  const TaylorSeries x = TaylorSeries::variable(order, c);
  const TaylorSeries dtheta =
      pow(x - TaylorSeries(order, 1.0), -0.5) * pow(x + TaylorSeries(order, 1.0), -0.5);
  const TaylorSeries theta = dtheta.integral(std::acosh(c));
  const TaylorSeries y = theta * theta;
  for (int k = 0; k <= order; ++k) out[k] = y[k];
}

// ---- exp(t z) ------------------------------------------------------------------------------

cplx ExpKernel::value(cplx z) const {
  if (z.imag() == 0.0) return std::exp(t_ * z.real());
  return std::exp(t_ * z);
}

// Entire: a series about any centre converges; the radius caps |t (z - c)| so that few terms do.
double ExpKernel::cluster_radius(cplx) const {
  return t_ == 0.0 ? kInf : thresholds::kExpSeriesReach / std::abs(t_);
}

TaylorCentre ExpKernel::centre(cplx mean, double) const { return {mean, cluster_radius(mean)}; }

void ExpKernel::taylor(cplx c, int order, cplx* out) const {
  out[0] = value(c);
  for (int k = 1; k <= order; ++k) out[k] = out[k - 1] * (t_ / double(k));
}

// ---- cosh(t sqrt u), sinh(t sqrt u) / sqrt u -------------------------------------------------

namespace {

// Entire in u, but the Taylor coefficients away from 0 come from sqrt(u): singular at 0.
// Near 0 (|t^2 u| small) the series about 0 itself is used.
double entire_sqrt_radius(double t, cplx u) {
  if (t == 0.0) return kInf;
  return std::max(modulus(u), 1.0 / (t * t));
}

TaylorCentre entire_sqrt_centre(double t, cplx mean, double spread) {
  const double t2 = t * t;
  if (t2 * (modulus(mean) + spread) <= thresholds::kEntireSeriesAtZero)
    return {cplx(0.0), t == 0.0 ? kInf : 2.0 * thresholds::kEntireSeriesAtZero / t2};
  return {mean, modulus(mean)};
}

}  // namespace

cplx CoshSqrtKernel::value(cplx u) const {
  if (u.imag() == 0.0) {
    const double x = u.real();
    return x >= 0.0 ? std::cosh(t_ * std::sqrt(x)) : std::cos(t_ * std::sqrt(-x));
  }
  return std::cosh(t_ * std::sqrt(u));
}

double CoshSqrtKernel::cluster_radius(cplx u) const { return entire_sqrt_radius(t_, u); }

TaylorCentre CoshSqrtKernel::centre(cplx mean, double spread) const {
  return entire_sqrt_centre(t_, mean, spread);
}

void CoshSqrtKernel::taylor(cplx c, int order, cplx* out) const {
  if (c == cplx(0.0)) {
    // a_k = t^(2k) / (2k)!
    out[0] = 1.0;
    for (int k = 1; k <= order; ++k) out[k] = out[k - 1] * (t_ * t_ / ((2.0 * k - 1) * (2.0 * k)));
    return;
  }
  const TaylorSeries w = t_ * pow(TaylorSeries::variable(order, c), 0.5);
  const TaylorSeries y = 0.5 * (exp(w) + exp(-1.0 * w));
  for (int k = 0; k <= order; ++k) out[k] = y[k];
}

cplx SinhcSqrtKernel::value(cplx u) const {
  if (u.imag() == 0.0) {
    const double x = u.real();
    if (x == 0.0) return t_;
    const double w = std::sqrt(std::abs(x));
    return x > 0.0 ? std::sinh(t_ * w) / w : std::sin(t_ * w) / w;
  }
  const cplx w = std::sqrt(u);
  return std::sinh(t_ * w) / w;
}

double SinhcSqrtKernel::cluster_radius(cplx u) const { return entire_sqrt_radius(t_, u); }

TaylorCentre SinhcSqrtKernel::centre(cplx mean, double spread) const {
  return entire_sqrt_centre(t_, mean, spread);
}

void SinhcSqrtKernel::taylor(cplx c, int order, cplx* out) const {
  if (c == cplx(0.0)) {
    // a_k = t^(2k+1) / (2k+1)!
    out[0] = t_;
    for (int k = 1; k <= order; ++k) out[k] = out[k - 1] * (t_ * t_ / ((2.0 * k) * (2.0 * k + 1)));
    return;
  }
  const TaylorSeries w = pow(TaylorSeries::variable(order, c), 0.5);
  const TaylorSeries y = (0.5 * (exp(t_ * w) - exp(-t_ * w))) / w;
  for (int k = 0; k <= order; ++k) out[k] = y[k];
}

// ---- sinh(a w) / sinh(b w), w cosh(a w) / sinh(b w), w = sqrt u ------------------------------

namespace {

// Distance from u to the nearest pole -(pi k / b)^2 of the ratio.
double distance_to_ratio_poles(double b, cplx u) {
  const double first = std::numbers::pi * std::numbers::pi / (b * b);
  double best = kInf;
  for (int k = 1; k <= 3; ++k) best = std::min(best, modulus(u + first * k * k));
  return best;
}

}  // namespace

// Beyond this |Re(a w)| sinh(a w) is formed from exponentials (thresholds::kRatioExponentForm).
constexpr double kRatioExponentForm = thresholds::kRatioExponentForm;
// The most terms of the series about 0 that value() sums (|u| max(a^2, b^2) < kRatioSeriesReach).
constexpr int kRatioValueTerms = 12;

// The terms value() sums at x = |u| max(a^2, b^2) < kRatioSeriesReach: term m is below
// x^m / (2m)! of the first (thresholds::kRatioSeriesReach), so the sum stops where x^m <= eps / 8
// (without the factorial: a margin). Nodes equal to rounding (x ~ 1e-16: a shear) take two.
namespace {
int ratio_value_terms(double x) {
  int m = 1;
  for (double p = x; m < kRatioValueTerms && p > thresholds::kEps / 8.0; p *= x) ++m;
  return m;
}
}  // namespace

cplx SinhRatioKernel::series_value(cplx u, double x) const {
  const int terms = ratio_value_terms(x);
  const double* a = series_at_zero(terms - 1);
  if (u.imag() == 0.0) {  // the complex Horner's real part, without its zero products
    double sum = 0.0;
    for (int k = terms - 1; k >= 0; --k) sum = sum * u.real() + a[k];
    return sum;
  }
  cplx sum = 0.0;
  for (int k = terms - 1; k >= 0; --k) sum = sum * u + a[k];
  return sum;
}

namespace {
double real_part(cplx z) { return z.real(); }
double real_part(double x) { return x; }
}  // namespace

template <class T>
T SinhRatioKernel::direct_value(T w, T denominator, T& inv_sinh, bool& inv_sinh_known) const {
  if (std::abs(a_ * real_part(w)) > kRatioExponentForm) {
    // sinh(a w) alone overflows for |a w| > 710 while the ratio, ~ e^((|a| - b) w), may not
    // (extrapolating a UAM whose poses differ in size by 1e200): the exponents are combined,
    // e^(+-a w) e^(-b w), and sinh(a w) has no cancellation at this size.
    const T up = std::exp((a_ - b_) * w), down = std::exp((-a_ - b_) * w);
    return (derivative_ ? w * (up + down) : up - down) / denominator;
  }
  if (!inv_sinh_known) inv_sinh = 2.0 * std::exp(-b_ * w) / denominator, inv_sinh_known = true;
  if (derivative_) return w * std::cosh(a_ * w) * inv_sinh;
  return std::sinh(a_ * w) * inv_sinh;
}

double SinhRatioKernel::oscillating_value(double s, double inv_sin) const {
  return derivative_ ? s * std::cos(a_ * s) * inv_sin : std::sin(a_ * s) * inv_sin;
}

namespace {
// w = sqrt u with Re w >= 0 (Im w >= 0 where Re w = 0). With b > 0, 1 / sinh(b w) = 2 e^(-b w)
// / (1 - e^(-2 b w)) is then free of overflow.
cplx ratio_root(cplx u) {
  cplx w = std::sqrt(u);  // principal: Re w >= 0
  if (w.real() == 0.0 && w.imag() < 0.0) w = -w;
  return w;
}
}  // namespace

cplx SinhRatioKernel::value(cplx u) const {
  const Kernel* self[] = {this};
  cplx out;
  values(self, u, &out);
  return out;
}

void SinhRatioKernel::values(std::span<const Kernel* const> kernels, cplx u, cplx* out) const {
  // Every kernel is a SinhRatioKernel with this b and max(|a|, b) (same_clusters), so x, the
  // root and the denominator are each kernel's own (value() is this for one kernel).
  auto kernel = [&](std::size_t i) { return static_cast<const SinhRatioKernel*>(kernels[i]); };
  // Small |u|: the series about 0 (no cancellation in 1 - e^(-2 b w)).
  const double x = modulus(u) * std::max(a_ * a_, b_ * b_);
  if (x < thresholds::kRatioSeriesReach) {
    for (std::size_t i = 0; i < kernels.size(); ++i) out[i] = kernel(i)->series_value(u, x);
    return;
  }
  if (u.imag() == 0.0) {
    if (u.real() < 0.0) {
      const double s = std::sqrt(-u.real());
      const double inv_sin = 1.0 / std::sin(b_ * s);
      for (std::size_t i = 0; i < kernels.size(); ++i)
        out[i] = kernel(i)->oscillating_value(s, inv_sin);
      return;
    }
    const double w = std::sqrt(u.real());
    const double denominator = 1.0 - std::exp(-2.0 * b_ * w);
    double inv_sinh = 0.0;
    bool known = false;
    for (std::size_t i = 0; i < kernels.size(); ++i)
      out[i] = kernel(i)->direct_value(w, denominator, inv_sinh, known);
    return;
  }
  const cplx w = ratio_root(u);
  const cplx denominator = 1.0 - std::exp(-2.0 * b_ * w);
  cplx inv_sinh;
  bool known = false;
  for (std::size_t i = 0; i < kernels.size(); ++i)
    out[i] = kernel(i)->direct_value(w, denominator, inv_sinh, known);
}

double SinhRatioKernel::cluster_radius(cplx u) const {
  const double t = std::max(std::abs(a_), b_);
  return std::min(entire_sqrt_radius(t, u), distance_to_ratio_poles(b_, u));
}

TaylorCentre SinhRatioKernel::centre(cplx mean, double spread) const {
  // About 0 while the cluster lies well inside the first pole; else about its mean, where the
  // series from sqrt(u) reaches |mean| (and the poles).
  const double t = std::max(std::abs(a_), b_);
  TaylorCentre c = entire_sqrt_centre(t, mean, spread);
  c.radius = std::min(c.radius, distance_to_ratio_poles(b_, c.point));
  if (c.point == cplx(0.0) && modulus(mean) + spread > thresholds::kMaxSeriesRatio * c.radius)
    c = {mean, std::min(modulus(mean), distance_to_ratio_poles(b_, mean))};
  return c;
}

bool SinhRatioKernel::same_clusters(const Kernel& other) const {
  const auto* r = dynamic_cast<const SinhRatioKernel*>(&other);
  return r && r->b_ == b_ && std::max(std::abs(r->a_), r->b_) == std::max(std::abs(a_), b_);
}

namespace {

// x / sinh(x) = sum_k q_k x^(2k) (entire in x^2 up to the poles at x = +-i pi), from
// (sum_k x^(2k) / (2k+1)!) (sum_k q_k x^(2k)) = 1; computed once, in long double so that the
// table is correct to the last bit of its doubles.
const std::array<double, thresholds::kMaxTaylorOrder + 1>& x_over_sinh_series() {
  static const auto table = [] {
    constexpr int n = thresholds::kMaxTaylorOrder;
    std::array<long double, n + 1> s{}, q{};
    long double f = 1.0L;
    for (int k = 0; k <= n; ++k) {
      s[k] = 1.0L / f;  // 1 / (2k+1)!
      f *= (2.0L * k + 2) * (2.0L * k + 3);
    }
    std::array<double, n + 1> out{};
    for (int k = 0; k <= n; ++k) {
      long double v = k == 0 ? 1.0L : 0.0L;
      for (int i = 1; i <= k; ++i) v -= s[i] * q[k - i];
      q[k] = v;  // s_0 = 1
      out[k] = static_cast<double>(v);
    }
    return out;
  }();
  return table;
}

}  // namespace

const double* SinhRatioKernel::series_at_zero(int order) const {
  if (order <= zero_order_) return zero_series_.data();
  // In u = w^2: the numerator sinh(a w) / w = sum a^(2k+1) u^k / (2k+1)! (the derivative's
  // w cosh(a w) / w = sum a^(2k) u^k / (2k)!) times w / sinh(b w) = sum q_k b^(2k-1) u^k, the
  // Cauchy product; each coefficient a sum of independent products (no division, no chain
  // through the previous coefficients, as a series quotient would have).
  const auto& q = x_over_sinh_series();
  std::array<double, thresholds::kMaxTaylorOrder + 1> num, inv;
  double pa = derivative_ ? 1.0 : a_, pb = 1.0 / b_;
  for (int k = 0; k <= order; ++k) {
    num[k] = pa;
    inv[k] = q[k] * pb;
    if (derivative_)
      pa *= a_ * a_ / ((2.0 * k + 1) * (2.0 * k + 2));
    else
      pa *= a_ * a_ / ((2.0 * k + 2) * (2.0 * k + 3));
    pb *= b_ * b_;
  }
  // Each coefficient in four partial sums (i mod 4), so that no chain of additions is longer
  // than a quarter of its terms. With inv reversed (rev[order - k + i] = inv[k - i]), both
  // factors run forward, and sums 0, 1 and 2, 3 advance as pairs of doubles, lane by lane the
  // same operations as four scalar sums.
  using Pair = double __attribute__((vector_size(16)));
  std::array<double, thresholds::kMaxTaylorOrder + 1> rev;
  for (int k = 0; k <= order; ++k) rev[order - k] = inv[k];
  auto load = [](const double* p) {
    Pair v;
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  for (int k = 0; k <= order; ++k) {
    const double* r = rev.data() + (order - k);  // r[i] = inv[k - i]
    Pair s01 = {0.0, 0.0}, s23 = {0.0, 0.0};
    int i = 0;
    for (; i + 3 <= k; i += 4) {
      s01 += load(num.data() + i) * load(r + i);
      s23 += load(num.data() + i + 2) * load(r + i + 2);
    }
    double s0 = s01[0];
    for (; i <= k; ++i) s0 += num[i] * r[i];
    zero_series_[k] = (s0 + s01[1]) + (s23[0] + s23[1]);
  }
  zero_order_ = order;
  return zero_series_.data();
}

void SinhRatioKernel::taylor(cplx c, int order, cplx* out) const {
  if (c == cplx(0.0)) {
    const double* y = series_at_zero(order);
    for (int k = 0; k <= order; ++k) out[k] = y[k];
    return;
  }
  const TaylorSeries w = pow(TaylorSeries::variable(order, c), 0.5);
  if (std::abs(a_ * w[0].real()) > kRatioExponentForm && w[0].real() > 0.0) {
    // As in value(): the exponents combined, so that e^(a w) alone cannot overflow.
    const TaylorSeries up = exp((a_ - b_) * w), down = exp((-a_ - b_) * w);
    const TaylorSeries y = (derivative_ ? w * (up + down) : up - down) /
                           (TaylorSeries(order, 1.0) - exp(-2.0 * b_ * w));
    for (int k = 0; k <= order; ++k) out[k] = y[k];
    return;
  }
  const TaylorSeries den = 0.5 * (exp(b_ * w) - exp(-b_ * w));
  const TaylorSeries num =
      derivative_ ? w * (0.5 * (exp(a_ * w) + exp(-a_ * w))) : 0.5 * (exp(a_ * w) - exp(-a_ * w));
  const TaylorSeries y = num / den;
  for (int k = 0; k <= order; ++k) out[k] = y[k];
}

}  // namespace uam
