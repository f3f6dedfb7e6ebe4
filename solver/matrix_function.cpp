// HomogeneousFunction (matrix_function.hpp), compiled once for D = 2 and 3.
#include "solver/matrix_function.hpp"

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
