// The thesis's printed equations (secs. 3.4 and ch. 5) checked one by one on true UAMs: each
// is evaluated as printed (as read from the seed text) on random K, V, with the poses and
// exp(tB) from Eigen's matrix exponential (never the closed form), and either holds or is
// listed in docs/thesis-errata.md with the corrected form, which must hold. Notation as in
// reference/thesis.hpp: N = [[c1, c2], [c3, c4]] acts on the rows, y = sqrt(dc),
// lambda1 = sqrt(x + y), lambda3 = sqrt(x - y); primes mark the intermediate pose Gm = A(1/2)
// (a'11 ...) and the initial velocity (a'(0) ...).
#include <gtest/gtest.h>

#include <complex>
#include <functional>
#include <iostream>
#include <random>
#include <unsupported/Eigen/MatrixFunctions>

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
      {"5.50", false, [](const Truth& q) { return q.O(q.l3, 1) / q.O(q.l3, 0.5); },
       [](const Truth& q) {
         const C w = q.c2 / (q.y - q.z);
         return (q.a11 - q.a12 * w + 1.0) / (q.m11 - q.m12 * w);
       }},
  };
  return eqs;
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
      // sqrt(dc) from lambda1, lambda3: printed (lambda1 - lambda3) / 2; from 5.110-5.111 it is
      // (lambda1^2 - lambda3^2) / 2 (the thesis's own 3.50).
      {{"5.112", false, [](const Truth& q) { return q.y; },
        [](const Truth& q) { return (q.l1 - q.l3) / 2.0; }},
       {"5.112", false, [](const Truth& q) { return q.y; },
        [](const Truth& q) { return (q.l1 * q.l1 - q.l3 * q.l3) / 2.0; }}},
  };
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

}  // namespace
}  // namespace uam
