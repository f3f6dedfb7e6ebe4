// The thesis's printed equations (secs. 3.4 and ch. 5) checked one by one on true UAMs: each
// is evaluated as printed (as read from the seed text) on random K, V, with the poses and
// exp(tB) from Eigen's matrix exponential (never the closed form), and either holds or is
// listed in docs/thesis-errata.md with the corrected form, which must hold. Notation as in
// reference/thesis.hpp: N = [[c1, c2], [c3, c4]] acts on the rows, y = sqrt(dc),
// lambda1 = sqrt(x + y), lambda3 = sqrt(x - y); primes mark the intermediate pose Gm = A(1/2)
// (a'11 ...) and the initial velocity (a'(0) ...).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cctype>
#include <complex>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>

#include "testing/seed.hpp"

namespace uam {
namespace {

using C = std::complex<double>;

// A printed equation holds when both sides agree to this, relative to their size: the truth
// is computed in double precision from exp(tB) of a matrix of norm ~1, good to ~1e-14.
constexpr double kHolds = 1e-9;
// A printed equation fails when on some sample the sides differ by more than this.
constexpr double kFails = 1e-3;

struct Truth {
  C c1, c2, c3, c4, x, y, z, l1, l3;
  C a11, a12, a21, a22;    // G1 = A(1)
  C m11, m12, m21, m22;    // Gm = A(1/2): the thesis's a'11 ...
  C ap, bp, dp, ep;        // a'(0), b'(0), d'(0), e'(0)
  Eigen::Matrix4d exp_tb;  // exp(t B) at kT
  static constexpr double kT = 0.7;

  C E(C l, double t) const { return std::exp(t * l) + std::exp(-t * l); }
  C O(C l, double t) const { return std::exp(t * l) - std::exp(-t * l); }
};

Truth sample(std::mt19937_64& rng, bool at_rest) {
  std::normal_distribution<double> n(0.0, 1.0);
  Truth q;
  Eigen::Matrix2d nm, v;
  nm << 0.6 * n(rng), 0.6 * n(rng), 0.6 * n(rng), 0.6 * n(rng);
  v << 0.5 * n(rng), 0.5 * n(rng), 0.5 * n(rng), 0.5 * n(rng);
  if (at_rest) v.setZero();
  q.c1 = nm(0, 0);
  q.c2 = nm(0, 1);
  q.c3 = nm(1, 0);
  q.c4 = nm(1, 1);
  q.ap = v(0, 0);
  q.bp = v(0, 1);
  q.dp = v(1, 0);
  q.ep = v(1, 1);
  q.x = (q.c1 + q.c4) / 2.0;
  q.z = (q.c1 - q.c4) / 2.0;
  q.y = std::sqrt(q.x * q.x - (q.c1 * q.c4 - q.c2 * q.c3));
  q.l1 = std::sqrt(q.x + q.y);
  q.l3 = std::sqrt(q.x - q.y);
  // Z = (r, r')^T for a row r of the linear part: Z' = B Z, B = [[0, I], [N, 0]] (eq. 3.21).
  Eigen::Matrix4d b = Eigen::Matrix4d::Zero();
  b.topRightCorner<2, 2>().setIdentity();
  b.bottomLeftCorner<2, 2>() = nm;
  auto rows_at = [&](double t) {
    const Eigen::Matrix4d e = (t * b).exp();
    Eigen::Matrix2d a;  // rows (a, b) from Z0 = (1, 0, a'(0), b'(0)), (d, e) from (0, 1, ...)
    for (int r = 0; r < 2; ++r) {
      Eigen::Vector4d z0(r == 0, r == 1, v(r, 0), v(r, 1));
      a.row(r) = (e * z0).head<2>().transpose();
    }
    return a;
  };
  const Eigen::Matrix2d g1 = rows_at(1.0), gm = rows_at(0.5);
  q.a11 = g1(0, 0);
  q.a12 = g1(0, 1);
  q.a21 = g1(1, 0);
  q.a22 = g1(1, 1);
  q.m11 = gm(0, 0);
  q.m12 = gm(0, 1);
  q.m21 = gm(1, 0);
  q.m22 = gm(1, 1);
  q.exp_tb = (Truth::kT * b).exp();
  return q;
}

struct Equation {
  const char* number;
  bool at_rest;  // case 1 (V = 0) or the general / intermediate-pose case
  std::function<C(const Truth&)> lhs, rhs;
  // For equations with a printed square root, the other root: the thesis does not say which
  // sign pairs with lambda1, so the equation holds if either does.
  std::function<C(const Truth&)> rhs_other_root = nullptr;
};

// sqrt((a11 - a22)^2 + 4 a12 a21) with either sign.
C root(const Truth& q, double sign) {
  return sign * std::sqrt((q.a11 - q.a22) * (q.a11 - q.a22) + 4.0 * q.a12 * q.a21);
}

C square(C v) { return v * v; }

// B = [[0, I], [N, 0]] (3.23) of a sample.
Eigen::Matrix4cd b_matrix(const Truth& q) {
  Eigen::Matrix4cd b = Eigen::Matrix4cd::Zero();
  b.topRightCorner<2, 2>().setIdentity();
  b(2, 0) = q.c1;
  b(2, 1) = q.c2;
  b(3, 0) = q.c3;
  b(3, 1) = q.c4;
  return b;
}

// The largest distance from one of the printed eigenvalues +-lambda1, +-lambda3 (3.35) to the
// spectrum of B from Eigen's eigensolver.
double spectrum_gap(const Truth& q) {
  const Eigen::Vector4cd mu =
      Eigen::ComplexEigenSolver<Eigen::Matrix4cd>(b_matrix(q)).eigenvalues();
  double worst = 0.0;
  for (const C l : {q.l1, -q.l1, q.l3, -q.l3})
    worst = std::max(worst, (mu.array() - l).abs().minCoeff());
  return worst;
}

// The printed eigenvectors (opening chapter 5), columns for lambda1, lambda2 = -lambda1,
// lambda3, lambda4 = -lambda3.
Eigen::Matrix4cd printed_v(const Truth& q) {
  Eigen::Matrix4cd v;
  const C lambda[4] = {q.l1, -q.l1, q.l3, -q.l3};
  for (int j = 0; j < 4; ++j) {
    const C p = -q.c2 / (j < 2 ? q.z - q.y : q.z + q.y);
    v.col(j) << p, 1.0, lambda[j] * p, lambda[j];
  }
  return v;
}

// |B v - lambda v| over the printed columns, relative to |v|.
double eigenvector_gap(const Truth& q) {
  const Eigen::Matrix4cd v = printed_v(q);
  const C lambda[4] = {q.l1, -q.l1, q.l3, -q.l3};
  double worst = 0.0;
  for (int j = 0; j < 4; ++j)
    worst =
        std::max(worst, (b_matrix(q) * v.col(j) - lambda[j] * v.col(j)).norm() / v.col(j).norm());
  return worst;
}

// V^-1 as printed after 5.1, fractions read with the flattened denominators below.
Eigen::Matrix4cd printed_v_inverse(const Truth& q) {
  const C y = q.y, z = q.z, c3 = q.c3, l1 = q.l1, l3 = q.l3;
  Eigen::Matrix4cd w;
  w << c3 / (4.0 * y), (y - z) / (4.0 * y), c3 / (4.0 * l1 * y), (y - z) / (4.0 * y * l1),
      c3 / (4.0 * y), (y - z) / (4.0 * y), -c3 / (4.0 * l1 * y), (z - y) / (4.0 * y * l1),
      -c3 / (4.0 * y), (y + z) / (4.0 * y), -c3 / (4.0 * l3 * y), (y + z) / (4.0 * y * l3),
      -c3 / (4.0 * y), (y + z) / (4.0 * y), c3 / (4.0 * l3 * y), (-y - z) / (4.0 * y * l3);
  return w;
}

// The elimination of ch. 5 (5.57-5.65, 5.78-5.80, 5.95-5.97), as printed.
C p1(const Truth& q) { return q.m11 * q.a21 - (q.a11 + 1.0) * q.m21; }
C p2(const Truth& q) { return (q.a22 + 1.0) * q.m12 - q.m22 * q.a12; }
C p3(const Truth& q) {
  return (q.a11 + 1.0) * q.m22 + q.a12 * q.m21 - (q.a22 + 1.0) * q.m11 - q.a21 * q.m12;
}
C r1(const Truth& q) {
  const C w = q.c2 / (q.y + q.z);
  return (q.m11 + q.m12 * w) / (q.a11 + q.a12 * w + 1.0);
}
C r2(const Truth& q) {
  const C w = q.c2 / (q.y - q.z);
  return (q.m11 - q.m12 * w) / (q.a11 - q.a12 * w + 1.0);
}
struct Abc {
  C a, b, c;
};
Abc abc1(const Truth& q) {  // 5.78-5.80
  const C r = r1(q);
  return {2.0 * q.y / q.c2 * r, 2.0 * q.y / q.c2,
          4.0 * q.y / q.c2 * (q.a11 * r - q.m11) +
              4.0 * q.y / q.c3 * (q.a12 * r - q.m12) * (q.y - q.z) / q.c2};
}
Abc abc3(const Truth& q) {  // 5.95-5.97
  const C r = r2(q);
  return {2.0 * q.y / q.c2 * r, 2.0 * q.y / q.c2,
          4.0 * q.y / q.c2 * (q.a11 * r - q.m11) -
              4.0 * q.y / q.c3 * (q.a12 * r - q.m12) * (q.y + q.z) / q.c2};
}
C cosh_half(const Abc& k) {
  return (4.0 * k.a * k.a + 4.0 * k.b * k.b - k.c * k.c) / (8.0 * k.a * k.b);
}

// The projections on the eigen-directions (5.29-5.56): for the row (a, b) on lambda1 and lambda3,
// and for the row (d, e) on lambda1 and lambda3, at t = 1 (A) and t = 1/2 (M).
struct Projections {
  C w1, u2, w3, u4;  // c2 / (y + z), c3 / (y - z), c2 / (y - z), c3 / (y + z)
  C A1, M1, A2, M2, A3, M3, A4, M4;
};
Projections projections(const Truth& q) {
  Projections p;
  p.w1 = q.c2 / (q.y + q.z);
  p.u2 = q.c3 / (q.y - q.z);
  p.w3 = q.c2 / (q.y - q.z);
  p.u4 = q.c3 / (q.y + q.z);
  p.A1 = q.a11 + q.a12 * p.w1;
  p.M1 = q.m11 + q.m12 * p.w1;
  p.A2 = q.a22 + q.a21 * p.u2;
  p.M2 = q.m22 + q.m21 * p.u2;
  p.A3 = q.a11 - q.a12 * p.w3;
  p.M3 = q.m11 - q.m12 * p.w3;
  p.A4 = q.a21 * p.u4 - q.a22;
  p.M4 = q.m21 * p.u4 - q.m22;
  return p;
}

// The equations for cosh(lambda / 2) of one eigenvalue, numbered `n` (5.84-5.88 for lambda1,
// 5.101-5.107 for lambda3): E a - E_half b = c (5.84), O d - O_half e = 0 (5.85), the same in
// cosh and sinh (5.86, 5.87), both squared (5.88: two equations; 5.105, 5.106), and for lambda3
// their difference 4 a^2 + 4 b^2 - 8 a b cosh(l - l/2) = c^2 (5.107; for lambda1 unnumbered).
std::vector<Equation> half_angle_equations(bool lambda3) {
  const std::array<const char*, 7> n =
      lambda3 ? std::array<const char*, 7>{"5.101", "5.102", "5.103", "5.104",
                                           "5.105", "5.106", "5.107"}
              : std::array<const char*, 7>{"5.84", "5.85", "5.86", "5.87", "5.88", "5.88", ""};
  auto l = [lambda3](const Truth& q) { return lambda3 ? q.l3 : q.l1; };
  auto k = [lambda3](const Truth& q) { return lambda3 ? abc3(q) : abc1(q); };
  // d and e of 5.81-5.82 (5.98-5.99): the projection at t = 1/2, and at t = 1 plus one.
  auto d = [lambda3](const Truth& q) { return lambda3 ? projections(q).M3 : projections(q).M1; };
  auto e = [lambda3](const Truth& q) {
    return (lambda3 ? projections(q).A3 : projections(q).A1) + 1.0;
  };
  auto c = [k](const Truth& q) { return k(q).c; };
  auto zero = [](const Truth&) { return C(0.0); };
  std::vector<Equation> eqs = {
      {n[0], false, [=](const Truth& q) { return q.E(l(q), 1) * k(q).a - q.E(l(q), 0.5) * k(q).b; },
       c},
      {n[1], false, [=](const Truth& q) { return q.O(l(q), 1) * d(q) - q.O(l(q), 0.5) * e(q); },
       zero},
      {n[2], false,
       [=](const Truth& q) {
         return 2.0 * std::cosh(l(q)) * k(q).a - 2.0 * std::cosh(l(q) / 2.0) * k(q).b;
       },
       c},
      {n[3], false,
       [=](const Truth& q) {
         return 2.0 * std::sinh(l(q)) * d(q) - 2.0 * std::sinh(l(q) / 2.0) * e(q);
       },
       zero},
      {n[4], false,
       [=](const Truth& q) {
         const C ch = std::cosh(l(q)), chh = std::cosh(l(q) / 2.0), a = k(q).a, b = k(q).b;
         return 4.0 * ch * ch * a * a + 4.0 * chh * chh * b * b - 8.0 * ch * chh * a * b;
       },
       [=](const Truth& q) { return square(k(q).c); }},
      {n[5], false,
       [=](const Truth& q) {
         const C sh = std::sinh(l(q)), shh = std::sinh(l(q) / 2.0), a = k(q).a;
         const C ratio = e(q) / d(q);  // printed e^2 / d^2 and e / d
         return 4.0 * sh * sh * a * a + 4.0 * shh * shh * ratio * ratio * a * a -
                8.0 * sh * shh * ratio * a * a;
       },
       zero},
  };
  if (lambda3)
    eqs.push_back({n[6], false,
                   [=](const Truth& q) {
                     const C a = k(q).a, b = k(q).b;
                     return 4.0 * a * a + 4.0 * b * b - 8.0 * a * b * std::cosh(l(q) - l(q) / 2.0);
                   },
                   [=](const Truth& q) { return square(k(q).c); }});
  return eqs;
}

// The printed equations that hold.
std::vector<Equation> holding() {
  constexpr double t = Truth::kT;
  std::vector<Equation> eqs = {
      {"3.27", true, [](const Truth& q) { return q.a11; },
       [](const Truth& q) {
         return (q.E(q.l1, 1) * (q.y + q.z) + q.E(q.l3, 1) * (q.y - q.z)) / (4.0 * q.y);
       }},
      {"3.28", true, [](const Truth& q) { return q.a12; },
       [](const Truth& q) { return q.c3 * (q.E(q.l1, 1) - q.E(q.l3, 1)) / (4.0 * q.y); }},
      {"3.29", true, [](const Truth& q) { return q.a21; },
       [](const Truth& q) { return q.c2 * (q.E(q.l1, 1) - q.E(q.l3, 1)) / (4.0 * q.y); }},
      {"3.30", true, [](const Truth& q) { return q.a22; },
       [](const Truth& q) {
         return (q.E(q.l1, 1) * (q.y - q.z) + q.E(q.l3, 1) * (q.y + q.z)) / (4.0 * q.y);
       }},
      {"3.31", true, [](const Truth& q) { return q.z; },
       [](const Truth& q) { return (q.a11 - q.a22) * q.c3 / (2.0 * q.a12); }},
      {"3.32", true, [](const Truth& q) { return q.z; },
       [](const Truth& q) { return (q.a11 - q.a22) * q.c2 / (2.0 * q.a21); }},
      {"3.33", true, [](const Truth& q) { return q.c3; },
       [](const Truth& q) { return q.c2 * q.a12 / q.a21; }},
      {"3.34", true, [](const Truth& q) { return 2.0 * (q.a11 + q.a22); },
       [](const Truth& q) { return q.E(q.l1, 1) + q.E(q.l3, 1); }},
      {"3.38", true, [](const Truth& q) { return q.y * q.y; },
       [](const Truth& q) { return q.z * q.z + q.c2 * q.c3; }},
      {"3.41", true, [](const Truth& q) { return q.c2; },
       [](const Truth& q) { return 2.0 * q.a21 * q.y / root(q, 1); },
       [](const Truth& q) { return 2.0 * q.a21 * q.y / root(q, -1); }},
      {"3.43", true, [](const Truth& q) { return q.E(q.l1, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) + root(q, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) + root(q, -1); }},
      {"3.46", true, [](const Truth& q) { return q.E(q.l3, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) - root(q, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) - root(q, -1); }},
      {"3.49", true, [](const Truth& q) { return q.x; },
       [](const Truth& q) { return (q.l1 * q.l1 + q.l3 * q.l3) / 2.0; }},
      {"3.50", true, [](const Truth& q) { return q.y; },
       [](const Truth& q) { return (q.l1 * q.l1 - q.l3 * q.l3) / 2.0; }},
      // The eigenvalues of B (3.35; the display opening chapter 5 repeats it): the distance of
      // the farthest of +-sqrt(x +- sqrt(dc)) from B's spectrum.
      {"3.35", false, [](const Truth& q) { return C(spectrum_gap(q)); },
       [](const Truth&) { return C(0.0); }},
      {"3.39", true, [](const Truth& q) { return q.y * q.y; },
       [](const Truth& q) {
         return (q.a11 - q.a22) * (q.a11 - q.a22) * q.c2 * q.c2 / (4.0 * q.a21 * q.a21) +
                q.c2 * q.c2 * q.a12 / q.a21;
       }},
      {"3.40", true, [](const Truth& q) { return q.y * q.y; },
       [](const Truth& q) {
         return ((q.a11 - q.a22) * (q.a11 - q.a22) * q.c2 * q.c2 +
                 4.0 * q.c2 * q.c2 * q.a12 * q.a21) /
                (4.0 * q.a21 * q.a21);
       }},
      {"3.42", true, [](const Truth& q) { return q.E(q.l1, 1) - q.E(q.l3, 1); },
       [](const Truth& q) { return 2.0 * root(q, 1); },
       [](const Truth& q) { return 2.0 * root(q, -1); }},
      {"3.44", true, [](const Truth& q) { return 2.0 * std::cosh(q.l1); },
       [](const Truth& q) { return (q.a11 + q.a22) + root(q, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) + root(q, -1); }},
      {"3.47", true, [](const Truth& q) { return 2.0 * std::cosh(q.l3); },
       [](const Truth& q) { return (q.a11 + q.a22) - root(q, 1); },
       [](const Truth& q) { return (q.a11 + q.a22) - root(q, -1); }},
      // 3.45, 3.48 give lambda up to its sign, which no later step uses: their squares.
      {"3.45", true, [](const Truth& q) { return q.l1 * q.l1; },
       [](const Truth& q) { return square(std::acosh(((q.a11 + q.a22) + root(q, 1)) / 2.0)); },
       [](const Truth& q) { return square(std::acosh(((q.a11 + q.a22) + root(q, -1)) / 2.0)); }},
      {"3.48", true, [](const Truth& q) { return q.l3 * q.l3; },
       [](const Truth& q) { return square(std::acosh(((q.a11 + q.a22) - root(q, 1)) / 2.0)); },
       [](const Truth& q) { return square(std::acosh(((q.a11 + q.a22) - root(q, -1)) / 2.0)); }},
      {"3.51", true, [](const Truth& q) { return q.c1; }, [](const Truth& q) { return q.x + q.z; }},
      {"3.52", true, [](const Truth& q) { return q.c4; }, [](const Truth& q) { return q.x - q.z; }},
      // Chapter 5 opens with B's eigenvectors V (columns (-c2 / (z -+ sqrt(dc)), 1, lambda ...,
      // lambda)), V^-1 (after 5.1) and exp(tB) = V diag(e^{t lambda}) V^-1 (5.1).
      {"5.1-", false, [](const Truth& q) { return C(eigenvector_gap(q)); },
       [](const Truth&) { return C(0.0); }},
      {"5.1+", false,
       [](const Truth& q) {
         return C((printed_v_inverse(q) * printed_v(q) - Eigen::Matrix4cd::Identity())
                      .cwiseAbs()
                      .maxCoeff());
       },
       [](const Truth&) { return C(0.0); }},
      {"5.1", false,
       [](const Truth& q) {
         Eigen::Vector4cd e;
         e << std::exp(Truth::kT * q.l1), std::exp(-Truth::kT * q.l1), std::exp(Truth::kT * q.l3),
             std::exp(-Truth::kT * q.l3);
         const Eigen::Matrix4cd exp_tb = printed_v(q) * e.asDiagonal() * printed_v_inverse(q);
         return C((exp_tb - q.exp_tb.cast<C>()).cwiseAbs().maxCoeff());
       },
       [](const Truth&) { return C(0.0); }},
      // Chapter 5: the entries of exp(tB) (5.5-5.20 other than 5.7, see below).
      {"5.5", false, [](const Truth& q) { return C(q.exp_tb(0, 0)); },
       [=](const Truth& q) {
         return q.c2 * q.c3 / (4.0 * q.y) *
                (q.E(q.l1, t) / (q.y - q.z) + q.E(q.l3, t) / (q.y + q.z));
       }},
      {"5.6", false, [](const Truth& q) { return C(q.exp_tb(0, 1)); },
       [=](const Truth& q) { return q.c2 / (4.0 * q.y) * (q.E(q.l1, t) - q.E(q.l3, t)); }},
      {"5.8", false, [](const Truth& q) { return C(q.exp_tb(0, 3)); },
       [=](const Truth& q) {
         return q.c2 / (4.0 * q.y) * (q.O(q.l1, t) / q.l1 - q.O(q.l3, t) / q.l3);
       }},
      {"5.9", false, [](const Truth& q) { return C(q.exp_tb(1, 0)); },
       [=](const Truth& q) { return q.c3 / (4.0 * q.y) * (q.E(q.l1, t) - q.E(q.l3, t)); }},
      {"5.10", false, [](const Truth& q) { return C(q.exp_tb(1, 1)); },
       [=](const Truth& q) {
         return (q.y - q.z) / (4.0 * q.y) * q.E(q.l1, t) + (q.y + q.z) / (4.0 * q.y) * q.E(q.l3, t);
       }},
      {"5.11", false, [](const Truth& q) { return C(q.exp_tb(1, 2)); },
       [=](const Truth& q) {
         return q.c3 / (4.0 * q.y) * (q.O(q.l1, t) / q.l1 - q.O(q.l3, t) / q.l3);
       }},
      {"5.12", false, [](const Truth& q) { return C(q.exp_tb(1, 3)); },
       [=](const Truth& q) {
         return (q.y - q.z) / (4.0 * q.y * q.l1) * q.O(q.l1, t) +
                (q.y + q.z) / (4.0 * q.y * q.l3) * q.O(q.l3, t);
       }},
      {"5.13", false, [](const Truth& q) { return C(q.exp_tb(2, 0)); },
       [=](const Truth& q) {
         return q.c2 * q.c3 / (4.0 * q.y) *
                (q.l1 * q.O(q.l1, t) / (q.y - q.z) + q.l3 * q.O(q.l3, t) / (q.y + q.z));
       }},
      {"5.14", false, [](const Truth& q) { return C(q.exp_tb(2, 1)); },
       [=](const Truth& q) {
         return q.c2 / (4.0 * q.y) * (q.l1 * q.O(q.l1, t) - q.l3 * q.O(q.l3, t));
       }},
      {"5.15", false, [](const Truth& q) { return C(q.exp_tb(2, 2)); },
       [=](const Truth& q) {
         return q.c2 * q.c3 / (4.0 * q.y) *
                (q.E(q.l1, t) / (q.y - q.z) + q.E(q.l3, t) / (q.y + q.z));
       }},
      {"5.16", false, [](const Truth& q) { return C(q.exp_tb(2, 3)); },
       [=](const Truth& q) { return q.c2 / (4.0 * q.y) * (q.E(q.l1, t) - q.E(q.l3, t)); }},
      {"5.17", false, [](const Truth& q) { return C(q.exp_tb(3, 0)); },
       [=](const Truth& q) {
         return q.c3 / (4.0 * q.y) * (q.l1 * q.O(q.l1, t) - q.l3 * q.O(q.l3, t));
       }},
      {"5.18", false, [](const Truth& q) { return C(q.exp_tb(3, 1)); },
       [=](const Truth& q) {
         return (q.y - q.z) * q.l1 / (4.0 * q.y) * q.O(q.l1, t) +
                (q.y + q.z) * q.l3 / (4.0 * q.y) * q.O(q.l3, t);
       }},
      {"5.19", false, [](const Truth& q) { return C(q.exp_tb(3, 2)); },
       [=](const Truth& q) { return q.c3 / (4.0 * q.y) * (q.E(q.l1, t) - q.E(q.l3, t)); }},
      {"5.20", false, [](const Truth& q) { return C(q.exp_tb(3, 3)); },
       [=](const Truth& q) {
         return (q.y - q.z) / (4.0 * q.y) * q.E(q.l1, t) + (q.y + q.z) / (4.0 * q.y) * q.E(q.l3, t);
       }},
      // The poses at t = 1 with an initial velocity (5.25, 5.27, 5.28; 5.26 below).
      {"5.25", false, [](const Truth& q) { return 4.0 * q.a11 * q.y; },
       [](const Truth& q) {
         return q.ap * ((q.y + q.z) * q.O(q.l1, 1) / q.l1 + (q.y - q.z) * q.O(q.l3, 1) / q.l3) +
                q.bp * (q.c2 * q.O(q.l1, 1) / q.l1 - q.c2 * q.O(q.l3, 1) / q.l3) +
                (q.y + q.z) * q.E(q.l1, 1) + (q.y - q.z) * q.E(q.l3, 1);
       }},
      {"5.27", false, [](const Truth& q) { return 4.0 * q.a12 * q.y; },
       [](const Truth& q) {
         return q.ap * (q.c3 * q.O(q.l1, 1) / q.l1 - q.c3 * q.O(q.l3, 1) / q.l3) +
                q.bp * ((q.y - q.z) * q.O(q.l1, 1) / q.l1 + (q.y + q.z) * q.O(q.l3, 1) / q.l3) +
                q.c3 * (q.E(q.l1, 1) - q.E(q.l3, 1));
       }},
      {"5.28", false, [](const Truth& q) { return 4.0 * q.a21 * q.y; },
       [](const Truth& q) {
         return q.ep * (q.c2 * q.O(q.l1, 1) / q.l1 - q.c2 * q.O(q.l3, 1) / q.l3) +
                q.dp * ((q.y + q.z) * q.O(q.l1, 1) / q.l1 + (q.y - q.z) * q.O(q.l3, 1) / q.l3) +
                q.c2 * (q.E(q.l1, 1) - q.E(q.l3, 1));
       }},
      // The projection on the first eigen-direction, w = c2 / (sqrt(dc) + z).
      {"5.29", false,
       [](const Truth& q) {
         const C w = q.c2 / (q.y + q.z);
         return q.ap * q.O(q.l1, 1) / q.l1 + q.bp * q.O(q.l1, 1) / q.l1 * w + q.E(q.l1, 1);
       },
       [](const Truth& q) { return 2.0 * (q.a11 + q.a12 * q.c2 / (q.y + q.z)); }},
      {"5.36", false, [](const Truth& q) { return q.O(q.l1, 1) / q.O(q.l1, 0.5); },
       [](const Truth& q) {
         const C w = q.c2 / (q.y + q.z);
         return (q.a11 + q.a12 * w + 1.0) / (q.m11 + q.m12 * w);
       }},
      {"5.40", false, [](const Truth& q) { return q.O(q.l1, 1) / q.O(q.l1, 0.5); },
       [](const Truth& q) {
         const C w = q.c3 / (q.y - q.z);
         return (q.a22 + q.a21 * w + 1.0) / (q.m22 + q.m21 * w);
       }},
      {"5.42", false,
       [](const Truth& q) {
         return ((q.a22 + 1.0) * q.m12 - q.m22 * q.a12) * (q.y - q.z) / q.c3 +
                (-(q.a11 + 1.0) * q.m21 + q.a21 * q.m11) * (q.y + q.z) / q.c2;
       },
       [](const Truth& q) { return p3(q); }},
      {"5.60", false, [](const Truth& q) { return -p3(q); },
       [](const Truth& q) { return p1(q) * (q.y - q.z) / q.c2 + p2(q) * (q.y + q.z) / q.c3; }},
      {"5.61", false, [](const Truth& q) { return p3(q); },
       [](const Truth& q) { return p2(q) * (q.y - q.z) / q.c3 + p1(q) * (q.y + q.z) / q.c2; }},
      {"5.64", false, [](const Truth& q) { return r1(q); },
       [](const Truth& q) { return q.O(q.l1, 0.5) / q.O(q.l1, 1); }},
      {"5.65", false, [](const Truth& q) { return r2(q); },
       [](const Truth& q) { return q.O(q.l3, 0.5) / q.O(q.l3, 1); }},
      {"5.66", false, [](const Truth& q) { return 4.0 * q.a11 * q.y / q.c2; },
       [](const Truth& q) {
         return q.ap * ((q.y + q.z) / q.c2 * q.O(q.l1, 1) / q.l1 +
                        (q.y - q.z) / q.c2 * q.O(q.l3, 1) / q.l3) +
                q.bp * (q.O(q.l1, 1) / q.l1 - q.O(q.l3, 1) / q.l3) +
                (q.y + q.z) / q.c2 * q.E(q.l1, 1) + (q.y - q.z) / q.c2 * q.E(q.l3, 1);
       }},
      {"5.68", false, [](const Truth& q) { return 4.0 * q.a12 * q.y / q.c3; },
       [](const Truth& q) {
         return q.ap * (q.O(q.l1, 1) / q.l1 - q.O(q.l3, 1) / q.l3) +
                q.bp * ((q.y - q.z) / q.c3 * q.O(q.l1, 1) / q.l1 +
                        (q.y + q.z) / q.c3 * q.O(q.l3, 1) / q.l3) +
                (q.E(q.l1, 1) - q.E(q.l3, 1));
       }},
      {"5.69", false, [](const Truth& q) { return 4.0 * q.a21 * q.y / q.c2; },
       [](const Truth& q) {
         return q.ep * (q.O(q.l1, 1) / q.l1 - q.O(q.l3, 1) / q.l3) +
                q.dp * ((q.y + q.z) / q.c2 * q.O(q.l1, 1) / q.l1 +
                        (q.y - q.z) / q.c2 * q.O(q.l3, 1) / q.l3) +
                (q.E(q.l1, 1) - q.E(q.l3, 1));
       }},
      {"5.76", false,
       [](const Truth& q) {
         return q.E(q.l1, 1) * 2.0 * q.y / q.c2 * r1(q) - q.E(q.l1, 0.5) * 2.0 * q.y / q.c2;
       },
       [](const Truth& q) { return abc1(q).c; }},
      {"5.89", false, [](const Truth& q) { return std::cosh(q.l1 / 2.0); },
       [](const Truth& q) { return cosh_half(abc1(q)); }},
      {"5.108", false, [](const Truth& q) { return std::cosh(q.l3 / 2.0); },
       [](const Truth& q) { return cosh_half(abc3(q)); }},
      // 5.90, 5.109 give lambda up to its sign, which no later step uses: their squares.
      {"5.90", false, [](const Truth& q) { return q.l1 * q.l1; },
       [](const Truth& q) { return square(2.0 * std::acosh(cosh_half(abc1(q)))); }},
      {"5.109", false, [](const Truth& q) { return q.l3 * q.l3; },
       [](const Truth& q) { return square(2.0 * std::acosh(cosh_half(abc3(q)))); }},
      // 5.93 as printed has r3, which is never defined; with r2 (as 5.97 has it) it holds. It is
      // 5.76's counterpart for lambda3.
      {"5.93", false,
       [](const Truth& q) {
         return q.E(q.l3, 1) * 2.0 * q.y / q.c2 * r2(q) - q.E(q.l3, 0.5) * 2.0 * q.y / q.c2;
       },
       [](const Truth& q) { return abc3(q).c; }},
      // The rest of the elimination, 5.31-5.55, in the projections' notation.
      {"5.31", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return q.ep * q.O(q.l1, 1) / q.l1 + q.dp * q.O(q.l1, 1) / q.l1 * p.u2 + q.E(q.l1, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A2; }},
      {"5.32", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return q.ep * q.O(q.l1, 0.5) / q.l1 + q.dp * q.O(q.l1, 0.5) / q.l1 * p.u2 + q.E(q.l1, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M2; }},
      {"5.33", false,
       [](const Truth& q) {
         return q.ap + q.bp * projections(q).w1 + q.l1 * q.E(q.l1, 1) / q.O(q.l1, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A1 * q.l1 / q.O(q.l1, 1); }},
      {"5.34", false,
       [](const Truth& q) {
         return q.ap + q.bp * projections(q).w1 + q.l1 * q.E(q.l1, 0.5) / q.O(q.l1, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M1 * q.l1 / q.O(q.l1, 0.5); }},
      {"5.37", false,
       [](const Truth& q) {
         return q.ep + q.dp * projections(q).u2 + q.l1 * q.E(q.l1, 1) / q.O(q.l1, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A2 * q.l1 / q.O(q.l1, 1); }},
      {"5.38", false,
       [](const Truth& q) {
         return q.ep + q.dp * projections(q).u2 + q.l1 * q.E(q.l1, 0.5) / q.O(q.l1, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M2 * q.l1 / q.O(q.l1, 0.5); }},
      {"5.41", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return (p.A1 + 1.0) / p.M1;
       },
       [](const Truth& q) {
         const auto p = projections(q);
         return (p.A2 + 1.0) / p.M2;
       }},
      {"5.43", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return q.ap * q.O(q.l3, 1) / q.l3 - q.bp * q.O(q.l3, 1) / q.l3 * p.w3 + q.E(q.l3, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A3; }},
      {"5.45", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return -q.ep * q.O(q.l3, 1) / q.l3 + q.dp * q.O(q.l3, 1) / q.l3 * p.u4 - q.E(q.l3, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A4; }},
      {"5.46", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return -q.ep * q.O(q.l3, 0.5) / q.l3 + q.dp * q.O(q.l3, 0.5) / q.l3 * p.u4 -
                q.E(q.l3, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M4; }},
      {"5.47", false,
       [](const Truth& q) {
         return q.ap - q.bp * projections(q).w3 + q.l3 * q.E(q.l3, 1) / q.O(q.l3, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A3 * q.l3 / q.O(q.l3, 1); }},
      {"5.48", false,
       [](const Truth& q) {
         return q.ap - q.bp * projections(q).w3 + q.l3 * q.E(q.l3, 0.5) / q.O(q.l3, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M3 * q.l3 / q.O(q.l3, 0.5); }},
      // 5.51 has a stray "+" before its closing parenthesis, read as nothing.
      {"5.51", false,
       [](const Truth& q) {
         return -q.ep + q.dp * projections(q).u4 - q.l3 * q.E(q.l3, 1) / q.O(q.l3, 1);
       },
       [](const Truth& q) { return 2.0 * projections(q).A4 * q.l3 / q.O(q.l3, 1); }},
      {"5.52", false,
       [](const Truth& q) {
         return -q.ep + q.dp * projections(q).u4 - q.l3 * q.E(q.l3, 0.5) / q.O(q.l3, 0.5);
       },
       [](const Truth& q) { return 2.0 * projections(q).M4 * q.l3 / q.O(q.l3, 0.5); }},
      {"5.54", false, [](const Truth& q) { return q.O(q.l3, 1) / q.O(q.l3, 0.5); },
       [](const Truth& q) {
         const auto p = projections(q);
         return (p.A4 - 1.0) / p.M4;
       }},
      {"5.55", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return (p.A3 + 1.0) / p.M3;
       },
       [](const Truth& q) {
         const auto p = projections(q);
         return (p.A4 - 1.0) / p.M4;
       }},
      {"5.62", false, [](const Truth& q) { return -p3(q); },
       [](const Truth& q) { return p1(q) * (q.y - q.z) / q.c2 + p2(q) * q.c2 / (q.y - q.z); }},
      {"5.63", false, [](const Truth& q) { return p3(q); },
       [](const Truth& q) { return p2(q) * (q.y - q.z) / q.c3 + p1(q) * q.c3 / (q.y - q.z); }},
      // The poses at t = 1/2 (5.70-5.73) with sinh(l t) = r sinh(l) at t = 1/2, and their
      // combinations with 5.66, 5.68 (5.74, 5.75, 5.91, 5.92).
      {"5.70", false, [](const Truth& q) { return 4.0 * q.m11 * q.y / q.c2; },
       [](const Truth& q) {
         const C g1 = q.O(q.l1, 1) / q.l1, g3 = q.O(q.l3, 1) / q.l3;
         return q.ap * ((q.y + q.z) / q.c2 * g1 * r1(q) + (q.y - q.z) / q.c2 * g3 * r2(q)) +
                q.bp * (r1(q) * g1 - r2(q) * g3) + (q.y + q.z) / q.c2 * q.E(q.l1, 0.5) +
                (q.y - q.z) / q.c2 * q.E(q.l3, 0.5);
       }},
      {"5.72", false, [](const Truth& q) { return 4.0 * q.m12 * q.y / q.c3; },
       [](const Truth& q) {
         const C g1 = q.O(q.l1, 1) / q.l1, g3 = q.O(q.l3, 1) / q.l3;
         return q.ap * (r1(q) * g1 - r2(q) * g3) + (q.E(q.l1, 0.5) - q.E(q.l3, 0.5)) +
                q.bp * (r1(q) * (q.y - q.z) / q.c3 * g1 + r2(q) * (q.y + q.z) / q.c3 * g3);
       }},
      {"5.73", false, [](const Truth& q) { return 4.0 * q.m21 * q.y / q.c2; },
       [](const Truth& q) {
         const C g1 = q.O(q.l1, 1) / q.l1, g3 = q.O(q.l3, 1) / q.l3;
         return q.ep * (r1(q) * g1 - r2(q) * g3) + (q.E(q.l1, 0.5) - q.E(q.l3, 0.5)) +
                q.dp * (r1(q) * (q.y + q.z) / q.c2 * g1 + r2(q) * (q.y - q.z) / q.c2 * g3);
       }},
      {"5.74", false,
       [](const Truth& q) { return 4.0 * q.a11 * q.y * r1(q) / q.c2 - 4.0 * q.m11 * q.y / q.c2; },
       [](const Truth& q) {
         const C g3 = q.O(q.l3, 1) / q.l3;
         return q.ap * ((q.y - q.z) / q.c2 * g3 * (r1(q) - r2(q))) + q.bp * (g3 * (r2(q) - r1(q))) +
                (q.y + q.z) / q.c2 * q.E(q.l1, 1) * r1(q) +
                (q.y - q.z) / q.c2 * q.E(q.l3, 1) * r1(q) - (q.y + q.z) / q.c2 * q.E(q.l1, 0.5) -
                (q.y - q.z) / q.c2 * q.E(q.l3, 0.5);
       }},
      {"5.75", false,
       [](const Truth& q) { return 4.0 * q.a12 * q.y * r1(q) / q.c3 - 4.0 * q.m12 * q.y / q.c3; },
       [](const Truth& q) {
         const C g3 = q.O(q.l3, 1) / q.l3;
         return q.ap * (g3 * (r2(q) - r1(q))) + q.bp * ((q.y + q.z) / q.c3 * g3 * (r1(q) - r2(q))) +
                q.E(q.l1, 1) * r1(q) - q.E(q.l3, 1) * r1(q) - q.E(q.l1, 0.5) + q.E(q.l3, 0.5);
       }},
      {"5.91", false,
       [](const Truth& q) { return 4.0 * q.a11 * q.y * r2(q) / q.c2 - 4.0 * q.m11 * q.y / q.c2; },
       [](const Truth& q) {
         const C g1 = q.O(q.l1, 1) / q.l1;
         return q.ap * ((q.y + q.z) / q.c2 * g1 * (r2(q) - r1(q))) + q.bp * (g1 * (r2(q) - r1(q))) +
                (q.y + q.z) / q.c2 * q.E(q.l1, 1) * r2(q) +
                (q.y - q.z) / q.c2 * q.E(q.l3, 1) * r2(q) - (q.y + q.z) / q.c2 * q.E(q.l1, 0.5) -
                (q.y - q.z) / q.c2 * q.E(q.l3, 0.5);
       }},
      {"5.92", false,
       [](const Truth& q) { return 4.0 * q.a12 * q.y * r2(q) / q.c3 - 4.0 * q.m12 * q.y / q.c3; },
       [](const Truth& q) {
         const C g1 = q.O(q.l1, 1) / q.l1;
         return q.ap * (g1 * (r2(q) - r1(q))) + q.bp * ((q.y - q.z) / q.c3 * g1 * (r2(q) - r1(q))) +
                q.E(q.l1, 1) * r2(q) - q.E(q.l3, 1) * r2(q) - q.E(q.l1, 0.5) + q.E(q.l3, 0.5);
       }},
      // The equations for cosh(lambda / 2): 5.77, 5.84-5.88 for lambda1 (a, b, c of
      // 5.78-5.80; d, e of 5.81-5.82), 5.94, 5.101-5.107 for lambda3.
      {"5.77", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return q.O(q.l1, 1) * p.M1 - q.O(q.l1, 0.5) * (p.A1 + 1.0);
       },
       [](const Truth&) { return C(0.0); }},
      {"5.94", false,
       [](const Truth& q) {
         const auto p = projections(q);
         return q.O(q.l3, 1) * p.M3 - q.O(q.l3, 0.5) * (p.A3 + 1.0);
       },
       [](const Truth&) { return C(0.0); }},
      {"5.50", false, [](const Truth& q) { return q.O(q.l3, 1) / q.O(q.l3, 0.5); },
       [](const Truth& q) {
         const C w = q.c2 / (q.y - q.z);
         return (q.a11 - q.a12 * w + 1.0) / (q.m11 - q.m12 * w);
       }},
  };
  for (const bool lambda3 : {false, true})
    for (Equation& e : half_angle_equations(lambda3)) eqs.push_back(std::move(e));
  return eqs;
}

// 4 a'22 sqrt(dc) / c3 as 5.71 prints it, with `last` in its last term's (.. ) / c3 E(l3, 1/2).
C pose_22_at_half(const Truth& q, C last) {
  const C g1 = q.O(q.l1, 1) / q.l1, g3 = q.O(q.l3, 1) / q.l3;
  return q.ep * (r1(q) * (q.y - q.z) / q.c3 * g1 + r2(q) * (q.y + q.z) / q.c3 * g3) +
         q.dp * (r1(q) * g1 - r2(q) * g3) + (q.y - q.z) / q.c3 * q.E(q.l1, 0.5) +
         last / q.c3 * q.E(q.l3, 0.5);
}

// The printed equations that do not hold, each with the form that does.
struct Erratum {
  Equation printed, corrected;
};

std::vector<Erratum> errata() {
  constexpr double t = Truth::kT;
  return {
      // e13 is printed with e^{t l} + e^{-t l}; the entry of exp(tB) has the difference.
      {{"5.7", false, [](const Truth& q) { return C(q.exp_tb(0, 2)); },
        [=](const Truth& q) {
          return q.c2 * q.c3 / (4.0 * q.y) *
                 (q.E(q.l1, t) / ((q.y - q.z) * q.l1) + q.E(q.l3, t) / ((q.y + q.z) * q.l3));
        }},
       {"5.7", false, [](const Truth& q) { return C(q.exp_tb(0, 2)); },
        [=](const Truth& q) {
          return q.c2 * q.c3 / (4.0 * q.y) *
                 (q.O(q.l1, t) / ((q.y - q.z) * q.l1) + q.O(q.l3, t) / ((q.y + q.z) * q.l3));
        }}},
      // a22 at t = 1: the last term is printed with (sqrt(dc) - z); it is (sqrt(dc) + z).
      {{"5.26", false, [](const Truth& q) { return 4.0 * q.a22 * q.y; },
        [](const Truth& q) {
          return q.ep * ((q.y - q.z) * q.O(q.l1, 1) / q.l1 + (q.y + q.z) * q.O(q.l3, 1) / q.l3) +
                 q.dp * (q.c3 * q.O(q.l1, 1) / q.l1 - q.c3 * q.O(q.l3, 1) / q.l3) +
                 (q.y - q.z) * q.E(q.l1, 1) + (q.y - q.z) * q.E(q.l3, 1);
        }},
       {"5.26", false, [](const Truth& q) { return 4.0 * q.a22 * q.y; },
        [](const Truth& q) {
          return q.ep * ((q.y - q.z) * q.O(q.l1, 1) / q.l1 + (q.y + q.z) * q.O(q.l3, 1) / q.l3) +
                 q.dp * (q.c3 * q.O(q.l1, 1) / q.l1 - q.c3 * q.O(q.l3, 1) / q.l3) +
                 (q.y - q.z) * q.E(q.l1, 1) + (q.y + q.z) * q.E(q.l3, 1);
        }}},
      // 5.29 at t = 1/2: the first bracket is printed e^{l/2} - e^{l/2} (zero).
      {{"5.30", false,
        [](const Truth& q) {
          const C w = q.c2 / (q.y + q.z);
          const C zero = std::exp(q.l1 / 2.0) - std::exp(q.l1 / 2.0);
          return q.ap * zero / q.l1 + q.bp * q.O(q.l1, 0.5) / q.l1 * w + q.E(q.l1, 0.5);
        },
        [](const Truth& q) { return 2.0 * (q.m11 + q.m12 * q.c2 / (q.y + q.z)); }},
       {"5.30", false,
        [](const Truth& q) {
          const C w = q.c2 / (q.y + q.z);
          return q.ap * q.O(q.l1, 0.5) / q.l1 + q.bp * q.O(q.l1, 0.5) / q.l1 * w + q.E(q.l1, 0.5);
        },
        [](const Truth& q) { return 2.0 * (q.m11 + q.m12 * q.c2 / (q.y + q.z)); }}},
      // The second elimination: the second term is printed over c2; 5.60, which it is said to
      // give, has c3, and holds.
      {{"5.56", false,
        [](const Truth& q) {
          return (q.m11 * q.a21 - (q.a11 + 1.0) * q.m21) * (q.y - q.z) / q.c2 +
                 ((q.a22 + 1.0) * q.m12 - q.a12 * q.m22) * (q.y + q.z) / q.c2;
        },
        [](const Truth& q) { return -p3(q); }},
       {"5.56", false,
        [](const Truth& q) {
          return (q.m11 * q.a21 - (q.a11 + 1.0) * q.m21) * (q.y - q.z) / q.c2 +
                 ((q.a22 + 1.0) * q.m12 - q.a12 * q.m22) * (q.y + q.z) / q.c3;
        },
        [](const Truth& q) { return -p3(q); }}},
      // 5.26 divided by c3 keeps its misprint: the last term is (sqrt(dc) + z) / c3 E(l3, 1).
      {{"5.67", false, [](const Truth& q) { return 4.0 * q.a22 * q.y / q.c3; },
        [](const Truth& q) {
          return q.ep * ((q.y - q.z) / q.c3 * q.O(q.l1, 1) / q.l1 +
                         (q.y + q.z) / q.c3 * q.O(q.l3, 1) / q.l3) +
                 q.dp * (q.O(q.l1, 1) / q.l1 - q.O(q.l3, 1) / q.l3) +
                 (q.y - q.z) / q.c3 * q.E(q.l1, 1) + (q.y - q.z) / q.c3 * q.E(q.l3, 1);
        }},
       {"5.67", false, [](const Truth& q) { return 4.0 * q.a22 * q.y / q.c3; },
        [](const Truth& q) {
          return q.ep * ((q.y - q.z) / q.c3 * q.O(q.l1, 1) / q.l1 +
                         (q.y + q.z) / q.c3 * q.O(q.l3, 1) / q.l3) +
                 q.dp * (q.O(q.l1, 1) / q.l1 - q.O(q.l3, 1) / q.l3) +
                 (q.y - q.z) / q.c3 * q.E(q.l1, 1) + (q.y + q.z) / q.c3 * q.E(q.l3, 1);
        }}},
      // 5.44 has 5.30's misprint for lambda3: the first bracket is e^{l3/2} - e^{l3/2} (zero).
      {{"5.44", false,
        [](const Truth& q) {
          const auto p = projections(q);
          const C zero = std::exp(q.l3 / 2.0) - std::exp(q.l3 / 2.0);
          return q.ap * zero / q.l3 - q.bp * q.O(q.l3, 0.5) / q.l3 * p.w3 + q.E(q.l3, 0.5);
        },
        [](const Truth& q) { return 2.0 * projections(q).M3; }},
       {"5.44", false,
        [](const Truth& q) {
          const auto p = projections(q);
          return q.ap * q.O(q.l3, 0.5) / q.l3 - q.bp * q.O(q.l3, 0.5) / q.l3 * p.w3 +
                 q.E(q.l3, 0.5);
        },
        [](const Truth& q) { return 2.0 * projections(q).M3; }}},
      // 5.71 is 5.67 at t = 1/2 and keeps its misprint: the last term is (y + z) / c3 E(l3, 1/2).
      {{"5.71", false, [](const Truth& q) { return 4.0 * q.m22 * q.y / q.c3; },
        [](const Truth& q) { return pose_22_at_half(q, q.y - q.z); }},
       {"5.71", false, [](const Truth& q) { return 4.0 * q.m22 * q.y / q.c3; },
        [](const Truth& q) { return pose_22_at_half(q, q.y + q.z); }}},
      // sqrt(dc) from lambda1, lambda3: printed (lambda1 - lambda3) / 2; from 5.110-5.111 it is
      // (lambda1^2 - lambda3^2) / 2 (the thesis's own 3.50).
      {{"5.112", false, [](const Truth& q) { return q.y; },
        [](const Truth& q) { return (q.l1 - q.l3) / 2.0; }},
       {"5.112", false, [](const Truth& q) { return q.y; },
        [](const Truth& q) { return (q.l1 * q.l1 - q.l3 * q.l3) / 2.0; }}},
  };
}

// Printed equations whose flattened fractions read two ways: the first reading fails, the
// second holds. 5.35, 5.39, 5.49 and 5.53 print "= 2 (X) / sinh-term - (Y) / sinh-term", where
// the 2 multiplies both terms.
std::vector<Erratum> ambiguous_readings() {
  struct Pair {
    const char* number;
    C Projections::*at_one;
    C Projections::*at_half;
    bool lambda3;
  };
  std::vector<Erratum> out;
  for (const Pair& pr : {Pair{"5.35", &Projections::A1, &Projections::M1, false},
                         Pair{"5.39", &Projections::A2, &Projections::M2, false},
                         Pair{"5.49", &Projections::A3, &Projections::M3, true},
                         Pair{"5.53", &Projections::A4, &Projections::M4, true}}) {
    const bool swapped = std::string(pr.number) == "5.53";  // its left side is the negative
    auto lhs = [=](const Truth& q) {
      const C l = pr.lambda3 ? q.l3 : q.l1;
      const C d = q.E(l, 1) / q.O(l, 1) - q.E(l, 0.5) / q.O(l, 0.5);
      return swapped ? -d : d;
    };
    auto one_two = [=](const Truth& q) {
      const C l = pr.lambda3 ? q.l3 : q.l1;
      const auto p = projections(q);
      return 2.0 * (p.*pr.at_one) / q.O(l, 1) - (p.*pr.at_half) / q.O(l, 0.5);
    };
    auto both = [=](const Truth& q) {
      const C l = pr.lambda3 ? q.l3 : q.l1;
      const auto p = projections(q);
      return 2.0 * ((p.*pr.at_one) / q.O(l, 1) - (p.*pr.at_half) / q.O(l, 0.5));
    };
    out.push_back({{pr.number, false, lhs, one_two}, {pr.number, false, lhs, both}});
  }
  return out;
}

// Chapter 3's equations in time: a true 2D UAM A(t) = [[a, b, c], [d, e, f], [0, 0, 1]] with
// A'' = A K (K's last row zero), A(0) = I, A'(0) = V, from [A A'](t) = [I V] exp(t W),
// W = [[0, K], [I, 0]] (6 x 6): not the thesis's 4 x 4 B, so that 3.24 is checked against
// another construction. The thesis's constants: (C1, C2) and (C3, C4) are the columns of K's
// linear block (3.10-3.13), (C5, C6) its translation column (3.14-3.15).
struct Moving {
  Eigen::Matrix3d k, v;
  C c1, c2, c3, c4, c5, c6, x, y, z, l1, l3;

  struct State {
    Eigen::Matrix3d a, da, dda;  // A, A', A''
  };
  State at(double t) const {
    Eigen::Matrix<double, 6, 6> w = Eigen::Matrix<double, 6, 6>::Zero();
    w.topRightCorner<3, 3>() = k;
    w.bottomLeftCorner<3, 3>().setIdentity();
    Eigen::Matrix<double, 3, 6> start;
    start << Eigen::Matrix3d::Identity(), v;
    const Eigen::Matrix<double, 3, 6> now = start * (t * w).exp();
    const Eigen::Matrix3d a = now.leftCols<3>();
    return {a, now.rightCols<3>(), a * k};
  }
  C E(C l, double t) const { return std::exp(t * l) + std::exp(-t * l); }
  C O(C l, double t) const { return std::exp(t * l) - std::exp(-t * l); }
  // The printed single (3.65-3.68) and double (3.69-3.72) integrals of a, b, d, e at rest,
  // fractions read with lambda in the denominator.
  C int_a(double t) const {
    return (O(l1, t) * (y + z) / l1 + O(l3, t) * (y - z) / l3) / (4.0 * y);
  }
  C int_b(double t) const { return c3 / (4.0 * y) * (O(l1, t) / l1 - O(l3, t) / l3); }
  C int_d(double t) const { return c2 / (4.0 * y) * (O(l1, t) / l1 - O(l3, t) / l3); }
  C int_e(double t) const {
    return (O(l1, t) * (y - z) / l1 + O(l3, t) * (y + z) / l3) / (4.0 * y);
  }
  C int2_a(double t) const {
    return (E(l1, t) * (y + z) / (l1 * l1) + E(l3, t) * (y - z) / (l3 * l3)) / (4.0 * y);
  }
  C int2_b(double t) const {
    return c3 / (4.0 * y) * (E(l1, t) / (l1 * l1) - E(l3, t) / (l3 * l3));
  }
  C int2_d(double t) const {
    return c2 / (4.0 * y) * (E(l1, t) / (l1 * l1) - E(l3, t) / (l3 * l3));
  }
  C int2_e(double t) const {
    return (E(l1, t) * (y - z) / (l1 * l1) + E(l3, t) * (y + z) / (l3 * l3)) / (4.0 * y);
  }
};

Moving sample_moving(std::mt19937_64& rng, bool at_rest) {
  std::normal_distribution<double> n(0.0, 1.0);
  Moving m;
  m.k.setZero();
  m.v.setZero();
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      m.k(r, c) = 0.6 * n(rng);
      m.v(r, c) = at_rest ? 0.0 : 0.5 * n(rng);
    }
  m.c1 = m.k(0, 0);
  m.c2 = m.k(1, 0);
  m.c3 = m.k(0, 1);
  m.c4 = m.k(1, 1);
  m.c5 = m.k(0, 2);
  m.c6 = m.k(1, 2);
  m.x = (m.c1 + m.c4) / 2.0;
  m.z = (m.c1 - m.c4) / 2.0;
  m.y = std::sqrt(m.x * m.x - (m.c1 * m.c4 - m.c2 * m.c3));
  m.l1 = std::sqrt(m.x + m.y);
  m.l3 = std::sqrt(m.x - m.y);
  return m;
}

struct TimedEquation {
  const char* number;
  bool at_rest;
  std::function<C(const Moving&, double)> lhs, rhs;
};

// A central difference of f at t: error ~1e-11 relative for the entire functions here.
template <class F>
C derivative(F f, double t) {
  constexpr double h = 1e-5;
  return (f(t + h) - f(t - h)) / (2.0 * h);
}

// The printed equations of chapter 3 that hold in time, with the unnumbered display of the
// local acceleration before 3.10 in the form that holds (its printed second row repeats the
// first; see the erratum below).
std::vector<TimedEquation> chapter3_in_time() {
  using M = Moving;
  // The entries of A, A', A'' at t: a = (0, 0), b = (0, 1), c = (0, 2), d = (1, 0), ...
  auto A = [](const M& m, double t, int r, int c) { return C(m.at(t).a(r, c)); };
  auto dA = [](const M& m, double t, int r, int c) { return C(m.at(t).da(r, c)); };
  auto ddA = [](const M& m, double t, int r, int c) { return C(m.at(t).dda(r, c)); };
  auto det = [A](const M& m, double t) {
    return A(m, t, 0, 0) * A(m, t, 1, 1) - A(m, t, 0, 1) * A(m, t, 1, 0);
  };
  // e X'' - b Y'' and -d X'' + a Y'' for columns X, Y of A (3.10-3.15): delta L^-1 (X'', Y'').
  auto first = [=](const M& m, double t, int col) {
    return A(m, t, 1, 1) * ddA(m, t, 0, col) - A(m, t, 0, 1) * ddA(m, t, 1, col);
  };
  auto second = [=](const M& m, double t, int col) {
    return -A(m, t, 1, 0) * ddA(m, t, 0, col) + A(m, t, 0, 0) * ddA(m, t, 1, col);
  };
  // Z = (a, b, a', b') or (d, e, d', e') for row r, and the thesis's B (3.22, 3.23).
  auto z_of = [=](const M& m, double t, int r) {
    return Eigen::Vector4d(m.at(t).a(r, 0), m.at(t).a(r, 1), m.at(t).da(r, 0), m.at(t).da(r, 1));
  };
  auto b_of = [](const M& m) {
    Eigen::Matrix4d b = Eigen::Matrix4d::Zero();
    b.topRightCorner<2, 2>().setIdentity();
    b(2, 0) = m.c1.real();
    b(2, 1) = m.c2.real();
    b(3, 0) = m.c3.real();
    b(3, 1) = m.c4.real();
    return b;
  };
  // The largest entry of |Z(t) - exp(tB) Z(0)| for row r (3.24-3.26).
  auto exp_gap = [=](const M& m, double t, int r) {
    return C((z_of(m, t, r) - (t * b_of(m)).exp() * z_of(m, 0.0, r)).cwiseAbs().maxCoeff());
  };
  auto zero = [](const M&, double) { return C(0.0); };
  std::vector<TimedEquation> eqs = {
      {"3.9+", false,
       [=](const M& m, double t) {  // local acceleration of (x0, y0) = (0.3, -0.7), 2nd row
         return (second(m, t, 0) * 0.3 - second(m, t, 1) * 0.7 + second(m, t, 2)) / det(m, t);
       },
       [](const M& m, double) { return m.c2 * 0.3 - m.c4 * 0.7 + m.c6; }},
      {"3.10", false, [=](const M& m, double t) { return first(m, t, 0); },
       [=](const M& m, double t) { return m.c1 * det(m, t); }},
      {"3.11", false, [=](const M& m, double t) { return second(m, t, 0); },
       [=](const M& m, double t) { return m.c2 * det(m, t); }},
      {"3.12", false, [=](const M& m, double t) { return first(m, t, 1); },
       [=](const M& m, double t) { return m.c3 * det(m, t); }},
      {"3.13", false, [=](const M& m, double t) { return second(m, t, 1); },
       [=](const M& m, double t) { return m.c4 * det(m, t); }},
      {"3.14", false, [=](const M& m, double t) { return first(m, t, 2); },
       [=](const M& m, double t) { return m.c5 * det(m, t); }},
      {"3.15", false, [=](const M& m, double t) { return second(m, t, 2); },
       [=](const M& m, double t) { return m.c6 * det(m, t); }},
      {"3.16", false, [=](const M& m, double t) { return ddA(m, t, 0, 0); },
       [=](const M& m, double t) { return A(m, t, 0, 0) * m.c1 + A(m, t, 0, 1) * m.c2; }},
      {"3.17", false, [=](const M& m, double t) { return ddA(m, t, 0, 1); },
       [=](const M& m, double t) { return A(m, t, 0, 0) * m.c3 + A(m, t, 0, 1) * m.c4; }},
      {"3.20", false, [=](const M& m, double t) { return ddA(m, t, 1, 1); },  // 2nd row of M A
       [=](const M& m, double t) { return m.c3 * A(m, t, 1, 0) + m.c4 * A(m, t, 1, 1); }},
      {"3.21", false,
       [=](const M& m, double t) {
         const Eigen::Vector4d dz(m.at(t).da(0, 0), m.at(t).da(0, 1), m.at(t).dda(0, 0),
                                  m.at(t).dda(0, 1));
         return C((dz - b_of(m) * z_of(m, t, 0)).cwiseAbs().maxCoeff());
       },
       zero},
      {"3.24", false, [=](const M& m, double t) { return exp_gap(m, t, 0) + exp_gap(m, t, 1); },
       zero},
      {"3.25", false, [=](const M& m, double t) { return exp_gap(m, t, 0); }, zero},
      {"3.26", false, [=](const M& m, double t) { return exp_gap(m, t, 1); }, zero},
      {"3.53", false, [=](const M& m, double t) { return first(m, t, 2); },
       [=](const M& m, double t) { return m.c5 * det(m, t); }},
      {"3.54", false, [=](const M& m, double t) { return second(m, t, 2); },
       [=](const M& m, double t) { return m.c6 * det(m, t); }},
      {"3.55", false,
       [=](const M& m, double t) { return m.c5 * A(m, t, 0, 0) + m.c6 * A(m, t, 0, 1); },
       [=](const M& m, double t) { return ddA(m, t, 0, 2); }},
      {"3.56", false,
       [=](const M& m, double t) { return m.c5 * A(m, t, 1, 0) + m.c6 * A(m, t, 1, 1); },
       [=](const M& m, double t) { return ddA(m, t, 1, 2); }},
      // 3.57-3.60 at rest with the printed integrals: S1 (3.57) is the same at t and at 1;
      // S1 t + S2 (3.59) is affine in t, so its second difference over t - 0.2, t, t + 0.2 is 0.
      {"3.57", true,
       [=](const M& m, double t) { return dA(m, t, 0, 2) - m.c5 * m.int_a(t) - m.c6 * m.int_b(t); },
       [=](const M& m, double) {
         return dA(m, 1.0, 0, 2) - m.c5 * m.int_a(1.0) - m.c6 * m.int_b(1.0);
       }},
      {"3.58", true,
       [=](const M& m, double t) { return dA(m, t, 1, 2) - m.c5 * m.int_d(t) - m.c6 * m.int_e(t); },
       [=](const M& m, double) {
         return dA(m, 1.0, 1, 2) - m.c5 * m.int_d(1.0) - m.c6 * m.int_e(1.0);
       }},
      {"3.59", true,
       [=](const M& m, double t) {
         auto s = [&](double u) { return A(m, u, 0, 2) - m.c5 * m.int2_a(u) - m.c6 * m.int2_b(u); };
         return s(t - 0.2) - 2.0 * s(t) + s(t + 0.2);
       },
       zero},
      {"3.60", true,
       [=](const M& m, double t) {
         auto s = [&](double u) { return A(m, u, 1, 2) - m.c5 * m.int2_d(u) - m.c6 * m.int2_e(u); };
         return s(t - 0.2) - 2.0 * s(t) + s(t + 0.2);
       },
       zero},
      {"3.61", true, [=](const M& m, double t) { return A(m, t, 0, 0); },
       [](const M& m, double t) {
         return (m.E(m.l1, t) * (m.y + m.z) + m.E(m.l3, t) * (m.y - m.z)) / (4.0 * m.y);
       }},
      {"3.62", true, [=](const M& m, double t) { return A(m, t, 0, 1); },
       [](const M& m, double t) { return m.c3 * (m.E(m.l1, t) - m.E(m.l3, t)) / (4.0 * m.y); }},
      {"3.63", true, [=](const M& m, double t) { return A(m, t, 1, 0); },
       [](const M& m, double t) { return m.c2 * (m.E(m.l1, t) - m.E(m.l3, t)) / (4.0 * m.y); }},
      {"3.64", true, [=](const M& m, double t) { return A(m, t, 1, 1); },
       [](const M& m, double t) {
         return (m.E(m.l1, t) * (m.y - m.z) + m.E(m.l3, t) * (m.y + m.z)) / (4.0 * m.y);
       }},
      // The integrals: their derivatives by central differences are the true entries (single)
      // and the printed single integrals (double).
      {"3.65", true, [=](const M& m, double t) { return A(m, t, 0, 0); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int_a(u); }, t); }},
      {"3.66", true, [=](const M& m, double t) { return A(m, t, 0, 1); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int_b(u); }, t); }},
      {"3.67", true, [=](const M& m, double t) { return A(m, t, 1, 0); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int_d(u); }, t); }},
      {"3.68", true, [=](const M& m, double t) { return A(m, t, 1, 1); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int_e(u); }, t); }},
      {"3.69", true, [](const M& m, double t) { return m.int_a(t); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int2_a(u); }, t); }},
      {"3.70", true, [](const M& m, double t) { return m.int_b(t); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int2_b(u); }, t); }},
      {"3.71", true, [](const M& m, double t) { return m.int_d(t); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int2_d(u); }, t); }},
      {"3.72", true, [](const M& m, double t) { return m.int_e(t); },
       [](const M& m, double t) { return derivative([&](double u) { return m.int2_e(u); }, t); }},
  };
  // Chapter 5 restates some: 5.2, 5.3 are 3.25, 3.26; 5.113-5.116 are 3.53-3.56.
  const std::pair<const char*, const char*> restated[] = {{"5.2", "3.25"},   {"5.3", "3.26"},
                                                          {"5.113", "3.53"}, {"5.114", "3.54"},
                                                          {"5.115", "3.55"}, {"5.116", "3.56"}};
  for (const auto& [number, same_as] : restated)
    for (std::size_t i = 0, n = eqs.size(); i < n; ++i)
      if (std::string(eqs[i].number) == same_as) {
        TimedEquation copy = eqs[i];
        copy.number = number;
        eqs.push_back(copy);
      }
  return eqs;
}

// The printed local acceleration before 3.10 repeats its first row as its second; the second
// row is -d a'' + a d'' ... (the form 3.11, 3.13 and 3.15 then use), in chapter3_in_time().
TimedEquation local_acceleration_as_printed() {
  return {"3.9+", false,
          [](const Moving& m, double t) {
            const Moving::State s = m.at(t);
            const Eigen::Vector3d p(0.3, -0.7, 1.0);
            const Eigen::Vector3d acc = s.dda * p;
            const double delta = s.a(0, 0) * s.a(1, 1) - s.a(0, 1) * s.a(1, 0);
            return C((s.a(1, 1) * acc(0) - s.a(0, 1) * acc(1)) / delta);  // the first row again
          },
          [](const Moving& m, double) { return m.c2 * 0.3 - m.c4 * 0.7 + m.c6; }};
}

double timed_gap(const TimedEquation& e, const Moving& m, double t) {
  const C l = e.lhs(m, t), r = e.rhs(m, t);
  return std::abs(l - r) / std::max({1.0, std::abs(l), std::abs(r)});
}

double relative_gap(const Equation& e, const Truth& q) {
  const C l = e.lhs(q);
  auto gap = [&](const C r) { return std::abs(l - r) / std::max({1.0, std::abs(l), std::abs(r)}); };
  const double principal = gap(e.rhs(q));
  return e.rhs_other_root ? std::min(principal, gap(e.rhs_other_root(q))) : principal;
}

TEST(ThesisErrata, PrintedEquationsThatHoldHoldOnRandomUams) {
  std::mt19937_64 rng(testing::test_seed() + 81);
  int principal_root_wrong = 0;
  for (int s = 0; s < 200; ++s) {
    const Truth rest = sample(rng, true), moving = sample(rng, false);
    for (const Equation& e : holding()) {
      const Truth& q = e.at_rest ? rest : moving;
      const double gap = relative_gap(e, q);
      EXPECT_LT(gap, kHolds) << "eq. " << e.number << ", sample " << s;
      if (e.rhs_other_root && std::string(e.number) == "3.43" &&
          std::abs(e.lhs(q) - e.rhs(q)) > kHolds * std::abs(e.lhs(q)))
        ++principal_root_wrong;
    }
  }
  std::cout << "[errata] 3.41-3.48 need the non-principal square root on " << principal_root_wrong
            << " of 200 samples\n";
}

TEST(ThesisErrata, AmbiguousReadingsOneFailsOneHolds) {
  std::mt19937_64 rng(testing::test_seed() + 85);
  for (const Erratum& e : ambiguous_readings()) {
    double other_worst = 0.0;
    std::mt19937_64 local(rng());
    for (int s = 0; s < 200; ++s) {
      const Truth q = sample(local, false);
      other_worst = std::max(other_worst, relative_gap(e.printed, q));
      EXPECT_LT(relative_gap(e.corrected, q), kHolds)
          << "eq. " << e.printed.number << " read as it holds";
    }
    std::cout << "[errata] eq. " << e.printed.number << " read the other way: worst relative gap "
              << other_worst << "\n";
    EXPECT_GT(other_worst, kFails) << "eq. " << e.printed.number << " holds read either way";
  }
}

TEST(ThesisErrata, Chapter3EquationsHoldInTimeOnTrueMotions) {
  std::mt19937_64 rng(testing::test_seed() + 83);
  for (int s = 0; s < 100; ++s) {
    const Moving rest = sample_moving(rng, true), moving = sample_moving(rng, false);
    for (const TimedEquation& e : chapter3_in_time())
      for (double t : {0.3, 0.7, 1.4}) {
        const Moving& m = e.at_rest ? rest : moving;
        EXPECT_LT(timed_gap(e, m, t), kHolds)
            << "eq. " << e.number << ", sample " << s << ", t " << t;
      }
  }
}

TEST(ThesisErrata, PrintedLocalAccelerationRepeatsItsFirstRow) {
  std::mt19937_64 rng(testing::test_seed() + 84);
  double worst = 0.0;
  for (int s = 0; s < 100; ++s)
    worst =
        std::max(worst, timed_gap(local_acceleration_as_printed(), sample_moving(rng, false), 0.7));
  std::cout << "[errata] the local acceleration before 3.10 as printed: worst relative gap "
            << worst << "\n";
  EXPECT_GT(worst, kFails);
}

TEST(ThesisErrata, PrintedErrataFailAndTheirCorrectionsHold) {
  std::mt19937_64 rng(testing::test_seed() + 82);
  for (const Erratum& e : errata()) {
    double printed_worst = 0.0;
    std::mt19937_64 local(rng());
    for (int s = 0; s < 200; ++s) {
      const Truth q = sample(local, e.printed.at_rest);
      printed_worst = std::max(printed_worst, relative_gap(e.printed, q));
      EXPECT_LT(relative_gap(e.corrected, q), kHolds) << "corrected eq. " << e.printed.number;
    }
    std::cout << "[errata] eq. " << e.printed.number << " as printed: worst relative gap "
              << printed_worst << "\n";
    EXPECT_GT(printed_worst, kFails) << "eq. " << e.printed.number << " holds as printed";
  }
}

// docs/thesis-ledger.csv: one row per equation (equation,status,test,note), checked against the
// tests above and against the pages that quote it.
struct LedgerRow {
  std::string equation, status, test, note;
};

// The fields of one CSV line; a field in double quotes may hold commas and "" for a quote.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<LedgerRow> ledger() {
  std::istringstream in(read_text(std::string(UAM_SOURCE_DIR) + "/docs/thesis-ledger.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "equation,status,test,note");
  std::vector<LedgerRow> rows;
  while (std::getline(in, line)) {
    const auto f = csv_fields(line);
    EXPECT_EQ(f.size(), 4u) << line;
    if (f.size() == 4) rows.push_back({f[0], f[1], f[2], f[3]});
  }
  return rows;
}

// "3.9" and the unnumbered displays named after it ("3.9+") or before it ("5.1-"), within
// 3.1-3.72 and 5.1-5.138.
bool valid_equation(const std::string& name) {
  std::string base = name;
  if (!base.empty() && (base.back() == '+' || base.back() == '-')) base.pop_back();
  const auto dot = base.find('.');
  if (dot == std::string::npos) return false;
  try {
    std::size_t used = 0;
    const int chapter = std::stoi(base.substr(0, dot));
    const int number = std::stoi(base.substr(dot + 1), &used);
    if (used != base.size() - dot - 1) return false;
    return (chapter == 3 && number >= 1 && number <= 72) ||
           (chapter == 5 && number >= 1 && number <= 138);
  } catch (const std::exception&) {
    return false;
  }
}

bool registered_test(const std::string& name) {
  const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    const ::testing::TestSuite& suite = *unit.GetTestSuite(i);
    for (int j = 0; j < suite.total_test_count(); ++j)
      if (name == std::string(suite.name()) + "." + suite.GetTestInfo(j)->name()) return true;
  }
  return false;
}

TEST(ThesisLedger, RowsAreWellFormedAndNameTestsThatExist) {
  const std::set<std::string> statuses = {"holds", "erratum", "ambiguous", "definition",
                                          "not-checkable"};
  std::set<std::string> seen;
  for (const LedgerRow& row : ledger()) {
    EXPECT_TRUE(valid_equation(row.equation)) << "not an equation of the thesis: " << row.equation;
    EXPECT_TRUE(seen.insert(row.equation).second) << row.equation << " is in the ledger twice";
    EXPECT_TRUE(statuses.count(row.status)) << row.equation << ": status " << row.status;
    if (row.status == "holds" || row.status == "erratum") {
      EXPECT_TRUE(registered_test(row.test))
          << row.equation << " (" << row.status << ") names no test of this suite: '" << row.test
          << "'";
    }
    if (row.status == "erratum" || row.status == "ambiguous" || row.status == "not-checkable") {
      EXPECT_FALSE(row.note.empty()) << row.equation << " (" << row.status << ") needs a note";
    }
  }
}

TEST(ThesisLedger, HasEveryNumberedEquation) {
  std::set<std::string> in_ledger;
  for (const LedgerRow& row : ledger()) in_ledger.insert(row.equation);
  for (const auto& [chapter, last] : {std::pair{3, 72}, std::pair{5, 138}})
    for (int n = 1; n <= last; ++n) {
      const std::string eq = std::to_string(chapter) + "." + std::to_string(n);
      EXPECT_TRUE(in_ledger.count(eq)) << "eq. " << eq << " is not in docs/thesis-ledger.csv";
    }
}

// Each equation a test above evaluates is in the ledger as checked, and a row that names one of
// those tests is among the equations it evaluates.
TEST(ThesisLedger, AgreesWithTheEquationsTheTestsEvaluate) {
  std::map<std::string, std::set<std::string>> evaluated;
  for (const Equation& e : holding())
    evaluated["ThesisErrata.PrintedEquationsThatHoldHoldOnRandomUams"].insert(e.number);
  for (const Erratum& e : errata())
    evaluated["ThesisErrata.PrintedErrataFailAndTheirCorrectionsHold"].insert(e.printed.number);
  for (const Erratum& e : ambiguous_readings())
    evaluated["ThesisErrata.AmbiguousReadingsOneFailsOneHolds"].insert(e.printed.number);
  for (const TimedEquation& e : chapter3_in_time())
    evaluated["ThesisErrata.Chapter3EquationsHoldInTimeOnTrueMotions"].insert(e.number);
  evaluated["ThesisErrata.PrintedLocalAccelerationRepeatsItsFirstRow"].insert(
      local_acceleration_as_printed().number);
  std::map<std::string, LedgerRow> by_equation;
  for (const LedgerRow& row : ledger()) by_equation[row.equation] = row;
  for (const auto& [test, numbers] : evaluated)
    for (const std::string& n : numbers) {
      const auto row = by_equation.find(n);
      ASSERT_NE(row, by_equation.end())
          << test << " evaluates " << n << ", which is not in the ledger";
      EXPECT_TRUE(row->second.status == "holds" || row->second.status == "erratum" ||
                  row->second.status == "ambiguous")
          << n << " is evaluated by " << test << " but is '" << row->second.status << "'";
    }
  for (const auto& [n, row] : by_equation) {
    if (evaluated.count(row.test)) {
      EXPECT_TRUE(evaluated[row.test].count(n))
          << n << " names " << row.test << ", which does not evaluate it";
    }
  }
}

// The equations named in the parentheses after `marker` in `text`.
std::set<std::string> listed_after(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << "no '" << marker << "'";
  std::set<std::string> out;
  if (at == std::string::npos) return out;
  const auto end = text.find(')', at + marker.size());
  std::istringstream list(text.substr(at + marker.size(), end - at - marker.size()));
  std::string item;
  while (std::getline(list, item, ',')) {
    item.erase(0, item.find_first_not_of(" \n"));
    item.erase(item.find_last_not_of(" \n") + 1);
    out.insert(item);
  }
  return out;
}

// Text with each run of white space made one space, so that a claim may wrap.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool space = std::isspace(static_cast<unsigned char>(c)) != 0;
    if (!space)
      out += c;
    else if (!out.empty() && out.back() != ' ')
      out += ' ';
  }
  return out;
}

TEST(ThesisLedger, ErrataPageAndReadmeAgreeWithIt) {
  const std::vector<LedgerRow> rows = ledger();
  auto count_of = [&](const std::string& status) {
    return std::count_if(rows.begin(), rows.end(),
                         [&](const LedgerRow& r) { return r.status == status; });
  };
  std::set<std::string> errata_rows;
  int numbered = 0;
  for (const LedgerRow& row : rows) {
    if (row.status == "erratum") errata_rows.insert(row.equation);
    if (row.equation.back() != '+' && row.equation.back() != '-') ++numbered;
  }
  // The table of docs/thesis-errata.md: its rows "| 5.7 | ..." up to the next heading.
  const std::string page = read_text(std::string(UAM_SOURCE_DIR) + "/docs/thesis-errata.md");
  const auto table = page.find("## Equations that do not hold as printed");
  ASSERT_NE(table, std::string::npos);
  std::istringstream lines(page.substr(table, page.find("\n## ", table + 1) - table));
  std::set<std::string> page_rows;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("| ", 0) == 0 && line.size() > 2 &&
        std::isdigit(static_cast<unsigned char>(line[2])))
      page_rows.insert(line.substr(2, line.find(' ', 2) - 2));
  EXPECT_EQ(page_rows, errata_rows) << "docs/thesis-errata.md's table against the ledger";

  EXPECT_NE(one_line(page).find("covers " + std::to_string(numbered) + " of the 210"),
            std::string::npos)
      << "docs/thesis-errata.md's count of the ledger's numbered equations";

  const std::string readme = one_line(read_text(std::string(UAM_SOURCE_DIR) + "/README.md"));
  EXPECT_EQ(listed_after(readme, "do not hold as printed ("), errata_rows) << "README.md";
  for (const std::string& claim :
       {"accounts for " + std::to_string(numbered) + " of the thesis's 210",
        std::to_string(count_of("definition")) + " definitions",
        std::to_string(count_of("holds")) + " that hold",
        std::to_string(count_of("ambiguous")) + " whose text reads two ways",
        std::to_string(errata_rows.size()) + " that do not hold as printed"})
    EXPECT_NE(readme.find(claim), std::string::npos) << "README.md does not say '" << claim << "'";
}

}  // namespace
}  // namespace uam
