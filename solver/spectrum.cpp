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
  s.push_real(q);
  s.push_real(q != 0.0 ? det / q : tau - root);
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
  constexpr double kDeflationResidual = 8.0 * thresholds::kEps;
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
  // Distance from mu to the other two, relative to the spectrum (not to the entries, which a
  // non-normal matrix may have far larger): deflation pays when mu is isolated; near a multiple
  // eigenvalue the Newton form on close nodes is the more accurate (matrix_function.hpp).
  constexpr double kIsolated = 1e-2;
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

}  // namespace uam
