// The existence criteria of docs/math.md evaluated in closed form on 2D poses, independently of the
// solver: the 2x2 linear parts are formed from the vertices directly and their eigenvalues from
// the quadratic formula. They draw the analytic boundary on the existence maps and judge every
// cell away from it.
//   sam:      no real eigenvalue of E0^-1 E1 in (-inf, 0];
//   uam-rest: no real eigenvalue of E0^-1 E1 in (-inf, -1];
//   uam-mid:  Em invertible and no real eigenvalue of c = Em^-1 (E0 + E1) / 2 in (-inf, -1];
//   and, for the UAMs, where that fails: a real UAM on another branch iff the matrix is a
//   multiple lambda I of the identity (a 2x2 real matrix with a repeated eigenvalue and two
//   eigenvectors), whose non-primary arccosh values (a conjugate pair, or two different ones)
//   give real K (docs/math.md, "Every real UAM"); a simple eigenvalue below -1 allows none;
//   bisam:    necessary only: the SAMs P0 -> Pm and Pm -> P1 exist (the inner SAMs of the
//             construction are not predicted).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "solver/types.hpp"

namespace uam {

/// How an existence map cell is classified (by the solver, or by the criterion). kOtherBranch:
/// the principal motion does not exist, but a real UAM on another branch does (docs/math.md,
/// "Every real UAM": a derogatory G1 or c whose repeated eigenvalue is below -1).
enum class CellClass { kExists, kNoRealSolution, kDegenerate, kNearBranchPoint, kOtherBranch };
const char* cell_class_name(CellClass c);

/// A cell within this distance of the branch point (0 for sam, -1 for the UAMs), measured from
/// the nearest eigenvalue of the criterion's matrix, is "near the branch point": there the
/// answer depends on rounding (docs/math.md), so the map shows it apart and does not judge it.
inline constexpr double kNearBranchPoint = 1e-6;

struct Criterion {
  CellClass cls;
  double branch_distance;  // |nearest eigenvalue - branch point|
  bool exact;              // the criterion is necessary and sufficient (false for bisam)
};

/// The criterion of `method` (sam, uam-rest, uam-mid, bisam) on poses {P0, P1} or {P0, Pm, P1}.
Criterion analytic_existence(const std::string& method, const std::vector<Vertices<2>>& poses);

/// Eigenvalues of a 2x2 matrix by the quadratic formula.
std::array<std::complex<double>, 2> eigenvalues_2x2(const Eigen::Matrix2d& m);

}  // namespace uam
