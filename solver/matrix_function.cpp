// HomogeneousFunction (matrix_function.hpp), compiled once for D = 2 and 3.
#include "solver/matrix_function.hpp"

#include <algorithm>
#include <cmath>

namespace uam {

template <int D>
HomogeneousFunction<D>::HomogeneousFunction(const Hom<D>& x, const Spectrum& s)
    : x_(x), s_(merged_clusters(Lin<D>(x.template topLeftCorner<D, D>()), s)) {
  if constexpr (D == 3) {
    if (s_.deflated) {
      const Eigen::Matrix3d t =
          s_.deflation.transpose() * x.template topLeftCorner<3, 3>() * s_.deflation;
      w_ = t.block<1, 2>(0, 1);
      b_ = t.block<2, 2>(1, 1);
      b_basis_ = b_ - s_.node[0].real() * Eigen::Matrix2d::Identity();
      shifted_translation_ = s_.deflation.transpose() * x.template topRightCorner<3, 1>();
      return;
    }
  }
  const Lin<D> m = x.template topLeftCorner<D, D>();
  const Lin<D> id = Lin<D>::Identity();
  if (s_.node[D] == cplx(0.0)) {
    // e_1, e_2 (, e_3): the nodes' elementary symmetric polynomials, real for a conjugate pair.
    zero_reach_ = 0.0;
    cplx e1 = 0.0, e2 = 0.0, e3 = 1.0;
    for (int i = 0; i < D; ++i) {
      zero_reach_ = std::max(zero_reach_, modulus(s_.node[i]));
      e1 += s_.node[i];
      e3 *= s_.node[i];
      for (int j = i + 1; j < D; ++j) e2 += s_.node[i] * s_.node[j];
    }
    invariant_[0] = e1.real();
    invariant_[1] = e2.real();
    if constexpr (D == 3) {
      invariant_[2] = e3.real();
      m_squared_ = m * m;
    }
  }
  basis_[0] = id;
  basis_[1] = m - s_.node[0].real() * id;
  if constexpr (D == 3) {
    if (s_.has_pair) {
      const double im = s_.node[0].imag();
      basis_[2] = basis_[1] * basis_[1] + (im * im) * id;
    } else {
      basis_[2] = basis_[1] * (m - s_.node[1].real() * id);
    }
  }
}

template <int D>
Hom<D> HomogeneousFunction<D>::operator()(const Kernel& f) const {
  if (!s_.deflated) {
    const Kernel* kernels[] = {&f};
    if (Hom<D> out; about_zero(kernels, &out)) return out;
    if (const auto one = one_real_cluster(f, s_)) return assembled(*one);
  }
  DividedDifferences dd(f, s_);
  return from_differences(dd, 0);
}

template <int D>
Hom<D> HomogeneousFunction<D>::from_differences(DividedDifferences& dd, int kernel) const {
  if constexpr (D == 3) {
    if (s_.deflated) return deflated(dd, kernel);
  }
  const unsigned corner = 1u << D;
  HomogeneousDifferences h{};
  for (int k = 0; k < D; ++k) {
    const unsigned leading = (1u << (k + 1)) - 1u;  // nodes 0..k
    h.leading[static_cast<std::size_t>(k)] = dd.of(leading, kernel).real();
    h.with_corner[static_cast<std::size_t>(k)] = dd.of(leading | corner, kernel).real();
  }
  h.corner = dd.of(corner, kernel).real();
  return assembled(h);
}

template <int D>
template <std::size_t N>
std::array<Hom<D>, N> HomogeneousFunction<D>::several(
    const std::array<const Kernel*, N>& kernels) const {
  static_assert(N <= DividedDifferences::kMaxKernels);
  std::array<Hom<D>, N> out;
  bool shared = true;
  for (std::size_t i = 1; i < N; ++i) shared = shared && kernels[0]->same_clusters(*kernels[i]);
  if (!shared) {
    for (std::size_t i = 0; i < N; ++i) out[i] = (*this)(*kernels[i]);
    return out;
  }
  if (!s_.deflated) {
    if (about_zero(kernels, out.data())) return out;
    std::array<HomogeneousDifferences, N> h;
    if (one_real_cluster(kernels, s_, h.data())) {
      for (std::size_t i = 0; i < N; ++i) out[i] = assembled(h[i]);
      return out;
    }
  }
  DividedDifferences dd(kernels, s_);
  for (std::size_t i = 0; i < N; ++i) out[i] = from_differences(dd, static_cast<int>(i));
  return out;
}

template <int D>
std::array<Hom<D>, 2> HomogeneousFunction<D>::operator()(const Kernel& f, const Kernel& g) const {
  return several<2>({&f, &g});
}

template <int D>
std::array<Hom<D>, 4> HomogeneousFunction<D>::operator()(const Kernel& f, const Kernel& g,
                                                         const Kernel& h, const Kernel& k) const {
  return several<4>({&f, &g, &h, &k});
}

template <int D>
bool HomogeneousFunction<D>::about_zero(std::span<const Kernel* const> kernels, Hom<D>* out) const {
  if (!(zero_reach_ >= 0.0)) return false;
  const Kernel& f = *kernels[0];
  // The kernel's series about 0, trusted out to the farthest node; and the nodes either one
  // cluster with the corner (every node within the fraction of the radius at it and at 0:
  // DividedDifferences' single linkage joins all of them through the corner) or well inside
  // that series (kZeroSeriesRatio).
  const TaylorCentre centre = f.centre(cplx(0.0), zero_reach_);
  if (centre.point != cplx(0.0)) return false;
  const double ratio = zero_reach_ / centre.radius;
  if (!(ratio <= thresholds::kMaxSeriesRatio)) return false;
  if (!(ratio <= thresholds::kZeroSeriesRatio)) {
    double radius = f.cluster_radius(cplx(0.0));
    for (int i = 0; i < D; ++i) radius = std::min(radius, f.cluster_radius(s_.node[i]));
    if (!(zero_reach_ <= thresholds::kClusterFraction * radius)) return false;
  }
  const int order = cluster_series_order(D + 1, ratio);
  // The series in plain units only (cluster_series takes units of the radius beyond this).
  if (int exponent = 0; std::isfinite(centre.radius)) {
    std::frexp(centre.radius, &exponent);
    if (std::abs(exponent) * order > thresholds::kSeriesRangeExponent) return false;
  }
  // M^k = p_k M^2 + q_k M + r_k I (q_k alone in 2D, as p_k M + r_k I: p below is unused).
  constexpr int kTerms = thresholds::kMaxTaylorOrder + 1;
  double p[kTerms], q[kTerms], r[kTerms];
  p[0] = 0.0, q[0] = 0.0, r[0] = 1.0;
  for (int k = 0; k < order; ++k) {
    if constexpr (D == 2) {
      p[k + 1] = 0.0;
      q[k + 1] = invariant_[0] * q[k] + r[k];
      r[k + 1] = -invariant_[1] * q[k];
    } else {
      p[k + 1] = invariant_[0] * p[k] + q[k];
      q[k + 1] = r[k] - invariant_[1] * p[k];
      r[k + 1] = invariant_[2] * p[k];
    }
  }
  const Lin<D> m = x_.template topLeftCorner<D, D>();
  cplx a[kTerms];
  for (std::size_t i = 0; i < kernels.size(); ++i) {
    kernels[i]->taylor(cplx(0.0), order, a);
    for (int k = 0; k <= order; ++k)
      if (a[k].imag() != 0.0) return false;
    // f(M) from sum_k a_k M^k, g(M) from sum_k a_(k+1) M^k: the small terms first.
    double fp = 0.0, fq = 0.0, fr = 0.0, gp = 0.0, gq = 0.0, gr = 0.0;
    for (int k = order; k >= 0; --k) {
      const double ak = a[k].real();
      fp += ak * p[k], fq += ak * q[k], fr += ak * r[k];
      if (k > 0) gp += ak * p[k - 1], gq += ak * q[k - 1], gr += ak * r[k - 1];
    }
    Lin<D> fm = fq * m, gm = gq * m;
    if constexpr (D == 3) fm += fp * m_squared_, gm += gp * m_squared_;
    fm.diagonal().array() += fr;
    gm.diagonal().array() += gr;
    Hom<D>& o = out[i];
    o.setZero();
    o.template topLeftCorner<D, D>() = fm;
    o.template topRightCorner<D, 1>() = gm * x_.template topRightCorner<D, 1>();
    o(D, D) = a[0].real();
  }
  return true;
}

template <int D>
Hom<D> HomogeneousFunction<D>::assembled(const HomogeneousDifferences& h) const {
  Lin<D> fm = h.leading[0] * basis_[0];
  Lin<D> gm = h.with_corner[0] * basis_[0];
  for (int k = 1; k < D; ++k) {
    fm += h.leading[static_cast<std::size_t>(k)] * basis_[k];
    gm += h.with_corner[static_cast<std::size_t>(k)] * basis_[k];
  }
  Hom<D> r = Hom<D>::Zero();
  r.template topLeftCorner<D, D>() = fm;
  r.template topRightCorner<D, 1>() = gm * x_.template topRightCorner<D, 1>();
  r(D, D) = h.corner;
  return r;
}

template <int D>
Hom<D> HomogeneousFunction<D>::deflated(DividedDifferences& dd, int kernel) const {
  if constexpr (D != 3) {  // only 3D spectra are deflated
    (void)dd;
    (void)kernel;
    return Hom<D>::Zero();
  } else {
    constexpr unsigned kB0 = 1, kB = 3, kMu = 4, kC = 8;
    // h(B) for a function h on B's nodes given by its divided differences over the extra nodes.
    auto on_b = [&](unsigned extra) -> Eigen::Matrix2d {
      return dd.of(kB0 | extra, kernel).real() * Eigen::Matrix2d::Identity() +
             dd.of(kB | extra, kernel).real() * b_basis_;
    };
    Eigen::Matrix3d ft = Eigen::Matrix3d::Zero();
    ft(0, 0) = dd.of(kMu, kernel).real();
    ft.block<1, 2>(0, 1) = w_ * on_b(kMu);
    ft.block<2, 2>(1, 1) = on_b(0);
    Eigen::Vector3d r;
    const Eigen::Vector2d s2 = shifted_translation_.tail<2>();
    r(0) = dd.of(kMu | kC, kernel).real() * shifted_translation_(0) + (w_ * on_b(kMu | kC) * s2)(0);
    r.tail<2>() = on_b(kC) * s2;
    Hom<D> out = Hom<D>::Zero();
    out.template topLeftCorner<3, 3>() = s_.deflation * ft * s_.deflation.transpose();
    out.template topRightCorner<3, 1>() = s_.deflation * r;
    out(3, 3) = dd.of(kC, kernel).real();
    return out;
  }
}

template class HomogeneousFunction<2>;
template class HomogeneousFunction<3>;

}  // namespace uam
