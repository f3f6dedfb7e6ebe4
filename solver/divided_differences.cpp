#include "solver/divided_differences.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

namespace uam {

namespace {
// Series beyond 2^kSeriesRange are summed in units (thresholds::kSeriesRangeExponent).
constexpr int kSeriesRange = thresholds::kSeriesRangeExponent;

// Nodes in a subset of at most four (a table: without a popcount instruction in the target,
// std::popcount is a library call).
int node_count(unsigned subset) {
  static constexpr int kCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
  return kCount[subset & 15u];
}

// |a - b|, without hypot where both lie on one horizontal line (a real spectrum): the same value.
double distance(cplx a, cplx b) {
  return a.imag() == b.imag() ? std::fabs(a.real() - b.real()) : std::abs(a - b);
}

// The least j with ratio^j <= eps / 8, for eps / 8 < ratio <= kMaxSeriesRatio: ceil(log(eps / 8)
// / log(ratio)), found among the roots (eps / 8)^(1/j), computed once, instead of by a log at
// each series (ratio <= root_j exactly when j >= log(eps / 8) / log(ratio)).
int powers_to_eps(double ratio) {
  static const auto roots = [] {
    std::array<double, thresholds::kMaxTaylorOrder + 1> r{};
    for (int j = 1; j <= thresholds::kMaxTaylorOrder; ++j)
      r[static_cast<std::size_t>(j)] = std::pow(thresholds::kEps / 8.0, 1.0 / j);
    return r;
  }();
  // roots increase with j; ratio <= 1/2 is below root 56 (2^(-55/56) > 1/2).
  const auto at = std::lower_bound(roots.begin() + 1, roots.end(), ratio);
  return static_cast<int>(at - roots.begin());
}

bool cluster_series(const Kernel& f, const Spectrum& s, unsigned members, TaylorCluster* c) {
  cplx mean = 0.0;
  const int count = node_count(members);
  for (int k = 0; k < s.size; ++k)
    if (members >> k & 1u) mean += s.node[k];
  mean /= double(count);
  double spread = 0.0;
  for (int k = 0; k < s.size; ++k)
    if (members >> k & 1u) spread = std::max(spread, distance(s.node[k], mean));
  c->centre = f.centre(mean, spread);
  double reach = 0.0;
  for (int k = 0; k < s.size; ++k)
    if (members >> k & 1u) reach = std::max(reach, distance(s.node[k], c->centre.point));
  const double ratio = reach / c->centre.radius;
  if (!(ratio <= thresholds::kMaxSeriesRatio)) return false;
  c->order = cluster_series_order(count, ratio);
  // Eigenvalues of size 1e43 or 1e-43 (poses whose sizes differ by that much) make d^j and
  // f^(j)(c) / j! ~ c^-j leave double range for j >= 8: then both are taken in units of the
  // radius's power of two.
  c->unit = 1.0;
  int exponent = 0;
  std::frexp(c->centre.radius, &exponent);
  if (std::abs(exponent) * c->order > kSeriesRange && std::isfinite(c->centre.radius) &&
      c->centre.radius > 0.0) {
    c->unit = std::ldexp(1.0, exponent);
    f.taylor_in_units(c->centre.point, c->order, c->unit, c->a.data());
  } else {
    f.taylor(c->centre.point, c->order, c->a.data());
  }
  c->real = c->centre.point.imag() == 0.0;
  for (int j = 0; j <= c->order && c->real; ++j) c->real = c->a[j].imag() == 0.0;
  return true;
}

// The real sum f[S] = sum_j a_(k+j) h_j for k + 1 nodes whose h_0..h_(order - k) are given
// (a[k + j] carries u^(k + j), h[j] u^-j), with the coefficients a of one kernel about c's centre.
double real_series_sum(const TaylorCluster& c, const cplx* a, const double* h, int k) {
  const int jmax = c.order - k;
  double sum = 0.0;
  for (int j = jmax; j >= 0; --j) sum += a[k + j].real() * h[j];
  if (c.unit != 1.0)
    for (int i = 0; i < k; ++i) sum /= c.unit;
  return sum;
}

double real_series_sum(const TaylorCluster& c, const double* h, int k) {
  return real_series_sum(c, c.a.data(), h, k);
}

// The complex sum for the same (hi = 0 where the offsets are real).
cplx complex_series_sum(const TaylorCluster& c, const cplx* a, const double* hr, const double* hi,
                        int k) {
  const int jmax = c.order - k;
  double sr = 0.0, si = 0.0;
  for (int j = jmax; j >= 0; --j) {
    const double ar = a[k + j].real(), ai = a[k + j].imag();
    sr += ar * hr[j] - ai * hi[j];
    si += ar * hi[j] + ai * hr[j];
  }
  cplx sum(sr, si);
  if (c.unit != 1.0)
    for (int i = 0; i < k; ++i) sum /= c.unit;
  return sum;
}

// f[S] = sum_{j >= 0} a_{k+j} h_j(offsets of S from the centre), h_j built node by node:
// h_j(d_1..d_m) = h_j(d_1..d_{m-1}) + d_m h_{j-1}(d_1..d_m), once for every kernel of the
// cluster (a[i]: kernel i's coefficients, real[i]: its centre and coefficients real). Where the
// centre and the subset's offsets are real (a real spectrum about a real centre: the shear
// regime), the h_j are doubles, and a kernel with real coefficients sums in doubles: the same
// sums as the complex ones, whose imaginary parts are all zero, at a quarter of the
// multiplications. The buffers are left uninitialised: only h_0..h_jmax are read.
void from_series(const TaylorCluster& c, const cplx* const* a, const bool* real, int kernels,
                 const Spectrum& s, unsigned subset, int k, cplx* out) {
  const int jmax = c.order - k;
  bool real_offsets = c.centre.point.imag() == 0.0;
  for (int i = 0; i < s.size && real_offsets; ++i)
    if ((subset >> i & 1u) && s.node[i].imag() != 0.0) real_offsets = false;
  double hr[thresholds::kMaxTaylorOrder + 1], hi[thresholds::kMaxTaylorOrder + 1];
  hr[0] = 1.0;
  hi[0] = 0.0;
  bool started = false;
  if (real_offsets) {
    for (int i = 0; i < s.size; ++i) {
      if (!(subset >> i & 1u)) continue;
      const double d = (s.node[i].real() - c.centre.point.real()) / c.unit;
      if (!started) {
        for (int j = 1; j <= jmax; ++j) hr[j] = hr[j - 1] * d;
        started = true;
      } else {
        for (int j = 1; j <= jmax; ++j) hr[j] += d * hr[j - 1];
      }
    }
    bool zeros = false;
    for (int f = 0; f < kernels; ++f) {
      if (real[f]) {
        out[f] = real_series_sum(c, a[f], hr, k);
        continue;
      }
      if (!zeros) std::fill(hi, hi + jmax + 1, 0.0), zeros = true;
      out[f] = complex_series_sum(c, a[f], hr, hi, k);
    }
    return;
  }
  for (int i = 0; i < s.size; ++i) {
    if (!(subset >> i & 1u)) continue;
    const cplx d = (s.node[i] - c.centre.point) / c.unit;
    const double dr = d.real(), di = d.imag();
    if (!started) {
      for (int j = 1; j <= jmax; ++j) {
        hr[j] = hr[j - 1] * dr - hi[j - 1] * di;
        hi[j] = hr[j - 1] * di + hi[j - 1] * dr;
      }
      started = true;
    } else {
      for (int j = 1; j <= jmax; ++j) {
        hr[j] += dr * hr[j - 1] - di * hi[j - 1];
        hi[j] += dr * hi[j - 1] + di * hr[j - 1];
      }
    }
  }
  for (int f = 0; f < kernels; ++f) out[f] = complex_series_sum(c, a[f], hr, hi, k);
}

}  // namespace

int cluster_series_order(int count, double ratio) {
  // Terms beyond the first needed until ratio^j < eps / 8 (binomial growth covered by count).
  // At ratio <= eps / 8 one term beyond the first is enough: it is at most count ratio <= eps / 2
  // of the first, and the next ~ratio^2 (nodes equal to rounding: a Jordan block).
  int terms = 0;
  if (ratio > thresholds::kEps / 8.0)
    terms = powers_to_eps(ratio) + count;
  else if (ratio > 0.0)
    terms = 1;
  return std::min(count - 1 + terms, thresholds::kMaxTaylorOrder);
}

bool one_real_cluster(std::span<const Kernel* const> kernels, const Spectrum& s,
                      HomogeneousDifferences* out) {
  if (kernels.empty()) return true;
  const Kernel& f = *kernels[0];
  for (const Kernel* g : kernels.subspan(1))
    if (!f.same_clusters(*g)) return false;
  const int n = s.size;
  double diameter = 0.0, radius = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (s.node[i].imag() != 0.0) return false;
    radius = std::min(radius, f.cluster_radius(s.node[i]));
    for (int j = i + 1; j < n; ++j)
      diameter = std::max(diameter, std::fabs(s.node[i].real() - s.node[j].real()));
  }
  // Every pair within the fraction of the smaller radius: DividedDifferences' single linkage
  // joins them all (the comparison it makes, pair by pair, holds for the widest pair).
  if (!(diameter <= thresholds::kClusterFraction * radius)) return false;
  TaylorCluster c;
  if (!cluster_series(f, s, (1u << n) - 1u, &c) || !c.real) return false;
  const double centre = c.centre.point.real();
  auto offset = [&](int i) { return (s.node[i].real() - centre) / c.unit; };
  // hp[k]: the h_j of nodes 0..k; hc[k]: of nodes 0..k and then the corner, each node added as
  // from_series adds it (h_j += d h_(j-1), in node order, the corner last). The recurrences
  // are independent chains, so they advance side by side, one j at a time, to the longest
  // any subset needs (each subset reads only its own h_0..h_(order - k)). They depend on the
  // nodes and the centre alone, so kernels with the same clusters share them.
  constexpr int kTerms = thresholds::kMaxTaylorOrder + 1;
  const int linear = n - 1;
  const int last = c.order - 1;
  double d[3], hp[3][kTerms], hc[3][kTerms];
  for (int k = 0; k < linear; ++k) d[k] = offset(k), hp[k][0] = 1.0, hc[k][0] = 1.0;
  const double dc = offset(n - 1);
  for (int j = 1; j <= last; ++j) {
    hp[0][j] = hp[0][j - 1] * d[0];
    hc[0][j] = hp[0][j] + dc * hc[0][j - 1];
    for (int k = 1; k < linear; ++k) {
      hp[k][j] = hp[k - 1][j] + d[k] * hp[k][j - 1];
      hc[k][j] = hp[k][j] + dc * hc[k][j - 1];
    }
  }
  for (std::size_t i = 0; i < kernels.size(); ++i) {
    const Kernel& g = *kernels[i];
    if (i > 0) {  // the same centre, order and unit as cluster_series gives g alone
      if (c.unit != 1.0)
        g.taylor_in_units(c.centre.point, c.order, c.unit, c.a.data());
      else
        g.taylor(c.centre.point, c.order, c.a.data());
      for (int j = 0; j <= c.order; ++j)
        if (c.a[j].imag() != 0.0) return false;
    }
    HomogeneousDifferences& h = out[i];
    h.leading[0] = g.value(s.node[0]).real();
    h.corner = g.value(s.node[n - 1]).real();
    for (int k = 0; k < linear; ++k) {
      if (k > 0) h.leading[static_cast<std::size_t>(k)] = real_series_sum(c, hp[k], k);
      h.with_corner[static_cast<std::size_t>(k)] = real_series_sum(c, hc[k], k + 1);
    }
  }
  return true;
}

std::optional<HomogeneousDifferences> one_real_cluster(const Kernel& f, const Spectrum& s) {
  const Kernel* kernels[] = {&f};
  HomogeneousDifferences out{};
  if (!one_real_cluster(kernels, s, &out)) return std::nullopt;
  return out;
}

DividedDifferences::DividedDifferences(const Kernel& f, const Spectrum& s) : s_(s) {
  f_[0] = &f;
  find_clusters();
}

DividedDifferences::DividedDifferences(std::span<const Kernel* const> kernels, const Spectrum& s)
    : s_(s), kernels_(static_cast<int>(kernels.size())) {
  for (int i = 0; i < kernels_; ++i) f_[static_cast<std::size_t>(i)] = kernels[i];
  find_clusters();
}

const cplx* DividedDifferences::values(unsigned subset) {
  cplx* slot = &memo_[subset * kMaxKernels];
  if (!(known_ >> subset & 1u)) {
    compute(subset, slot);
    known_ = static_cast<std::uint16_t>(known_ | 1u << subset);
  }
  return slot;
}

void DividedDifferences::find_clusters() {
  for (int i = 0; i < s_.size; ++i) label_[i] = i, cluster_of_root_[i] = -1;
  cluster_within((1u << s_.size) - 1u, thresholds::kClusterFraction);
}

// Single-linkage groups of the nodes in `members`: nodes closer than `fraction` of the
// convergence radius at either. A group too wide for one series is grouped again at a quarter
// of the fraction, so that nodes that are (nearly) equal always share a series: split apart
// they would give the quotient 0 / 0, or lose half their digits to its cancellation.
void DividedDifferences::cluster_within(unsigned members, double fraction) {
  const Kernel& f = *f_[0];  // every kernel's radius is the same (Kernel::same_clusters)
  const int n = s_.size;
  for (int i = 0; i < n; ++i)
    if (members >> i & 1u) label_[i] = i;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!(members >> i & 1u) || !(members >> j & 1u)) continue;
      const double r = std::min(f.cluster_radius(s_.node[i]), f.cluster_radius(s_.node[j]));
      if (distance(s_.node[i], s_.node[j]) <= fraction * r) {
        const int from = label_[j], to = label_[i];
        for (int k = 0; k < n; ++k)
          if ((members >> k & 1u) && label_[k] == from) label_[k] = to;
      }
    }
  for (int root = 0; root < n; ++root) {
    if (!(members >> root & 1u)) continue;
    unsigned group = 0;
    for (int k = 0; k < n; ++k)
      if ((members >> k & 1u) && label_[k] == root) group |= 1u << k;
    if (node_count(group) < 2 || build_cluster(root, group)) continue;
    if (fraction > thresholds::kMinClusterFraction) {
      cluster_within(group, 0.25 * fraction);
    } else {
      for (int k = 0; k < n; ++k)
        if (group >> k & 1u) label_[k] = k;  // too wide for one series: keep them apart
    }
  }
}

// The series of kernel 0 decides the centre, order and unit (the same for every kernel); the
// other kernels' coefficients are taken there.
bool DividedDifferences::build_cluster(int root, unsigned members) {
  const auto index = static_cast<std::size_t>(cluster_count_);
  Cluster& c = clusters_[index];
  if (!cluster_series(*f_[0], s_, members, &c)) return false;
  coefficients_[index][0] = c.a.data();
  real_[index][0] = c.real;
  for (int i = 1; i < kernels_; ++i) {
    cplx* a = more_coefficients_[index][static_cast<std::size_t>(i - 1)].data();
    const Kernel& g = *f_[static_cast<std::size_t>(i)];
    if (c.unit != 1.0)
      g.taylor_in_units(c.centre.point, c.order, c.unit, a);
    else
      g.taylor(c.centre.point, c.order, a);
    bool real = c.centre.point.imag() == 0.0;
    for (int j = 0; j <= c.order && real; ++j) real = a[j].imag() == 0.0;
    coefficients_[index][static_cast<std::size_t>(i)] = a;
    real_[index][static_cast<std::size_t>(i)] = real;
  }
  cluster_of_root_[root] = cluster_count_++;
  return true;
}

void DividedDifferences::compute(unsigned subset, cplx* out) {
  const int count = node_count(subset);
  const int first = std::countr_zero(subset);
  if (count == 1) {
    f_[0]->values(std::span(f_.data(), static_cast<std::size_t>(kernels_)), s_.node[first], out);
    return;
  }
  bool same = true;
  for (int k = 0; k < s_.size; ++k)
    if ((subset >> k & 1u) && label_[k] != label_[first]) same = false;
  if (same) {
    const auto index = static_cast<std::size_t>(cluster_of_root_[label_[first]]);
    from_series(clusters_[index], coefficients_[index].data(), real_[index].data(), kernels_, s_,
                subset, count - 1, out);
    return;
  }
  // Split on the farthest pair of nodes that lie in different clusters.
  int a = -1, b = -1;
  double best = -1.0;
  for (int i = 0; i < s_.size; ++i)
    for (int j = i + 1; j < s_.size; ++j)
      if ((subset >> i & 1u) && (subset >> j & 1u) && label_[i] != label_[j]) {
        const double d = distance(s_.node[i], s_.node[j]);
        if (d > best) best = d, a = i, b = j;
      }
  // Non-finite nodes leave no pair: the result is NaN, which the solver reports as overflow.
  if (a < 0) {
    for (int i = 0; i < kernels_; ++i) out[i] = cplx(std::numeric_limits<double>::quiet_NaN(), 0.0);
    return;
  }
  const cplx* without_a = values(subset & ~(1u << a));
  const cplx* without_b = values(subset & ~(1u << b));
  const cplx step = s_.node[b] - s_.node[a];
  if (step.imag() == 0.0) {  // the same quotient without the complex division's scaling
    for (int i = 0; i < kernels_; ++i) out[i] = (without_a[i] - without_b[i]) / step.real();
    return;
  }
  for (int i = 0; i < kernels_; ++i) out[i] = (without_a[i] - without_b[i]) / step;
}

std::array<cplx, 4> newton_coefficients(const Kernel& f, const Spectrum& s) {
  DividedDifferences dd(f, s);
  std::array<cplx, 4> d{};
  for (int k = 0; k < s.size; ++k) d[k] = dd.of((1u << (k + 1)) - 1u);
  return d;
}

}  // namespace uam
