#include "solver/key_time_spectrum.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "solver/hyperbolic.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace {

using thresholds::kEps;

// sigma_t(lambda) = sinh(t mu) / mu and its derivative in lambda: by their series in
// z = t^2 lambda where |z| <= 1 (sigma = t sum z^n / (2n + 1)!, whose closed form cancels as
// mu -> 0), else in closed form, d sigma / d lambda = (t mu cosh(t mu) - sinh(t mu)) / (2 mu^3).
struct Sigma {
  cplx value, slope;
};

// The series' coefficients: 1 / (2n + 1)! and, for the slope, (n + 1) / (2n + 3)!.
struct SigmaCoefficients {
  std::array<double, thresholds::kSpectrumSeriesTerms> value{}, slope{};
};

constexpr SigmaCoefficients sigma_coefficients() {
  SigmaCoefficients c;
  double factorial = 1.0;  // (2n + 1)!
  for (int n = 0; n < thresholds::kSpectrumSeriesTerms; ++n) {
    c.value[std::size_t(n)] = 1.0 / factorial;
    factorial *= double(2 * n + 2) * double(2 * n + 3);
    c.slope[std::size_t(n)] = double(n + 1) / factorial;
  }
  return c;
}

constexpr SigmaCoefficients kSigmaCoefficients = sigma_coefficients();

Sigma sigma_series(double t, cplx z) {
  // Horner's rule, highest term first (the slope's series has one term fewer).
  constexpr int n = thresholds::kSpectrumSeriesTerms;
  cplx value = kSigmaCoefficients.value[n - 1], slope = kSigmaCoefficients.slope[n - 2];
  for (int i = n - 2; i >= 0; --i) value = value * z + kSigmaCoefficients.value[std::size_t(i)];
  for (int i = n - 3; i >= 0; --i) slope = slope * z + kSigmaCoefficients.slope[std::size_t(i)];
  return {t * value, t * t * t * slope};
}

// sinh w and cosh w from one expm1 and one sine and cosine of w's parts (Re w >= 0 here, as
// Re sqrt(lambda) is): with e = e^x - 1, sinh x = e (e + 2) / (2 (e + 1)) and cosh x =
// 1 + e^2 / (2 (e + 1)) keep their relative accuracy as x -> 0.
struct SinhCosh {
  cplx sinh, cosh;
};

SinhCosh sinh_cosh(cplx w) {
  const double e = std::expm1(w.real());
  const double r = 1.0 / (e + 1.0);  // e^-x, in (0, 1]: no overflow before e^x's own
  const double sh = 0.5 * e * ((e + 2.0) * r), ch = 1.0 + 0.5 * e * (e * r);
  const double sn = std::sin(w.imag()), cs = std::cos(w.imag());
  return {{sh * cs, ch * sn}, {ch * cs, sh * sn}};
}

// sigma_t at t = 1, tau and 1 - tau, sharing mu = sqrt(lambda) and 1 / mu.
struct Sigmas {
  Sigma one, tau, rest;
};

Sigmas sigmas(double tau, cplx lambda) {
  const double size = std::norm(lambda);   // |lambda|^2
  cplx mu, inverse_mu, half_inverse_cube;  // mu, 1 / mu, 1 / (2 mu^3)
  if (size > 1.0) {
    mu = std::sqrt(lambda), inverse_mu = hyperbolic::reciprocal(mu);
    half_inverse_cube = 0.5 * inverse_mu * inverse_mu * inverse_mu;
  }
  const auto at = [&](double t) {
    if (t * t * t * t * size <= 1.0) return sigma_series(t, t * t * lambda);
    const SinhCosh f = sinh_cosh(t * mu);
    return Sigma{f.sinh * inverse_mu, (t * mu * f.cosh - f.sinh) * half_inverse_cube};
  };
  return {at(1.0), at(tau), at(1.0 - tau)};
}

template <int D>
using CLinear = Eigen::Matrix<cplx, D, D>;

template <int D>
struct Pencil {
  CLinear<D> t, slope;  // T(lambda) and dT / d lambda
};

template <int D>
Pencil<D> pencil(const Linear<D>& m1, const Linear<D>& m2, double tau, cplx lambda) {
  const auto [s1, st, sr] = sigmas(tau, lambda);
  // sigma_1 M1 - sigma_tau M2 - sigma_{1-tau} I with real M1, M2: its real and imaginary parts.
  const auto combine = [&](cplx x, cplx y, cplx z) {
    Linear<D> re = x.real() * m1 - y.real() * m2, im = x.imag() * m1 - y.imag() * m2;
    re.diagonal().array() -= z.real();
    im.diagonal().array() -= z.imag();
    CLinear<D> out;
    out.real() = re;
    out.imag() = im;
    return out;
  };
  return {combine(s1.value, st.value, sr.value), combine(s1.slope, st.slope, sr.slope)};
}

// A null vector of a rank-deficient T: in 2D a row turned a quarter, in 3D the largest cross
// product of two rows (bilinear, no conjugation: T p = 0 needs each row's plain product with p).
template <int D>
Eigen::Matrix<cplx, D, 1> null_vector(const CLinear<D>& t) {
  Eigen::Matrix<cplx, D, 1> best = Eigen::Matrix<cplx, D, 1>::Zero();
  if constexpr (D == 2) {
    for (int r = 0; r < 2; ++r) {
      Eigen::Matrix<cplx, 2, 1> p(-t(r, 1), t(r, 0));
      if (p.norm() > best.norm()) best = p;
    }
  } else {
    for (int r = 0; r < 3; ++r) {
      const Eigen::Matrix<cplx, 3, 1> u = t.row(r).transpose(), v = t.row((r + 1) % 3).transpose();
      // Eigen's cross product of complex vectors is conjugated (orthogonal in the Hermitian
      // product); T p = 0 needs the plain one.
      const Eigen::Matrix<cplx, 3, 1> p = u.cross(v).conjugate();
      if (p.norm() > best.norm()) best = p;
    }
  }
  const double n = best.norm();
  return n > 0.0 ? Eigen::Matrix<cplx, D, 1>(best / n) : best;
}

// The adjugate of a 2 x 2 or 3 x 3 matrix (T^-1 det T, defined where T is singular too).
template <int D>
CLinear<D> adjugate(const CLinear<D>& t) {
  CLinear<D> a;
  if constexpr (D == 2) {
    a << t(1, 1), -t(0, 1), -t(1, 0), t(0, 0);
  } else {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
        a(r, c) = t(r1, c1) * t(r2, c2) - t(r1, c2) * t(r2, c1);
      }
  }
  return a;
}

// Newton's method on det T from lambda: the step -det T / tr(adj(T) T') (Jacobi's formula),
// each at most kSpectrumMaxMove in mu (a move in lambda of 2 |mu| h + h^2), so that a start
// converges to a root near it rather than jumping across the region. With the roots r already
// `found` (with multiplicity): kDeflate runs on det T / prod (lambda - r) instead, which has only
// the other roots; kStopNear gives up as soon as an iterate is within kSpectrumKnownBasin of
// 1 + |r| of one of them (it is converging to r). The root, or nothing.
enum class FoundRoots { kDeflate, kStopNear };
template <int D>
bool newton(const Linear<D>& m1, const Linear<D>& m2, double tau, cplx* lambda,
            const std::vector<cplx>& found = {}, FoundRoots use = FoundRoots::kDeflate) {
  const bool deflate = use == FoundRoots::kDeflate;
  cplx l = *lambda;
  double previous = HUGE_VAL;  // the last step's length
  for (int step = 0;; ++step) {
    if (step == thresholds::kSpectrumNewtonSteps) return false;
    const Pencil<D> p = pencil<D>(m1, m2, tau, l);
    const CLinear<D> adj = adjugate<D>(p.t);
    const cplx det = (p.t.row(0) * adj.col(0))(0), slope = (adj * p.slope).trace();
    if (det == 0.0) break;
    cplx ratio = slope / det;  // (det T)' / det T
    if (deflate)
      for (cplx r : found) ratio -= 1.0 / (l - r);
    if (ratio == 0.0) return false;
    cplx update = -hyperbolic::reciprocal(ratio);
    // |.| as the square root of std::norm, without hypot's guard against overflow: that needs
    // |.| ~ 1e154, and lambda = mu^2 stays within (kSpectrumMaxStretch + max_turn + the steps'
    // kSpectrumMaxMove)^2 here.
    double length = std::sqrt(std::norm(update));
    if (!std::isfinite(length)) return false;
    const double h = thresholds::kSpectrumMaxMove;
    const double size = std::sqrt(std::norm(l));
    const double most = 2.0 * std::sqrt(size) * h + h * h;  // |mu| = sqrt |lambda|
    if (length > most) update *= most / length, length = most;
    l += update;
    const double new_size = std::sqrt(std::norm(l));
    if (!deflate)
      for (cplx r : found) {
        const double basin = thresholds::kSpectrumKnownBasin * (1.0 + std::sqrt(std::norm(r)));
        if (std::norm(l - r) <= basin * basin) return false;
      }
    if (length <= thresholds::kSpectrumRootTolerance * kEps * (1.0 + new_size)) break;
    // Steps that no longer shrink, already small: Newton's method at the rounding of det T.
    if (length > 0.5 * previous && length <= thresholds::kSpectrumStagnation * (1.0 + new_size))
      break;
    previous = length;
  }
  // A root makes T singular relative to itself (|det T| / |T|^D ~ sigma_min / sigma_max): not
  // merely small, as T is where its terms cancel (at tau near 0, T ~ M1 - I ~ tau).
  const CLinear<D> t = pencil<D>(m1, m2, tau, l).t;
  if (!(std::abs(t.determinant()) <= thresholds::kSpectrumSingular * std::pow(t.norm(), D)))
    return false;
  *lambda = l;
  return true;
}

// The number of roots of det T, with multiplicity, in the image in lambda of the half strip
// 0 <= Re mu <= stretch, |Im mu| <= turn (the negative real axis, Re mu = 0, lies inside it): the
// winding number of det T along the image of the strip's other three sides (argument principle),
// stepped so that the argument turns at most kSpectrumArgumentStep a step. -1 where a step had
// to fall below kSpectrumMinPathStep (a root on the boundary, to rounding).
template <int D>
int winding_count(const Linear<D>& m1, const Linear<D>& m2, double tau, double stretch,
                  double turn) {
  const auto det_at = [&](cplx mu) {
    const CLinear<D> t = pencil<D>(m1, m2, tau, mu * mu).t;
    return t.determinant();
  };
  const std::array<cplx, 4> corners = {cplx(0.0, -turn), cplx(stretch, -turn), cplx(stretch, turn),
                                       cplx(0.0, turn)};
  double total = 0.0;
  cplx previous = det_at(corners[0]);
  if (previous == 0.0) return -1;
  for (int side = 0; side < 3; ++side) {
    const cplx from = corners[std::size_t(side)], to = corners[std::size_t(side + 1)];
    const double length = std::abs(to - from);
    double at = 0.0, step = thresholds::kSpectrumGrid;
    while (at < length) {
      const double next = std::min(length, at + step);
      const cplx value = det_at(from + (to - from) * (next / length));
      const double turned = value == 0.0 ? HUGE_VAL : std::arg(value / previous);
      if (std::abs(turned) > thresholds::kSpectrumArgumentStep) {
        step *= 0.5;
        if (step < thresholds::kSpectrumMinPathStep) return -1;
        continue;
      }
      total += turned, previous = value, at = next;
      step = std::min(2.0 * step, thresholds::kSpectrumGrid);
    }
  }
  // The last point, mu = i turn, and the first, -i turn, have the same lambda.
  return int(std::lround(total / (2.0 * std::numbers::pi)));
}

}  // namespace

template <int D>
KeyTimeSpectrum<D> key_time_spectrum(const Linear<D>& m1, const Linear<D>& m2, double tau,
                                     double max_turn) {
  KeyTimeSpectrum<D> out;
  // No root has Re mu = a beyond the a where |sigma_tau / sigma_1| |M2| + |sigma_{1-tau} /
  // sigma_1| < sigma_min(M1) (T sigma_1^-1 = M1 - ... is then invertible). |sinh(t mu)| <=
  // cosh(t a) and |sinh(mu)| >= sinh(a) bound the ratios; 1 / |M1^-1|_F <= sigma_min(M1) and
  // |M2|_F >= |M2|_2 keep the bound conservative.
  const double smallest = 1.0 / m1.inverse().norm(), big = m2.norm();
  double a = 1.0;
  const auto beyond = [&](double x) {
    return (std::cosh(tau * x) * big + std::cosh((1.0 - tau) * x)) / std::sinh(x) < smallest;
  };
  while (!beyond(a) && a < thresholds::kSpectrumMaxStretch) a *= 1.25;
  out.max_stretch = std::isfinite(smallest) ? std::min(a, thresholds::kSpectrumMaxStretch) : 0.0;

  const auto known = [&](cplx l) {
    for (const auto& r : out.roots)
      if (std::abs(r.lambda - l) <= thresholds::kSpectrumSameRoot * (1.0 + std::abs(l)))
        return true;
    return false;
  };
  // The roots found, conjugates and those at mu = i pi k included, with multiplicity.
  std::vector<cplx> found_roots;
  const auto try_start = [&](cplx mu0, FoundRoots use) {
    cplx l = mu0 * mu0;
    if (!newton<D>(m1, m2, tau, &l, found_roots, use)) return;
    // A real root to rounding is real: polish it in real arithmetic.
    if (std::abs(l.imag()) <= thresholds::kSpectrumRealRoot * (1.0 + std::abs(l))) {
      l = l.real();
      if (!newton<D>(m1, m2, tau, &l)) return;
      l = l.real();
    }
    if (l.imag() < 0.0) l = std::conj(l);  // its conjugate, with the conjugate null vector
    const cplx mu = std::sqrt(l);
    if (mu.real() > out.max_stretch || std::abs(mu.imag()) > max_turn || known(l)) return;
    // Near mu = i pi k (sinh mu = 0) the velocity is not determined: those are added below.
    if (std::abs(std::sinh(mu)) < thresholds::kBranchMinSinh) return;
    Eigen::Matrix<cplx, D, 1> p = null_vector<D>(pencil<D>(m1, m2, tau, l).t);
    if (l.imag() == 0.0) {
      // A real null vector: the complex one times a phase.
      int largest = 0;
      p.cwiseAbs().maxCoeff(&largest);
      p *= std::abs(p(largest)) / p(largest);
      p = p.real().template cast<cplx>().normalized();
    }
    out.roots.push_back({l, p});
    found_roots.push_back(l);
    if (l.imag() != 0.0) found_roots.push_back(std::conj(l));
  };
  const auto found = [&] { return int(found_roots.size()); };
  // The region reaches a little past the bound: a root of every rational tau lies at a multiple
  // of pi (above), and a bound such as 10 pi would put it on the path.
  for (double past : thresholds::kSpectrumPastBound) {
    out.max_turn = max_turn + past;
    out.count = winding_count<D>(m1, m2, tau, out.max_stretch, out.max_turn);
    if (out.count >= 0) break;
  }
  max_turn = out.max_turn;
  // The roots where sinh(mu) = 0, mu = i pi k: sigma_{1-tau} = -cosh(mu) sigma_tau there, so
  // T = -sigma_tau (M2 - (-1)^k I), singular where M2 has the eigenvalue (-1)^k, and zero where
  // sinh(tau mu) = 0 too (every rational tau = p / q, at k = q m, whatever the poses). Counted
  // with the dimension of T's null space, never listed: the velocity along it is free.
  for (int k = 1; std::numbers::pi * k <= max_turn; ++k) {
    const cplx l = -std::pow(std::numbers::pi * k, 2);
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    Eigen::FullPivLU<Linear<D>> lu(m2 - sign * Linear<D>::Identity());
    lu.setThreshold(thresholds::kSpectrumNullRank);
    const int nullity =
        std::abs(std::sin(tau * std::numbers::pi * k)) <= thresholds::kSpectrumNullRank
            ? D
            : D - int(lu.rank());
    out.undetermined += nullity;
    for (int i = 0; i < nullity; ++i) found_roots.push_back(l);
  }
  // Starts on a grid uniform in u = 4 log(1 + Re mu / 4) and Im mu (denser near the axes, where
  // the turns and the mild stretches are), with a column and a row just off the axes (there
  // Newton's method in real arithmetic could not leave them for a nearly real pair); each
  // refinement halves the spacing, starting only from the new points. The starts end, on any
  // level, as soon as every root the argument principle counts has been found: there are no
  // others in the region.
  const double u_end = 4.0 * std::log1p(out.max_stretch / 4.0);
  const auto complete = [&] { return out.count >= 0 && found() >= out.count; };
  for (int level = 0; level <= thresholds::kSpectrumRefinements && !complete(); ++level) {
    out.refinements = level;
    const double h = thresholds::kSpectrumGrid / double(1 << level);
    for (int i = 0; i * h <= u_end + 0.5 * h && !complete(); ++i)
      for (int j = 0; j * h <= max_turn + 0.5 * h && !complete(); ++j) {
        if (level > 0 && i % 2 == 0 && j % 2 == 0) continue;  // started at the level before
        // The first level stops near the roots it has found; the refinements deflate them.
        const FoundRoots use = level > 0 ? FoundRoots::kDeflate : FoundRoots::kStopNear;
        try_start(cplx(4.0 * std::expm1(i * h / 4.0), j * h), use);
        if (level == 0 && i == 0) try_start(cplx(thresholds::kSpectrumNearAxis, j * h), use);
        if (level == 0 && j == 0)
          try_start(cplx(4.0 * std::expm1(i * h / 4.0), thresholds::kSpectrumNearAxis), use);
      }
  }
  out.found = found();
  return out;
}

template <int D>
std::vector<KeyTimeRootChoice<D>> key_time_root_choices(const KeyTimeSpectrum<D>& s) {
  std::vector<int> real, pair;
  for (int i = 0; i < int(s.roots.size()); ++i)
    (s.roots[std::size_t(i)].lambda.imag() == 0.0 ? real : pair).push_back(i);
  const std::size_t nr = real.size(), np = pair.size();
  std::vector<KeyTimeRootChoice<D>> out;
  if constexpr (D == 2) {
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = i + 1; j < nr; ++j) out.push_back({real[i], real[j]});
    for (std::size_t i = 0; i < np; ++i) out.push_back({pair[i], -1});
  } else {
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = i + 1; j < nr; ++j)
        for (std::size_t k = j + 1; k < nr; ++k) out.push_back({real[i], real[j], real[k]});
    for (std::size_t i = 0; i < nr; ++i)
      for (std::size_t j = 0; j < np; ++j) out.push_back({real[i], pair[j], -1});
  }
  return out;
}

template <int D>
std::optional<KeyTimeBlock<D>> key_time_linear_block(const KeyTimeSpectrum<D>& s,
                                                     const KeyTimeRootChoice<D>& choice,
                                                     double max_condition) {
  CLinear<D> p;
  Eigen::Matrix<cplx, D, 1> lambda;
  int col = 0;
  for (int i : choice) {
    if (i < 0) continue;
    const KeyTimeRoot<D>& r = s.roots[std::size_t(i)];
    p.col(col) = r.p, lambda(col++) = r.lambda;
    if (r.lambda.imag() != 0.0) p.col(col) = r.p.conjugate(), lambda(col++) = std::conj(r.lambda);
  }
  const Eigen::FullPivLU<CLinear<D>> lu(p);
  if (!lu.isInvertible()) return std::nullopt;
  const CLinear<D> inverse = lu.inverse();
  const double condition = p.norm() * inverse.norm();
  if (!(condition <= max_condition)) return std::nullopt;
  return KeyTimeBlock<D>{(p * lambda.asDiagonal() * inverse).real(), condition, p, inverse, lambda};
}

template <int D>
std::vector<KeyTimeBlock<D>> key_time_linear_blocks(const KeyTimeSpectrum<D>& s,
                                                    double max_condition, int* skipped) {
  std::vector<KeyTimeBlock<D>> out;
  *skipped = 0;
  for (const KeyTimeRootChoice<D>& choice : key_time_root_choices<D>(s)) {
    auto block = key_time_linear_block<D>(s, choice, max_condition);
    if (block)
      out.push_back(std::move(*block));
    else
      ++*skipped;
  }
  return out;
}

template KeyTimeSpectrum<2> key_time_spectrum<2>(const Linear<2>&, const Linear<2>&, double,
                                                 double);
template KeyTimeSpectrum<3> key_time_spectrum<3>(const Linear<3>&, const Linear<3>&, double,
                                                 double);
template std::vector<KeyTimeRootChoice<2>> key_time_root_choices<2>(const KeyTimeSpectrum<2>&);
template std::vector<KeyTimeRootChoice<3>> key_time_root_choices<3>(const KeyTimeSpectrum<3>&);
template std::optional<KeyTimeBlock<2>> key_time_linear_block<2>(const KeyTimeSpectrum<2>&,
                                                                 const KeyTimeRootChoice<2>&,
                                                                 double);
template std::optional<KeyTimeBlock<3>> key_time_linear_block<3>(const KeyTimeSpectrum<3>&,
                                                                 const KeyTimeRootChoice<3>&,
                                                                 double);
template std::vector<KeyTimeBlock<2>> key_time_linear_blocks<2>(const KeyTimeSpectrum<2>&, double,
                                                                int*);
template std::vector<KeyTimeBlock<3>> key_time_linear_blocks<3>(const KeyTimeSpectrum<3>&, double,
                                                                int*);

}  // namespace uam
