// The thesis's own 2D closed form for a UAM from rest (case 1, sec. 3.4), transcribed as
// printed in complex arithmetic, as the thesis computes it, to compare with the robust closed
// form and to map where the printed formulas break down (docs/thesis-errata.md).
//
// Notation (thesis eqs. 3.14-3.26): A(t) = [[a, b, c], [d, e, f], [0, 0, 1]]; the rows of the
// linear part obey r'' = r [[c1, c3], [c2, c4]] (so K's linear block is M^T, docs/math.md) and the
// translation (c, f)'' = L(t) (c5, c6). G1 = [[a11, a12, tx], [a21, a22, ty], [0, 0, 1]].
//   s = sqrt((a11 - a22)^2 + 4 a12 a21),
//   lambda1 = acosh((a11 + a22 + s) / 2)              (3.45)
//   lambda3 = acosh((a11 + a22 - s) / 2)              (3.48)
//   x = (lambda1^2 + lambda3^2) / 2, y = sqrt(dc) = (lambda1^2 - lambda3^2) / 2   (3.49, 3.50)
//   c2 = 2 a21 y / s (3.41), c3 = c2 a12 / a21 (3.33), z = (a11 - a22) c2 / (2 a21) (3.32)
//   c1 = x + z, c4 = x - z                             (3.51, 3.52)
//   a(t) ... e(t) from 3.61-3.64, c(t), f(t) from 3.59-3.60 with the double integrals
//   3.69-3.72 and (c5, c6, S1..S4) from the 6 x 6 system c'(0) = f'(0) = 0, c(0) = f(0) = 0,
//   c(1) = tx, f(1) = ty (end of sec. 3.4).
#pragma once

#include <algorithm>
#include <complex>
#include <string>

#include "solver/types.hpp"

namespace uam::reference {

/// Where a printed formula divides by zero or leaves the reals, with the equation's number.
struct ThesisBreakdown {
  std::string equation;  // e.g. "3.33"
  std::string reason;    // e.g. "a21 = 0"
};

class ThesisCase1 {
 public:
  /// Transcribes the thesis for poses P0, P1; check ok() before evaluating.
  ThesisCase1(const Vertices<2>& p0, const Vertices<2>& p1);

  bool ok() const { return breakdown_.equation.empty(); }
  const ThesisBreakdown& breakdown() const { return breakdown_; }
  /// The real part of the thesis's A(t) (relative to P0) and its vertices.
  Hom<2> relative_pose(double t) const;
  Vertices<2> vertices(double t) const;
  /// K = [[c1, c3, c5], [c2, c4, c6], [0, 0, 0]] (real part) and the largest imaginary part of
  /// any of its entries (the thesis's answer is real only when that is negligible).
  Hom<2> local_acceleration() const;
  double imaginary_part() const { return imaginary_; }
  /// min(|lambda1|^2, |lambda3|^2): the double integrals 3.69-3.72 divide by it, so the printed
  /// formulas lose digits like eps over it (docs/thesis-errata.md).
  double smallest_lambda_squared() const { return std::min(std::norm(l1_), std::norm(l3_)); }
  /// |s| = |sqrt((a11 - a22)^2 + 4 a12 a21)|: 3.41 divides by it; at a defective G1 (a shear)
  /// rounding leaves it at ~sqrt(eps) and the printed formulas lose digits like eps / |s|.
  double discriminant_root() const { return std::abs(s_); }

 private:
  using C = std::complex<double>;
  // a(t), b(t), d(t), e(t) (3.61-3.64) and the double integrals (3.69-3.72).
  C a(double t) const;
  C b(double t) const;
  C d(double t) const;
  C e(double t) const;
  C a2(double t) const;
  C b2(double t) const;
  C d2(double t) const;
  C e2(double t) const;
  bool fail(const char* equation, const char* reason);

  Hom<2> f0_;
  C c1_, c2_, c3_, c4_, c5_, c6_, z_, y_, l1_, l3_, s_;
  C s1_, s2_, s3_, s4_;
  double imaginary_ = 0.0;
  ThesisBreakdown breakdown_;
};

/// Which reading of chapter 5 to transcribe: exactly as printed, or with the errata of
/// docs/thesis-errata.md corrected (5.67's last term, 5.112's sqrt(dc)).
enum class Printing { kAsPrinted, kCorrected };

/// The thesis's 2D UAM through an intermediate pose at t = 1/2 (ch. 5), in its own route:
/// P1, P2, P3 (5.57-5.59); the quadratics 5.62, 5.63 for u = (sqrt(dc) - z) / c2 and
/// v = (sqrt(dc) - z) / c3 (the roots paired so that they describe one eigen-direction, which
/// the thesis leaves open); r1, r2 (5.64, 5.65); lambda1, lambda3 (5.78-5.90, 5.95-5.109);
/// sqrt(dc) (5.112); c1 .. c4 (5.110, 5.111); the initial velocity from 5.66-5.69; a(t) .. e(t)
/// from 5.21-5.24; the translation from 5.117-5.138 with its 6 x 6 system at t = 0, 1/2, 1.
class ThesisCase2 {
 public:
  ThesisCase2(const Vertices<2>& p0, const Vertices<2>& pm, const Vertices<2>& p1,
              Printing printing);

  bool ok() const { return breakdown_.equation.empty(); }
  const ThesisBreakdown& breakdown() const { return breakdown_; }
  Hom<2> relative_pose(double t) const;
  Vertices<2> vertices(double t) const;
  /// The largest imaginary part of the coefficients (real answers only where negligible).
  double imaginary_part() const { return imaginary_; }

 private:
  using C = std::complex<double>;
  bool fail(const char* equation, const char* reason);
  // a(t), b(t), d(t), e(t) (5.21-5.24) and their double integrals (5.119-5.122).
  void linear(double t, C* a, C* b, C* d, C* e) const;
  void double_integrals(double t, C* a, C* b, C* d, C* e) const;

  Hom<2> f0_;
  C c2_, c3_, y_, z_, l1_, l3_, u_, v_;
  C ap_, bp_, dp_, ep_;  // a'(0), b'(0), d'(0), e'(0)
  C c5_, c6_, s1_, s2_, s3_, s4_;
  double imaginary_ = 0.0;
  ThesisBreakdown breakdown_;
};

}  // namespace uam::reference
