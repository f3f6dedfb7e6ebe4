// Independent reference at high precision (MPFR through mpreal, 128 bits or more): the motion
// is the root of its own defining equations, found by Newton's method on MPFR numbers with
// Eigen's MatrixFunctions exp (scaling and squaring on mpreal) as the only matrix function:
//   SAM       exp(L) = G1                                   (unknown L),
//   uam-rest  C(1) = G1, V = 0                              (unknown K),
//   uam-mid   C(1/2) + V S(1/2) = Gm,  C(1) + V S(1) = G1   (unknowns K and V),
// with C(t), S(t) read off exp(t [[0, K], [I, 0]]) = [[C, K S], [S, C]] (thesis eq. 3.24).
// Neither the closed form nor the doubling formula is used: the start is the double-precision
// MatrixFunctions reference (reference/matfun.hpp), which also decides existence (the branch
// is the principal one because Newton starts on it), and convergence is verified by the
// residual at the working precision. Any dimension n.
#pragma once

#include <memory>
#include <vector>

#include "reference/matfun.hpp"

namespace uam::reference {

/// Working precision of the tests' ground truth: 256 bits (77 digits) leaves the Newton
/// iteration's finite-difference Jacobian (step 2^-128) accurate to far beyond double.
constexpr int kDefaultPrecisionBits = 128;

class HighPrecisionMotion {
 public:
  struct State;
  explicit HighPrecisionMotion(std::shared_ptr<const State> state) : state_(std::move(state)) {}

  /// Vertices at t (n x (n+1)), evaluated at the working precision and rounded to double.
  DynamicMatrix vertices(double t) const;
  /// K = A^-1 A'' (L^2 for a SAM) and V = A'(0) (L for a SAM), rounded to double.
  DynamicMatrix local_acceleration() const;
  DynamicMatrix initial_velocity() const;
  /// Worst misfit of the motion to its poses, in units of the relative motion, at the working
  /// precision (a number near 2^-bits when Newton converged).
  double residual() const;
  int newton_iterations() const;

 private:
  std::shared_ptr<const State> state_;
};

/// Solves the method at `bits` of precision. Fails with the double reference's kInvalidInput,
/// kDegeneratePose or kNoRealSolution (matfun_start decides existence), or with kIllConditioned
/// when Newton did not reach the working precision (the message gives the residual).
Result<HighPrecisionMotion> high_precision_solve(Method method,
                                                 const std::vector<DynamicMatrix>& poses,
                                                 int bits = kDefaultPrecisionBits);

}  // namespace uam::reference

namespace uam::reference {

/// An order-n motion A^(n) = A M through poses at normalised times (0 =) s_0 < ... < s_p (= 1),
/// found at high precision as the root of its own defining equations (docs/math.md, "Order-n
/// motions from rest", "Through n + 1 poses"), never through F_n or its kernels:
///   A(s) = [I, D_1, ..., D_{n-1}] exp(s C) [I; 0; ...; 0],
///   C = [[0, ..., 0, M], [I, 0, ..., 0], ..., [0, ..., I, 0]]  (block companion),
/// the state (A, A', ..., A^(n-1)) of the ODE evolving by its right product with C. With p + 1
/// poses the unknowns are M and D_1 .. D_{p-1} (the higher D_k are 0): two poses, the motion from
/// rest; n + 1 poses, order-3's problem. Newton runs on MPFR numbers from a caller's start (the
/// double Jacobian from Eigen's MatrixFunctions exp of C); convergence to the working precision
/// certifies a root near the start, not which branch it is on.
class HighPrecisionOrderN {
 public:
  struct State;
  explicit HighPrecisionOrderN(std::shared_ptr<const State> state) : state_(std::move(state)) {}

  /// Vertices at normalised time s, evaluated at the working precision and rounded to double.
  DynamicMatrix vertices(double s) const;
  /// M and D_k = A^(k)(0) (k = 1 .. n - 1, zero where not free), first pose's frame, rounded.
  DynamicMatrix local_derivative() const;
  std::vector<DynamicMatrix> initial_derivatives() const;
  /// Worst misfit to the poses in units of the relative motions, at the working precision.
  double residual() const;
  int newton_iterations() const;

 private:
  std::shared_ptr<const State> state_;
};

/// Refines (start_m, start_initial) into the order-n motion through `poses` at normalised
/// `times` (one per pose, the first 0 and the last 1; 2 <= poses <= order + 1). start_initial
/// holds the free D_k (poses - 2 of them). Fails with kInvalidInput on wrong sizes, and with
/// kIllConditioned when Newton does not reach the working precision (the message says by how
/// much it missed).
Result<HighPrecisionOrderN> high_precision_order_n(int order,
                                                   const std::vector<DynamicMatrix>& poses,
                                                   const std::vector<double>& times,
                                                   const DynamicMatrix& start_m,
                                                   const std::vector<DynamicMatrix>& start_initial,
                                                   int bits = kDefaultPrecisionBits);

}  // namespace uam::reference
