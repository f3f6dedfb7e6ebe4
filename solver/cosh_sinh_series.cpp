// C(t), S(t) and their Frechet derivatives (cosh_sinh_series.hpp), compiled for D = 2 and 3.
#include "solver/cosh_sinh_series.hpp"

#include <array>
#include <cmath>

namespace uam {

namespace {

// C(t), S(t) of a homogeneous K (last row zero), entire in K: their Taylor series in
// Y = (t / 2^m)^2 K with |Y|_inf <= y <= 1, by Horner's rule, then m doublings
// C(2h) = 2 C(h)^2 - I, S(2h) = 2 S(h) C(h). Y has a zero last row, so only its top D rows are
// multiplied. The series stop at the fewest terms n whose first omitted term of the derivative
// series, (n + 1) y^n / (2n + 2)!, is below kKeyTimeSeriesTail (it bounds the values' first
// omitted term, y^(n+1) / (2n + 2)!, too): 10 terms at y = 1, 7 at y = 0.05.
struct Halved {
  int doublings = 0;
  double h = 0.0;  // t / 2^doublings
  int terms = 0;
};

template <int D>
Halved halving(const Hom<D>& k, double t) {
  double size = t * t * k.cwiseAbs().rowwise().sum().maxCoeff();
  Halved r{0, t, 0};
  while (size > 1.0 && r.doublings < thresholds::kKeyTimeMaxDoublings) {
    ++r.doublings;
    r.h *= 0.5;
    size *= 0.25;
  }
  // tail = (n + 1) y^n / (2n + 2)! for n = terms.
  double power = 1.0, factorial = 2.0;  // y^n, (2n + 2)!
  r.terms = 0;
  while (r.terms < thresholds::kKeyTimeTaylorTerms &&
         !(double(r.terms + 1) * power / factorial <= thresholds::kKeyTimeSeriesTail)) {
    ++r.terms;
    power *= size;
    factorial *= double(2 * r.terms + 1) * double(2 * r.terms + 2);
  }
  return r;
}

template <int D>
void horner(const Hom<D>& y, double h, int terms, CoshSinhc<D>* r) {
  const Hom<D> identity = Hom<D>::Identity();
  const auto y_top = y.template topRows<D>();
  r->c = identity, r->s = identity;
  // C = sum Y^k / (2k)!, S / h = sum Y^k / (2k + 1)!.
  for (int j = terms; j >= 1; --j) {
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
// a sum of outer products of the powers' columns and rows: with the rows of Y^q side by side
// (every b) as row q of R, Z = Hankel(gamma) R, and row i of L(Y, e_a e_b^T) for every b side by
// side is sum_p (Y^p)_ia Z_p: one axpy of a row of n^2 per term, a and i. The powers are bounded
// by |Y|_inf <= 1 and the coefficients positive, so the sums round as Horner's does.
template <int D>
void series_derivatives(const Hom<D>& y, double h, double dy, int terms, CoshSinhc<D>* r) {
  constexpr int n = D + 1;
  using Rows = Eigen::Matrix<double, 1, n * n>;               // e_b^T Y^q for every b, side by side
  std::array<Hom<D>, thresholds::kKeyTimeTaylorTerms> power;  // Y^0 .. Y^(terms - 1)
  std::array<Rows, thresholds::kKeyTimeTaylorTerms> rows, z_c, z_s;
  std::array<double, thresholds::kKeyTimeTaylorTerms + 1> gamma_c, gamma_s;
  const auto count = static_cast<std::size_t>(terms);
  power[0] = Hom<D>::Identity();
  for (std::size_t p = 1; p < count; ++p) {
    power[p].setZero();
    power[p].template topRows<D>() = y.template topRows<D>() * power[p - 1];
  }
  for (std::size_t q = 0; q < count; ++q)
    for (int b = 0; b < n; ++b) rows[q].template segment<n>(b * n) = power[q].row(b);
  gamma_c[0] = gamma_s[0] = 1.0;  // 1 / (2k)!, 1 / (2k + 1)!
  for (std::size_t k = 1; k <= count; ++k) {
    gamma_c[k] = gamma_c[k - 1] / double((2 * k) * (2 * k - 1));
    gamma_s[k] = gamma_s[k - 1] / double((2 * k + 1) * (2 * k));
  }
  for (std::size_t p = 0; p < count; ++p) {
    z_c[p].setZero();
    z_s[p].setZero();
    for (std::size_t q = 0; p + q < count; ++q) {
      z_c[p] += gamma_c[p + q + 1] * rows[q];
      z_s[p] += gamma_s[p + q + 1] * rows[q];
    }
    z_c[p] *= dy;
    z_s[p] *= dy * h;
  }
  const std::size_t unknowns = static_cast<std::size_t>(kUnknowns(D));
  r->dc.assign(unknowns, Hom<D>::Zero());
  r->ds.assign(unknowns, Hom<D>::Zero());
  for (int a = 0; a < D; ++a)
    for (int i = 0; i < D; ++i) {
      Rows row_c = Rows::Zero(), row_s = Rows::Zero();  // row i of L(Y, e_a e_b^T), every b
      for (std::size_t p = 0; p < count; ++p) {
        row_c += power[p](i, a) * z_c[p];
        row_s += power[p](i, a) * z_s[p];
      }
      for (int b = 0; b < n; ++b) {
        const auto j = static_cast<std::size_t>(a * n + b);
        r->dc[j].row(i) = row_c.template segment<n>(b * n);
        r->ds[j].row(i) = row_s.template segment<n>(b * n);
      }
    }
}

// One doubling of a direction's derivatives, dC <- 2 (dC C + C dC), dS <- 2 (dS C + S dC). In
// the directions of K's last column (`in_column`) dC = [[0, l], [0, 0]] and dS likewise, exactly
// (series_derivatives: e_D^T Y^q = 0 for q >= 1; f(K)'s linear block depends on K's alone),
// and with C = [[C_l, c], [0, 1]], S = [[S_l, s], [0, h]] only the column moves, to
// 2 (l + C_l l) and 2 (l_S + S_l l): a quarter of the directions at a few percent of the cost.
template <int D>
void double_derivative(const Hom<D>& c, const Hom<D>& s, bool in_column, Hom<D>* dc, Hom<D>* ds) {
  if (in_column) {
    const Eigen::Matrix<double, D + 1, 1> l = dc->col(D);  // (l, 0)
    dc->template topRightCorner<D, 1>() =
        2.0 * (l.template head<D>() + c.template topRows<D>() * l);
    ds->template topRightCorner<D, 1>() =
        2.0 * (ds->template topRightCorner<D, 1>() + s.template topRows<D>() * l);
    return;
  }
  const Hom<D> old_dc = *dc;
  dc->template topRows<D>() =
      2.0 * (old_dc.template topRows<D>() * c + c.template topRows<D>() * old_dc);
  ds->template topRows<D>() =
      2.0 * (ds->template topRows<D>() * c + s.template topRows<D>() * old_dc);
}

// The doublings, with the derivatives by the product rule (the block-triangular identity
// f([[K, E], [0, K]]) = [[f(K), L_f(K, E)], [0, f(K)]] carried out block by block).
template <int D>
CoshSinhc<D> series(const Hom<D>& k, double t, bool derivatives, double scale) {
  const Halved halved = halving<D>(k, t);
  const double h = halved.h;
  const Hom<D> y = h * h * k, identity = Hom<D>::Identity();
  CoshSinhc<D> r;
  horner<D>(y, h, halved.terms, &r);
  if (derivatives) series_derivatives<D>(y, h, h * h * scale, halved.terms, &r);
  const std::size_t n = r.dc.size();
  for (int m = 0; m < halved.doublings; ++m) {
    for (std::size_t i = 0; i < n; ++i)
      double_derivative<D>(r.c, r.s, i % (D + 1) == D, &r.dc[i], &r.ds[i]);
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
