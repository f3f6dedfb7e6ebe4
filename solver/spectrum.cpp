#include "solver/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "solver/thresholds.hpp"

namespace uam {

// spectrum_2x2 for entries of size at most 1.
static Spectrum spectrum_2x2_unit(const Eigen::Matrix2d& x) {
  const double tau = 0.5 * (x(0, 0) + x(1, 1));
  const double half_diff = 0.5 * (x(0, 0) - x(1, 1));
  const double delta = half_diff * half_diff + x(0, 1) * x(1, 0);
  Spectrum s;
  if (delta < 0.0) {
    const double w = std::sqrt(-delta);
    s.node[0] = cplx(tau, w);
    s.node[1] = cplx(tau, -w);
    s.size = 2;
    s.has_pair = true;
    return s;
  }
  const double root = std::sqrt(delta);
  const double q = tau + std::copysign(root, tau);
  const double det = x(0, 0) * x(1, 1) - x(0, 1) * x(1, 0);
  // The other root as det / q or as tau - sign(tau) root, whichever has the smaller rounding
  // bound: det carries eps (|x00 x11| + |x01 x10|) absolute, which det / q divides by |q|; the
  // difference carries eps (|tau| + root). det / q wins for a small eigenvalue beside a large one
  // (no cancellation in the difference); the difference wins when both are small (a nearly
  // nilpotent block, e.g. the log of a shear: there det is rounding alone and det / q garbage).
  const double bound_quotient = (std::abs(x(0, 0) * x(1, 1)) + std::abs(x(0, 1) * x(1, 0)));
  const double bound_difference = (std::abs(tau) + root) * std::abs(q);
  s.push_real(q);
  s.push_real(bound_quotient < bound_difference ? det / q : tau - std::copysign(root, tau));
  return s;
}

namespace {

// Sum of the principal 2x2 minors of a 3x3 matrix (second coefficient of its char. polynomial).
double principal_minors(const Eigen::Matrix3d& b) {
  return b(0, 0) * b(1, 1) - b(0, 1) * b(1, 0) + b(0, 0) * b(2, 2) - b(0, 2) * b(2, 0) +
         b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1);
}

// The eigenvector of mu is orthogonal to the rows of X - mu I: the largest cross product of two
// rows, refined by inverse iteration. It is accepted when its residual |(X - mu I) v| is below
// kDeflationResidual |X|: then v is an exact eigenvector of a matrix within that relative distance
// of X, so working on Q^T X Q = [[mu, w^T], [0, B]] (dropping the residual) is backward stable.
// (Near a triple eigenvalue the residual of this v is the cube of mu's error, still tiny.) Returns
// the orthonormal basis [v, u1, u2], or nothing (X = mu I, or a residual too large). The root of
// the cubic carries the rounding of its coefficients (of order eps |X|^3 for a large non-normal X);
// it is replaced by the Rayleigh quotient v^T X v of the refined v.
std::optional<Eigen::Matrix3d> deflation_basis(const Eigen::Matrix3d& x, double* mu) {
  constexpr double kDeflationResidual = thresholds::kDeflationResidual * thresholds::kEps;
  Eigen::Matrix3d y = x - *mu * Eigen::Matrix3d::Identity();
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Eigen::Vector3d c = y.row(i).transpose().cross(y.row(j).transpose());
      if (c.squaredNorm() > best.squaredNorm()) best = c;
    }
  if (!(best.squaredNorm() > 0.0)) return std::nullopt;
  Eigen::Vector3d v = best.normalized();
  // Inverse iteration, (X - mu I) z = v: whatever the conditioning of the eigenvector, the
  // normalised solution has a residual of order eps |X| (the backward stability of the solve).
  const double limit = kDeflationResidual * x.norm();
  for (int it = 0; it < 3 && !((y * v).norm() <= limit); ++it) {
    const Eigen::Vector3d z = y.partialPivLu().solve(v);
    if (!z.allFinite() || !(z.squaredNorm() > 0.0)) break;
    v = z.normalized();
    const double rayleigh = v.dot(x * v);
    y = x - rayleigh * Eigen::Matrix3d::Identity();
    *mu = rayleigh;
  }
  if (!((y * v).norm() <= limit)) return std::nullopt;
  int axis = 0;
  v.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d u1 = v.cross(Eigen::Vector3d::Unit(axis)).normalized();
  Eigen::Matrix3d q;
  q << v, u1, v.cross(u1);
  return q;
}

}  // namespace

// spectrum_3x3 for entries of size at most 1.
static Spectrum spectrum_3x3_unit(const Eigen::Matrix3d& x) {
  // Shift to the traceless B = X - m I: its characteristic polynomial is y^3 + p y + q.
  // B is itself brought to unit size (nearly scalar X: B tiny, its p^3 and q^2 underflow).
  const double m = x.trace() / 3.0;
  const Eigen::Matrix3d shifted = x - m * Eigen::Matrix3d::Identity();
  const double b_scale = shifted.cwiseAbs().maxCoeff();
  const Eigen::Matrix3d b = b_scale > 0.0 ? (shifted / b_scale).eval() : shifted;
  const double p = principal_minors(b);
  const double q = -b.determinant();
  const double disc = 0.25 * q * q + p * p * p / 27.0;

  double y0;  // one real root of y^3 + p y + q, the most isolated one
  if (disc > 0.0) {
    // One real root (Cardano), written without cancellation: y0 = a - p / (3 a).
    const double a = -std::copysign(std::cbrt(0.5 * std::abs(q) + std::sqrt(disc)), q);
    y0 = a != 0.0 ? a - p / (3.0 * a) : 0.0;
  } else if (p < 0.0) {
    // Three real roots 2 r cos(phi/3 - 2 pi k / 3); the one of largest modulus is taken.
    const double r = std::sqrt(-p / 3.0);
    const double arg = std::clamp(-0.5 * q / (r * r * r), -1.0, 1.0);
    const double phi = std::acos(arg);
    const double c0 = std::cos(phi / 3.0);
    const double c2 = std::cos((phi + 4.0 * std::numbers::pi) / 3.0);
    y0 = 2.0 * r * (std::abs(c0) >= std::abs(c2) ? c0 : c2);
  } else {
    y0 = 0.0;  // p = q = 0: a triple root at the shift
  }
  // Newton polish of the real root (kept only while the residual decreases).
  for (int it = 0; it < 3; ++it) {
    const double f = (y0 * y0 + p) * y0 + q;
    const double df = 3.0 * y0 * y0 + p;
    if (df == 0.0) break;
    const double y1 = y0 - f / df;
    if (std::abs((y1 * y1 + p) * y1 + q) >= std::abs(f)) break;
    y0 = y1;
  }
  // Deflated quadratic y^2 + y0 y + P: sum -y0, product P = y0^2 + p = -q / y0;
  // take the form with the smaller rounding bound.
  double prod = y0 * y0 + p;
  if (y0 != 0.0) {
    const double bound_sum = y0 * y0 + std::abs(p);
    const double bound_div = std::abs(q / y0);
    if (bound_div < bound_sum) prod = -q / y0;
  }
  if (b_scale > 0.0) y0 *= b_scale, prod *= b_scale * b_scale;
  double mu = m + y0;
  const double centre = m - 0.5 * y0;  // mean of the other two eigenvalues
  const double delta = 0.25 * y0 * y0 - prod;
  // Distance from mu to the other two, relative to the spectrum (thresholds::kIsolatedRoot).
  constexpr double kIsolated = thresholds::kIsolatedRoot;
  const cplx pair_root = std::sqrt(cplx(delta, 0.0));
  const double separation =
      std::min(std::abs(mu - (centre + pair_root)), std::abs(mu - (centre - pair_root)));
  Spectrum s;
  // When mu is well separated, the other two are the eigenvalues of the 2x2 block
  // B = U^T X U on the orthogonal complement of mu's eigenvector: their discriminant
  // ((b00 - b11) / 2)^2 + b01 b10 keeps the relative accuracy of a small imaginary part (a turn
  // near a half turn) that tau^2 - prod of the cubic's coefficients loses, and the basis lets
  // matrix functions work on the blocks (matrix_function.hpp).
  const auto basis = separation > kIsolated * std::max({std::abs(mu), std::abs(centre + pair_root),
                                                        std::abs(centre - pair_root)})
                         ? deflation_basis(x, &mu)
                         : std::nullopt;
  if (basis) {
    const Eigen::Matrix2d block = basis->rightCols<2>().transpose() * x * basis->rightCols<2>();
    s = spectrum_2x2_unit(block);
    s.push_real(mu);
    s.deflated = true;
    s.deflation = *basis;
    return s;
  }
  if (delta < 0.0) {
    const double w = std::sqrt(-delta);
    s.node[0] = cplx(centre, w);
    s.node[1] = cplx(centre, -w);
    s.size = 2;
    s.has_pair = true;
    s.push_real(mu);
  } else {
    const double root = std::sqrt(delta);
    s.push_real(centre + root);
    s.push_real(centre - root);
    s.push_real(mu);
  }
  return s;
}

// The eigenvalues of s Y are s times those of Y: computing them for Y = X / max|x_ij| keeps
// the squares and cubes of the formulas within range for entries up to the largest double.
template <class M, class F>
static Spectrum scaled(const M& x, F unit) {
  const double s = x.cwiseAbs().maxCoeff();
  if (!(s > 0.0) || !std::isfinite(s)) return unit(x);
  Spectrum r = unit((x / s).eval());
  for (int k = 0; k < r.size; ++k) r.node[k] *= s;
  return r;
}

Spectrum spectrum_2x2(const Eigen::Matrix2d& x) {
  return scaled(x, [](const Eigen::Matrix2d& y) { return spectrum_2x2_unit(y); });
}

Spectrum spectrum_3x3(const Eigen::Matrix3d& x) {
  return scaled(x, [](const Eigen::Matrix3d& y) { return spectrum_3x3_unit(y); });
}

namespace {

// max |entry|, the size the products below are compared in.
template <class M>
double max_entry(const M& m) {
  return m.cwiseAbs().maxCoeff();
}

// prod (M - z_i I) over the first n nodes, in real arithmetic (a conjugate pair first, as
// Spectrum orders it: (M - Re z)^2 + (Im z)^2).
template <int N>
Eigen::Matrix<double, N, N> node_product(const Eigen::Matrix<double, N, N>& m, const Spectrum& s,
                                         int n) {
  using Mat = Eigen::Matrix<double, N, N>;
  const Mat id = Mat::Identity();
  Mat p = id;
  int k = 0;
  if (s.has_pair && n >= 2) {
    const Mat shifted = m - s.node[0].real() * id;
    const double im = s.node[0].imag();
    p = shifted * shifted + (im * im) * id;
    k = 2;
  }
  for (; k < n; ++k) p = (p * (m - s.node[k].real() * id)).eval();
  return p;
}

// s with nodes [first, first + count) replaced by `mean` (real).
Spectrum merged(Spectrum s, int first, int count, double mean) {
  for (int k = first; k < first + count; ++k) s.node[k] = cplx(mean, 0.0);
  if (first == 0) s.has_pair = false;
  return s;
}

// Whether merging is kept. A rounded Jordan block has both node products at rounding level,
// whichever way rounding scattered its nodes; a distinct pair d apart (a rotation near a half
// turn) has the original product at rounding level and the merged one ~d^2. So the merge is
// kept when its product is at most kMergeFactor times the original's, or within the rounding
// that M itself carries, kMergeRounding eps |M| times the sizes of the other factors
// (`factors`: the product of |M - z I| over all factors but one).
bool better_merged(double merged_size, double original_size, double m_size, double factors) {
  return merged_size <= thresholds::kMergeFactor * original_size ||
         merged_size <= thresholds::kMergeRounding * thresholds::kEps * m_size * factors;
}

template <int N>
double shifted_size(const Eigen::Matrix<double, N, N>& m, double c) {
  return max_entry(Eigen::Matrix<double, N, N>(m - c * Eigen::Matrix<double, N, N>::Identity()));
}

// Whether nodes i and j are close enough to be tried as one multiple eigenvalue.
bool close_nodes(const Spectrum& s, int i, int j, double m_size) {
  return std::abs(s.node[i] - s.node[j]) <= thresholds::kMergeSpread * m_size;
}

// s with nodes 0 and 1, the eigenvalues of the 2x2 block b, merged at tr(b) / 2 where
// better_merged keeps it (m_size: the size of the matrix b belongs to).
Spectrum merged_pair(const Eigen::Matrix2d& b, const Spectrum& s, double m_size) {
  const double c = 0.5 * b.trace();
  const Spectrum candidate = merged(s, 0, 2, c);
  return better_merged(max_entry(node_product<2>(b, candidate, 2)),
                       max_entry(node_product<2>(b, s, 2)), m_size, shifted_size<2>(b, c))
             ? candidate
             : s;
}

}  // namespace

Spectrum merged_clusters(const Eigen::Matrix2d& m, const Spectrum& s) {
  const double size = max_entry(m);
  if (!(size > 0.0) || !std::isfinite(size) || !close_nodes(s, 0, 1, size)) return s;
  return merged_pair(m, s, size);
}

Spectrum merged_clusters(const Eigen::Matrix3d& m, const Spectrum& s) {
  const double size = max_entry(m);
  if (!(size > 0.0) || !std::isfinite(size)) return s;
  if (s.deflated) {
    // node[2] is isolated: only the 2x2 block B on the complement of its eigenvector may hold
    // a multiple eigenvalue; B is what the deflated evaluation interpolates.
    const Eigen::Matrix<double, 3, 2> u = s.deflation.rightCols<2>();
    if (!close_nodes(s, 0, 1, size)) return s;
    return merged_pair(Eigen::Matrix2d(u.transpose() * m * u), s, size);
  }
  // Nodes 0 and 1 are the closest pair (a conjugate pair, or the two reals beside the most
  // isolated one); the candidates merge them, or all three.
  if (!close_nodes(s, 0, 1, size)) return s;
  Spectrum best = s;
  double best_size = max_entry(node_product<3>(m, s, 3));
  const double pair_mean = 0.5 * (s.node[0].real() + s.node[1].real());
  const Spectrum pair = merged(s, 0, 2, pair_mean);
  if (const double r = max_entry(node_product<3>(m, pair, 3)); better_merged(
          r, best_size, size, shifted_size<3>(m, pair_mean) * shifted_size<3>(m, s.node[2].real())))
    best = pair, best_size = r;
  if (close_nodes(s, 0, 2, size) && close_nodes(s, 1, 2, size)) {
    const double mean = m.trace() / 3.0;
    const Spectrum all = merged(s, 0, 3, mean);
    const double shifted = shifted_size<3>(m, mean);
    if (better_merged(max_entry(node_product<3>(m, all, 3)), best_size, size, shifted * shifted))
      best = all;
  }
  return best;
}

}  // namespace uam
