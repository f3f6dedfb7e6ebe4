#include "solver/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uam {

Spectrum spectrum_2x2(const Eigen::Matrix2d& x) {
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
// rows. It is used only when that cross product is at least kSeparated |X - mu I|^2, i.e. when
// mu is separated from the other eigenvalues by about a hundredth of the matrix's scale;
// closer, the eigenvector is ill-conditioned and the cubic's coefficients are the better data.
void refine_pair(const Eigen::Matrix3d& x, double mu, double* centre, double* delta) {
  constexpr double kSeparated = 1e-2;
  const Eigen::Matrix3d y = x - mu * Eigen::Matrix3d::Identity();
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const Eigen::Vector3d c = y.row(i).transpose().cross(y.row(j).transpose());
      if (c.squaredNorm() > best.squaredNorm()) best = c;
    }
  const double scale = y.squaredNorm();
  if (!(best.norm() >= kSeparated * scale) || scale == 0.0) return;
  const Eigen::Vector3d v = best.normalized();
  // An orthonormal basis u1, u2 of the plane orthogonal to v.
  int axis = 0;
  v.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d u1 = v.cross(Eigen::Vector3d::Unit(axis)).normalized();
  const Eigen::Vector3d u2 = v.cross(u1);
  Eigen::Matrix<double, 3, 2> u;
  u << u1, u2;
  const Eigen::Matrix2d b = u.transpose() * x * u;
  const double half_diff = 0.5 * (b(0, 0) - b(1, 1));
  *centre = 0.5 * (b(0, 0) + b(1, 1));
  *delta = half_diff * half_diff + b(0, 1) * b(1, 0);
}

}  // namespace

Spectrum spectrum_3x3(const Eigen::Matrix3d& x) {
  // Shift to the traceless B = X - m I: its characteristic polynomial is y^3 + p y + q.
  const double m = x.trace() / 3.0;
  const Eigen::Matrix3d b = x - m * Eigen::Matrix3d::Identity();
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
  double centre = m - 0.5 * y0;  // mean of the other two eigenvalues
  double delta = 0.25 * y0 * y0 - prod;
  const double mu = m + y0;
  // When mu is well separated, the other two are the eigenvalues of the 2x2 block
  // B = U^T X U on the orthogonal complement of mu's eigenvector, whose discriminant
  // ((b00 - b11) / 2)^2 + b01 b10 keeps the relative accuracy of a small imaginary part (a turn
  // near a half turn) that tau^2 - prod of the cubic's coefficients loses.
  refine_pair(x, mu, &centre, &delta);
  Spectrum s;
  if (delta < 0.0) {
    const double w = std::sqrt(-delta);
    s.node[0] = cplx(centre, w);
    s.node[1] = cplx(centre, -w);
    s.size = 2;
    s.has_pair = true;
    s.push_real(mu);
  } else {
    const double root = std::sqrt(delta);
    s.push_real(mu);
    s.push_real(centre + root);
    s.push_real(centre - root);
  }
  return s;
}

}  // namespace uam
