// C(t), S(t) and their Frechet derivatives (cosh_sinh_series.hpp), compiled for D = 2 and 3.
#include "solver/cosh_sinh_series.hpp"

#include <array>
#include <cmath>

namespace uam {

namespace {

// C(t), S(t) of a homogeneous K (last row zero), entire in K: their Taylor series in
// Y = (t / 2^m)^2 K with |Y|_inf <= 1 (kKeyTimeTaylorTerms terms: the remainder is below
// 1 / (2 n)! < 1e-24) by Horner's rule, then m doublings C(2h) = 2 C(h)^2 - I,
// S(2h) = 2 S(h) C(h). Y has a zero last row, so only its top D rows are multiplied.
struct Halved {
  int doublings = 0;
  double h = 0.0;  // t / 2^doublings
};

template <int D>
Halved halving(const Hom<D>& k, double t) {
  const double size = t * t * k.cwiseAbs().rowwise().sum().maxCoeff();
  Halved r{0, t};
  while (size > std::ldexp(1.0, 2 * r.doublings) &&
         r.doublings < thresholds::kKeyTimeMaxDoublings) {
    ++r.doublings;
    r.h *= 0.5;
  }
  return r;
}

template <int D>
void horner(const Hom<D>& y, double h, CoshSinhc<D>* r) {
  const Hom<D> identity = Hom<D>::Identity();
  const auto y_top = y.template topRows<D>();
  r->c = identity, r->s = identity;
  // C = sum Y^k / (2k)!, S / h = sum Y^k / (2k + 1)!.
  for (int j = thresholds::kKeyTimeTaylorTerms; j >= 1; --j) {
    const double to_c = 1.0 / double((2 * j) * (2 * j - 1)),
                 to_s = 1.0 / double((2 * j + 1) * (2 * j));
    r->c.template topRows<D>() = (identity.template topRows<D>() + y_top * r->c * to_c).eval();
    r->s.template topRows<D>() = (identity.template topRows<D>() + y_top * r->s * to_s).eval();
  }
  r->s *= h;
}

// The Frechet derivatives of the two series in the directions dY = dy e_a e_b^T, all at once.
// With gamma_k the k-th coefficient (1 / (2k)! for C, 1 / (2k + 1)! for S / h),
//   L(Y, e_a e_b^T) = sum_{p + q <= n - 1} gamma_{p+q+1} (Y^p e_a)(e_b^T Y^q),
// a sum of outer products of the powers' columns and rows: with U_a = [Y^p e_a]_p (columns)
// and Z = Hankel(gamma) [e_b^T Y^q]_q (rows, every b side by side), L = U_a Z_b. The powers are
// bounded by |Y|_inf <= 1 and the coefficients positive, so the sums round as Horner's does.
template <int D>
void series_derivatives(const Hom<D>& y, double h, double dy, CoshSinhc<D>* r) {
  constexpr int n = D + 1, terms = thresholds::kKeyTimeTaylorTerms;
  std::array<Hom<D>, terms> power;  // Y^0 .. Y^(terms - 1)
  power[0] = Hom<D>::Identity();
  for (std::size_t p = 1; p < power.size(); ++p) {
    power[p].setZero();
    power[p].template topRows<D>() = y.template topRows<D>() * power[p - 1];
  }
  Eigen::Matrix<double, terms, n * n> rows;  // row q, block b: e_b^T Y^q
  for (int q = 0; q < terms; ++q)
    for (int b = 0; b < n; ++b)
      rows.block(q, b * n, 1, n) = power[static_cast<std::size_t>(q)].row(b);
  Eigen::Matrix<double, terms, terms> hankel_c = Eigen::Matrix<double, terms, terms>::Zero(),
                                      hankel_s = Eigen::Matrix<double, terms, terms>::Zero();
  double gamma_c = 1.0, gamma_s = 1.0;  // 1 / (2k)!, 1 / (2k + 1)!
  for (int k = 1; k <= terms; ++k) {
    gamma_c /= double((2 * k) * (2 * k - 1));
    gamma_s /= double((2 * k + 1) * (2 * k));
    for (int p = 0; p < k; ++p) hankel_c(p, k - 1 - p) = gamma_c, hankel_s(p, k - 1 - p) = gamma_s;
  }
  const Eigen::Matrix<double, terms, n*n> z_c = dy * hankel_c * rows,
                                          z_s = (dy * h) * hankel_s * rows;
  const std::size_t count = static_cast<std::size_t>(kUnknowns(D));
  r->dc.assign(count, Hom<D>::Zero());
  r->ds.assign(count, Hom<D>::Zero());
  for (int a = 0; a < D; ++a) {
    Eigen::Matrix<double, D, terms> columns;  // Y^p e_a, top D rows (the last row is zero)
    for (int p = 0; p < terms; ++p)
      columns.col(p) = power[static_cast<std::size_t>(p)].col(a).template head<D>();
    for (int b = 0; b < n; ++b) {
      const auto j = static_cast<std::size_t>(a * n + b);
      r->dc[j].template topRows<D>() = columns * z_c.middleCols(b * n, n);
      r->ds[j].template topRows<D>() = columns * z_s.middleCols(b * n, n);
    }
  }
}

// The doublings, with the derivatives by the product rule (the block-triangular identity
// f([[K, E], [0, K]]) = [[f(K), L_f(K, E)], [0, f(K)]] carried out block by block).
template <int D>
CoshSinhc<D> series(const Hom<D>& k, double t, bool derivatives, double scale) {
  const Halved halved = halving<D>(k, t);
  const double h = halved.h;
  const Hom<D> y = h * h * k, identity = Hom<D>::Identity();
  CoshSinhc<D> r;
  horner<D>(y, h, &r);
  if (derivatives) series_derivatives<D>(y, h, h * h * scale, &r);
  const std::size_t n = r.dc.size();
  for (int m = 0; m < halved.doublings; ++m) {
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
