#include "reference/thesis.hpp"

#include <Eigen/LU>
#include <cmath>
#include <optional>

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

// The 6 x 6 translation system's solution (c5, c6, S1, S2, S3, S4), or nothing when singular.
std::optional<Eigen::Matrix<C, 6, 1>> solve_translation(const Eigen::Matrix<C, 6, 6>& m,
                                                        const Eigen::Matrix<C, 6, 1>& rhs) {
  const Eigen::FullPivLU<Eigen::Matrix<C, 6, 6>> lu(m);
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::Matrix<C, 6, 1>(lu.solve(rhs));
}

// The vertices of a frame: the origin and the origin plus each edge.
Vertices<2> vertices_of_frame(const Hom<2>& f) {
  Vertices<2> v;
  v.col(0) = f.block<2, 1>(0, 2);
  v.col(1) = v.col(0) + f.block<2, 1>(0, 0);
  v.col(2) = v.col(0) + f.block<2, 1>(0, 1);
  return v;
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
  const auto u = solve_translation(m, rhs);
  if (!u) {
    fail("3.59", "the 6 x 6 translation system is singular");
    return;
  }
  c5_ = (*u)(0);
  c6_ = (*u)(1);
  s1_ = (*u)(2);
  s2_ = (*u)(3);
  s3_ = (*u)(4);
  s4_ = (*u)(5);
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
  return vertices_of_frame(f0_ * relative_pose(t));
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

namespace uam::reference {

bool ThesisCase2::fail(const char* equation, const char* reason) {
  if (breakdown_.equation.empty()) breakdown_ = {equation, reason};
  return false;
}

ThesisCase2::ThesisCase2(const Vertices<2>& p0, const Vertices<2>& pm, const Vertices<2>& p1,
                         Printing printing) {
  f0_ = frame_of(p0);
  const Hom<2> f0_inv = f0_.inverse();
  const Hom<2> g1 = f0_inv * frame_of(p1), gm = f0_inv * frame_of(pm);
  const C a11 = g1(0, 0), a12 = g1(0, 1), a21 = g1(1, 0), a22 = g1(1, 1);
  const C m11 = gm(0, 0), m12 = gm(0, 1), m21 = gm(1, 0), m22 = gm(1, 1);
  const C p1c = m11 * a21 - (a11 + 1.0) * m21;                                  // 5.57
  const C p2c = (a22 + 1.0) * m12 - m22 * a12;                                  // 5.58
  const C p3c = (a11 + 1.0) * m22 + a12 * m21 - (a22 + 1.0) * m11 - a21 * m12;  // 5.59
  if (p1c == 0.0 || p2c == 0.0) {
    fail("5.62", "P1 = 0 or P2 = 0: the quadratics degenerate");
    return;
  }
  // 5.62: P1 u^2 + P3 u + P2 = 0; 5.63: P2 v^2 - P3 v + P1 = 0. The other root of each belongs
  // to the other eigen-direction (u' = -1/v, v' = -1/u), so v is the root away from -1/u.
  const C du = std::sqrt(p3c * p3c - 4.0 * p1c * p2c);
  u_ = (-p3c + du) / (2.0 * p1c);
  const C va = (p3c + du) / (2.0 * p2c), vb = (p3c - du) / (2.0 * p2c);
  v_ = std::abs(va + 1.0 / u_) > std::abs(vb + 1.0 / u_) ? va : vb;
  if (du == 0.0) {
    fail("5.62", "a double root: the two eigen-directions coincide");
    return;
  }
  // (sqrt(dc) + z) / c2 = 1 / v, (sqrt(dc) - z) / c2 = u, (sqrt(dc) - z) / c3 = v,
  // (sqrt(dc) + z) / c3 = 1 / u (from c2 c3 = (sqrt(dc) + z)(sqrt(dc) - z)).
  const C y_c2 = (u_ + 1.0 / v_) / 2.0, y_c3 = (v_ + 1.0 / u_) / 2.0;
  const C r1 = (m11 + m12 * v_) / (a11 + a12 * v_ + 1.0);  // 5.64
  const C r2 = (m11 - m12 / u_) / (a11 - a12 / u_ + 1.0);  // 5.65
  auto lambda = [](C a, C b, C c) {                        // 5.89-5.90, 5.108-5.109
    return 2.0 * std::acosh((4.0 * a * a + 4.0 * b * b - c * c) / (8.0 * a * b));
  };
  l1_ = lambda(2.0 * y_c2 * r1, 2.0 * y_c2,
               4.0 * y_c2 * (a11 * r1 - m11) + 4.0 * y_c3 * (a12 * r1 - m12) * u_);
  l3_ = lambda(2.0 * y_c2 * r2, 2.0 * y_c2,
               4.0 * y_c2 * (a11 * r2 - m11) - 4.0 * y_c3 * (a12 * r2 - m12) / v_);
  y_ = printing == Printing::kAsPrinted ? (l1_ - l3_) / 2.0               // 5.112
                                        : (l1_ * l1_ - l3_ * l3_) / 2.0;  // from 5.110-5.111
  if (y_ == 0.0 || l1_ == 0.0 || l3_ == 0.0) {
    fail("5.112", "sqrt(dc) = 0 or lambda = 0");
    return;
  }
  c2_ = y_ / y_c2;
  c3_ = y_ / y_c3;
  z_ = y_ - u_ * c2_;

  // The initial velocity: 5.66 and 5.68 for a'(0), b'(0); 5.67 and 5.69 for e'(0), d'(0).
  const C o1 = std::exp(l1_) - std::exp(-l1_), o3 = std::exp(l3_) - std::exp(-l3_);
  const C e1 = std::exp(l1_) + std::exp(-l1_), e3 = std::exp(l3_) + std::exp(-l3_);
  const C s1 = o1 / l1_, s3 = o3 / l3_;
  auto solve2 = [&](C m00, C m01, C m10, C m11_, C r0, C r1_, C* x0, C* x1) {
    const C det = m00 * m11_ - m01 * m10;
    if (det == 0.0) return fail("5.66", "the system for the initial velocity is singular");
    *x0 = (r0 * m11_ - m01 * r1_) / det;
    *x1 = (m00 * r1_ - m10 * r0) / det;
    return true;
  };
  const C last67 = printing == Printing::kAsPrinted ? v_ : 1.0 / u_;  // (sqrt(dc) -/+ z) / c3
  if (!solve2(1.0 / v_ * s1 + u_ * s3, s1 - s3, s1 - s3, v_ * s1 + 1.0 / u_ * s3,
              4.0 * a11 * y_ / c2_ - 1.0 / v_ * e1 - u_ * e3, 4.0 * a12 * y_ / c3_ - (e1 - e3),
              &ap_, &bp_))
    return;
  if (!solve2(v_ * s1 + 1.0 / u_ * s3, s1 - s3, s1 - s3, 1.0 / v_ * s1 + u_ * s3,
              4.0 * a22 * y_ / c3_ - v_ * e1 - last67 * e3, 4.0 * a21 * y_ / c2_ - (e1 - e3), &ep_,
              &dp_))
    return;

  // 5.117-5.118 at t = 0, 1/2, 1 for (c5, c6, S1, S2, S3, S4).
  Eigen::Matrix<C, 6, 6> m = Eigen::Matrix<C, 6, 6>::Zero();
  Eigen::Matrix<C, 6, 1> rhs;
  const double times[] = {0.0, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    C a2, b2, d2, e2;
    double_integrals(times[i], &a2, &b2, &d2, &e2);
    m.row(i) << a2, b2, times[i], 1.0, 0.0, 0.0;
    m.row(3 + i) << d2, e2, 0.0, 0.0, times[i], 1.0;
  }
  rhs << 0.0, gm(0, 2), g1(0, 2), 0.0, gm(1, 2), g1(1, 2);
  const auto u = solve_translation(m, rhs);
  if (!u) {
    fail("5.117", "the 6 x 6 translation system is singular");
    return;
  }
  c5_ = (*u)(0);
  c6_ = (*u)(1);
  s1_ = (*u)(2);
  s2_ = (*u)(3);
  s3_ = (*u)(4);
  s4_ = (*u)(5);
  for (C q : {c2_, c3_, z_, l1_ * l1_ + l3_ * l3_, ap_, bp_, dp_, ep_, c5_, c6_}) {
    if (!finite(q)) {
      fail("5.66", "a non-finite coefficient");
      return;
    }
    imaginary_ = std::max(imaginary_, std::abs(q.imag()));
  }
}

void ThesisCase2::linear(double t, C* a, C* b, C* d, C* e) const {
  const C y = y_, z = z_, l1 = l1_, l3 = l3_, c2 = c2_, c3 = c3_;
  const C p1 = std::exp(t * l1), m1 = std::exp(-t * l1), p3 = std::exp(t * l3),
          m3 = std::exp(-t * l3);
  // 5.21, 5.23, 5.24, 5.22.
  *a = (p1 * ((y + z) + (y + z) * ap_ / l1 + c2 * bp_ / l1) +
        m1 * ((y + z) - (y + z) * ap_ / l1 - c2 * bp_ / l1) +
        p3 * ((y - z) + (y - z) * ap_ / l3 - c2 * bp_ / l3) +
        m3 * ((y - z) - (y - z) * ap_ / l3 + c2 * bp_ / l3)) /
       (4.0 * y);
  *b = (p1 * (c3 + c3 * ap_ / l1 + (y - z) * bp_ / l1) +
        m1 * (c3 - c3 * ap_ / l1 - (y - z) * bp_ / l1) +
        p3 * (-c3 - c3 * ap_ / l3 + (y + z) * bp_ / l3) +
        m3 * (-c3 + c3 * ap_ / l3 - (y + z) * bp_ / l3)) /
       (4.0 * y);
  *d = (p1 * (c2 + (y + z) * dp_ / l1 + c2 * ep_ / l1) +
        m1 * (c2 - (y + z) * dp_ / l1 - c2 * ep_ / l1) +
        p3 * (-c2 + (y - z) * dp_ / l3 - c2 * ep_ / l3) +
        m3 * (-c2 - (y - z) * dp_ / l3 + c2 * ep_ / l3)) /
       (4.0 * y);
  *e = (p1 * ((y - z) + c3 * dp_ / l1 + (y - z) * ep_ / l1) +
        m1 * ((y - z) - c3 * dp_ / l1 - (y - z) * ep_ / l1) +
        p3 * ((y + z) - c3 * dp_ / l3 + (y + z) * ep_ / l3) +
        m3 * ((y + z) + c3 * dp_ / l3 - (y + z) * ep_ / l3)) /
       (4.0 * y);
}

void ThesisCase2::double_integrals(double t, C* a, C* b, C* d, C* e) const {
  const C y = y_, l1 = l1_, l3 = l3_;
  const C q1 = 1.0 / v_, q2 = u_, q3 = v_, q4 = 1.0 / u_;  // (y+z)/c2, (y-z)/c2, (y-z)/c3, (y+z)/c3
  const C p1 = std::exp(t * l1) / (l1 * l1), m1 = std::exp(-t * l1) / (l1 * l1),
          p3 = std::exp(t * l3) / (l3 * l3), m3 = std::exp(-t * l3) / (l3 * l3);
  // 5.119-5.122 with const1 .. const16 (5.123-5.138).
  *a = c2_ / (4.0 * y) *
       ((q1 + q1 * ap_ / l1 + bp_ / l1) * p1 + (q1 - q1 * ap_ / l1 - bp_ / l1) * m1 +
        (q2 + q2 * ap_ / l3 - bp_ / l3) * p3 + (q2 - q2 * ap_ / l3 + bp_ / l3) * m3);
  *b = c3_ / (4.0 * y) *
       ((1.0 + ap_ / l1 + q3 * bp_ / l1) * p1 + (1.0 - ap_ / l1 - q3 * bp_ / l1) * m1 +
        (-1.0 - ap_ / l3 + q4 * bp_ / l3) * p3 + (-1.0 + ap_ / l3 - q4 * bp_ / l3) * m3);
  *d = c2_ / (4.0 * y) *
       ((1.0 + q1 * dp_ / l1 + ep_ / l1) * p1 + (1.0 - q1 * dp_ / l1 - ep_ / l1) * m1 +
        (-1.0 + q2 * dp_ / l3 - ep_ / l3) * p3 + (-1.0 - q2 * dp_ / l3 + ep_ / l3) * m3);
  *e = c3_ / (4.0 * y) *
       ((q3 + dp_ / l1 + q3 * ep_ / l1) * p1 + (q3 - dp_ / l1 - q3 * ep_ / l1) * m1 +
        (q4 - dp_ / l3 + q4 * ep_ / l3) * p3 + (q4 + dp_ / l3 - q4 * ep_ / l3) * m3);
}

Hom<2> ThesisCase2::relative_pose(double t) const {
  C a, b, d, e, a2, b2, d2, e2;
  linear(t, &a, &b, &d, &e);
  double_integrals(t, &a2, &b2, &d2, &e2);
  Hom<2> g = Hom<2>::Identity();
  g(0, 0) = a.real();
  g(0, 1) = b.real();
  g(1, 0) = d.real();
  g(1, 1) = e.real();
  g(0, 2) = (c5_ * a2 + c6_ * b2 + s1_ * t + s2_).real();  // 5.117
  g(1, 2) = (c5_ * d2 + c6_ * e2 + s3_ * t + s4_).real();  // 5.118
  return g;
}

Vertices<2> ThesisCase2::vertices(double t) const {
  return vertices_of_frame(f0_ * relative_pose(t));
}

}  // namespace uam::reference
