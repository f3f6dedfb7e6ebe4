// C(t), S(t) and their Frechet derivatives (cosh_sinh_series.hpp), compiled for D = 2 and 3.
#include "solver/cosh_sinh_series.hpp"

#include <cmath>

namespace uam {

namespace {

// C(t), S(t) of a homogeneous K (last row zero), entire in K: their Taylor series in
// Y = (t / 2^m)^2 K with |Y|_inf <= 1 (kKeyTimeTaylorTerms terms: the remainder is below
// 1 / (2 n)! < 1e-24) by Horner's rule, then m doublings C(2h) = 2 C(h)^2 - I,
// S(2h) = 2 S(h) C(h). The derivatives follow each step by the product rule (dY = h^2 E_j),
// which is the block-triangular identity f([[K, E], [0, K]]) = [[f(K), L_f(K, E)], [0, f(K)]]
// carried out block by block. Two structures make them cheap: E_j M is row b of M moved to
// row a, and Y and every derivative have a zero last row, so that only their top D rows are
// multiplied.
template <int D>
CoshSinhc<D> series(const Hom<D>& k, double t, bool derivatives, double scale) {
  const double size = t * t * k.cwiseAbs().rowwise().sum().maxCoeff();
  int doublings = 0;
  double h = t;
  while (size > std::ldexp(1.0, 2 * doublings) && doublings < thresholds::kKeyTimeMaxDoublings) {
    ++doublings;
    h *= 0.5;
  }
  const Hom<D> y = h * h * k, identity = Hom<D>::Identity();
  const auto y_top = y.template topRows<D>();
  const std::size_t n = derivatives ? static_cast<std::size_t>(kUnknowns(D)) : 0;
  const double dy = h * h * scale;
  CoshSinhc<D> r{identity, identity, std::vector<Hom<D>>(n, Hom<D>::Zero()),
                 std::vector<Hom<D>>(n, Hom<D>::Zero())};
  // Horner in Y: C = sum Y^k / (2k)!, S / h = sum Y^k / (2k + 1)!.
  for (int j = thresholds::kKeyTimeTaylorTerms; j >= 1; --j) {
    const double to_c = 1.0 / double((2 * j) * (2 * j - 1)),
                 to_s = 1.0 / double((2 * j + 1) * (2 * j));
    for (std::size_t i = 0; i < n; ++i) {
      const int a = static_cast<int>(i) / (D + 1), b = static_cast<int>(i) % (D + 1);
      Hom<D>& dc = r.dc[i];
      Hom<D>& ds = r.ds[i];
      dc.template topRows<D>() = (y_top * dc).eval();
      ds.template topRows<D>() = (y_top * ds).eval();
      dc.row(a) += dy * r.c.row(b);
      ds.row(a) += dy * r.s.row(b);
      dc *= to_c;
      ds *= to_s;
    }
    r.c.template topRows<D>() = (identity.template topRows<D>() + y_top * r.c * to_c).eval();
    r.s.template topRows<D>() = (identity.template topRows<D>() + y_top * r.s * to_s).eval();
  }
  r.s *= h;
  for (std::size_t i = 0; i < n; ++i) r.ds[i] *= h;
  for (int m = 0; m < doublings; ++m) {
    for (std::size_t i = 0; i < n; ++i) {
      const Hom<D> dc = r.dc[i];
      r.dc[i].template topRows<D>() =
          2.0 * (dc.template topRows<D>() * r.c + r.c.template topRows<D>() * dc);
      r.ds[i].template topRows<D>() =
          2.0 * (r.ds[i].template topRows<D>() * r.c + r.s.template topRows<D>() * dc);
    }
    r.s = 2.0 * r.s * r.c;
    r.c = 2.0 * r.c * r.c - identity;
  }
  return r;
}

}  // namespace

template <int D>
CoshSinhc<D> cosh_sinhc(const Hom<D>& k, double t) {
  return series<D>(k, t, false, 0.0);
}

template <int D>
CoshSinhc<D> cosh_sinhc_derivatives(const Hom<D>& k, double t, double scale) {
  return series<D>(k, t, true, scale);
}

template CoshSinhc<2> cosh_sinhc<2>(const Hom<2>&, double);
template CoshSinhc<3> cosh_sinhc<3>(const Hom<3>&, double);
template CoshSinhc<2> cosh_sinhc_derivatives<2>(const Hom<2>&, double, double);
template CoshSinhc<3> cosh_sinhc_derivatives<3>(const Hom<3>&, double, double);

}  // namespace uam
