// Independent reference: the three methods through Eigen's general matrix functions
// (unsupported/Eigen/MatrixFunctions: Schur-Parlett exp, log, sqrt) on the homogeneous matrices,
// in any dimension n, with none of the closed form's machinery:
//   SAM       A(t) = exp(t log G1);
//   uam-rest  A(t) = cosh(t theta),  theta = arccosh G1;
//   uam-mid   K = 4 (arccosh c)^2, c = Fm^-1 (F0 + F1) / 2, V = (Gm - c) S(1/2)^-1 (docs/math.md),
//             A(t) = C(t) + V S(t) read off exp(t B), B = [[0, K], [I, 0]] (the thesis's
//             first-order system, eq. 3.24: exp(t B) = [[C, K S], [S, C]]),
// with arccosh X = log(X + sqrt(X - I) sqrt(X + I)) in complex arithmetic (the principal
// branch, as for scalars) and existence decided by docs/math.md's criteria on eigenvalues from
// Eigen's EigenSolver.
#pragma once

#include <Eigen/Dense>
#include <uam/uam.hpp>
#include <vector>

namespace uam::reference {

using DynamicMatrix = Eigen::MatrixXd;

/// A pose in n dimensions: n+1 vertices, one per column (n x (n+1)).
struct MatfunMotion {
  DynamicMatrix f0;                      // frame of the first pose ((n+1) x (n+1))
  Eigen::MatrixXcd theta;                // log G1 (SAM) or arccosh G1 / arccosh c (UAM), complex
  DynamicMatrix acceleration, velocity;  // uam-mid only: K and V
  Method method = Method::kSam;

  /// A(t) relative to the first pose (real part of the complex evaluation).
  DynamicMatrix relative_pose(double t) const;
  /// Vertex positions at t (n x (n+1)).
  DynamicMatrix vertices(double t) const;
  /// The local acceleration K (L^2 for a SAM).
  DynamicMatrix local_acceleration() const;
};

/// The residual the reference may leave at its own poses, relative to their scale: Schur-Parlett
/// in double precision loses digits on clusters and near the identity (1e-11 seen on uniform
/// scalings), and 1e-8 still rejects the answers it gives where sqrt(X - I) of a Jordan block or
/// a log across a scattered cluster fails (misses of 1e-3 up to 1e143 and NaN).
constexpr double kMatfunResidual = 1e-8;

/// Solves the method for poses given as n x (n+1) vertex matrices (pose_count(method) of them).
/// Fails with kDegeneratePose, kNoRealSolution (a real eigenvalue of the linear part of G1, or
/// of c for uam-mid, on the method's cut), kIllConditioned (the motion misses its poses at
/// t = 0, (1/2,) 1 by more than kMatfunResidual of their scale; the message says by how much and
/// names an eigenvalue at 1 when there is one), or kInvalidInput (wrong pose count or shape).
Result<MatfunMotion> matfun_solve(Method method, const std::vector<DynamicMatrix>& poses);

/// The same without the check at the poses: a start for Newton's method (high_precision.hpp),
/// which verifies its own residual. Never fails with kIllConditioned.
Result<MatfunMotion> matfun_start(Method method, const std::vector<DynamicMatrix>& poses);

}  // namespace uam::reference
