#include "reference/thesis.hpp"

#include <Eigen/LU>
#include <cmath>

namespace uam::reference {

namespace {

using C = std::complex<double>;

Hom<2> frame_of(const Vertices<2>& p) {
  Hom<2> f = Hom<2>::Identity();
  f.block<2, 1>(0, 0) = p.col(1) - p.col(0);
  f.block<2, 1>(0, 1) = p.col(2) - p.col(0);
  f.block<2, 1>(0, 2) = p.col(0);
  return f;
}

// e^{t l} + e^{-t l}, as printed.
C even(C l, double t) { return std::exp(t * l) + std::exp(-t * l); }

bool finite(C x) { return std::isfinite(x.real()) && std::isfinite(x.imag()); }

}  // namespace

bool ThesisCase1::fail(const char* equation, const char* reason) {
  if (breakdown_.equation.empty()) breakdown_ = {equation, reason};
  return false;
}

ThesisCase1::ThesisCase1(const Vertices<2>& p0, const Vertices<2>& p1) {
  f0_ = frame_of(p0);
  const Hom<2> g1 = f0_.inverse() * frame_of(p1);
  const C a11 = g1(0, 0), a12 = g1(0, 1), a21 = g1(1, 0), a22 = g1(1, 1);
  const C s = std::sqrt((a11 - a22) * (a11 - a22) + 4.0 * a12 * a21);
  s_ = s;
  if (s == 0.0) {
    fail("3.41", "(a11 - a22)^2 + 4 a12 a21 = 0 (a repeated eigenvalue)");
    return;
  }
  if (a21 == 0.0) {
    fail("3.32", "a21 = 0");
    return;
  }
  l1_ = std::acosh((a11 + a22 + s) / 2.0);    // 3.45
  l3_ = std::acosh((a11 + a22 - s) / 2.0);    // 3.48
  const C x = (l1_ * l1_ + l3_ * l3_) / 2.0;  // 3.49
  y_ = (l1_ * l1_ - l3_ * l3_) / 2.0;         // 3.50, y = sqrt(dc)
  if (y_ == 0.0) {
    fail("3.61", "sqrt(dc) = 0");
    return;
  }
  if (l1_ == 0.0 || l3_ == 0.0) {
    fail("3.69", "lambda = 0 (an eigenvalue 1 of G1)");
    return;
  }
  c2_ = 2.0 * a21 * y_ / s;              // 3.41
  c3_ = c2_ * a12 / a21;                 // 3.33
  z_ = (a11 - a22) * c2_ / (2.0 * a21);  // 3.32
  c1_ = x + z_;                          // 3.51
  c4_ = x - z_;                          // 3.52

  // The 6 x 6 system for (c5, c6, S1, S2, S3, S4) from 3.57-3.60 with the single integrals
  // 3.65-3.68 (zero at t = 0, so the rows for c'(0) = f'(0) = 0 read S1 = S3 = 0).
  Eigen::Matrix<C, 6, 6> m = Eigen::Matrix<C, 6, 6>::Zero();
  Eigen::Matrix<C, 6, 1> rhs = Eigen::Matrix<C, 6, 1>::Zero();
  m(0, 2) = 1.0;                                 // c'(0) = 0
  m(1, 4) = 1.0;                                 // f'(0) = 0
  m.row(2) << a2(0), b2(0), 0.0, 1.0, 0.0, 0.0;  // c(0) = 0
  m.row(3) << d2(0), e2(0), 0.0, 0.0, 0.0, 1.0;  // f(0) = 0
  m.row(4) << a2(1), b2(1), 1.0, 1.0, 0.0, 0.0;  // c(1) = tx
  m.row(5) << d2(1), e2(1), 0.0, 0.0, 1.0, 1.0;  // f(1) = ty
  rhs(4) = g1(0, 2);
  rhs(5) = g1(1, 2);
  const Eigen::FullPivLU<Eigen::Matrix<C, 6, 6>> lu(m);
  if (!lu.isInvertible()) {
    fail("3.59", "the 6 x 6 translation system is singular");
    return;
  }
  const Eigen::Matrix<C, 6, 1> u = lu.solve(rhs);
  c5_ = u(0);
  c6_ = u(1);
  s1_ = u(2);
  s2_ = u(3);
  s3_ = u(4);
  s4_ = u(5);
  for (C v : {c1_, c2_, c3_, c4_, c5_, c6_}) {
    if (!finite(v)) {
      fail("3.41", "a non-finite coefficient");
      return;
    }
    imaginary_ = std::max(imaginary_, std::abs(v.imag()));
  }
}

// 3.61-3.64.
C ThesisCase1::a(double t) const {
  return (even(l1_, t) * (y_ + z_) + even(l3_, t) * (y_ - z_)) / (4.0 * y_);
}
C ThesisCase1::b(double t) const { return c3_ * (even(l1_, t) - even(l3_, t)) / (4.0 * y_); }
C ThesisCase1::d(double t) const { return c2_ * (even(l1_, t) - even(l3_, t)) / (4.0 * y_); }
C ThesisCase1::e(double t) const {
  return (even(l1_, t) * (y_ - z_) + even(l3_, t) * (y_ + z_)) / (4.0 * y_);
}
// 3.69-3.72.
C ThesisCase1::a2(double t) const {
  return (even(l1_, t) * (y_ + z_) / (l1_ * l1_) + even(l3_, t) * (y_ - z_) / (l3_ * l3_)) /
         (4.0 * y_);
}
C ThesisCase1::b2(double t) const {
  return c3_ * (even(l1_, t) / (l1_ * l1_) - even(l3_, t) / (l3_ * l3_)) / (4.0 * y_);
}
C ThesisCase1::d2(double t) const {
  return c2_ * (even(l1_, t) / (l1_ * l1_) - even(l3_, t) / (l3_ * l3_)) / (4.0 * y_);
}
C ThesisCase1::e2(double t) const {
  return (even(l1_, t) * (y_ - z_) / (l1_ * l1_) + even(l3_, t) * (y_ + z_) / (l3_ * l3_)) /
         (4.0 * y_);
}

Hom<2> ThesisCase1::relative_pose(double t) const {
  Hom<2> g = Hom<2>::Identity();
  g(0, 0) = a(t).real();
  g(0, 1) = b(t).real();
  g(1, 0) = d(t).real();
  g(1, 1) = e(t).real();
  g(0, 2) = (c5_ * a2(t) + c6_ * b2(t) + s1_ * t + s2_).real();  // 3.59
  g(1, 2) = (c5_ * d2(t) + c6_ * e2(t) + s3_ * t + s4_).real();  // 3.60
  return g;
}

Vertices<2> ThesisCase1::vertices(double t) const {
  const Hom<2> f = f0_ * relative_pose(t);
  Vertices<2> v;
  v.col(0) = f.block<2, 1>(0, 2);
  v.col(1) = v.col(0) + f.block<2, 1>(0, 0);
  v.col(2) = v.col(0) + f.block<2, 1>(0, 1);
  return v;
}

Hom<2> ThesisCase1::local_acceleration() const {
  Hom<2> k = Hom<2>::Zero();
  k(0, 0) = c1_.real();
  k(0, 1) = c3_.real();
  k(0, 2) = c5_.real();
  k(1, 0) = c2_.real();
  k(1, 1) = c4_.real();
  k(1, 2) = c6_.real();
  return k;
}

}  // namespace uam::reference
