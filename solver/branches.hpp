// Every real UAM through the poses of uam-rest and uam-mid, not only the principal one
// (docs/math.md, "Every real UAM").
//
// Both methods reduce to one matrix equation in K. From rest, A(1) = C(K) = G1. Through a
// midpoint, any UAM satisfies A(0) + A(1) = 2 A(1/2) C(K / 4) (the doubling formula), so
// C(K / 4) = c = Fm^-1 (F0 + F1) / 2, and V then follows from Gm. With C(K / s^2) =
// cosh(sqrt(K) / s) (s = 1 or 2), the real UAMs are the real homogeneous K (corner 0) whose
// sqrt(K) / s has cosh equal to X = G1 or c. Where the linear block M of X has a single
// eigenvector per eigenvalue, K commutes with X and is a polynomial in it, so each eigenvalue
// lambda of M takes one value theta of arccosh lambda (theta + 2 pi i k, up to sign) and K its
// eigenvalue (s theta)^2; K is real iff
//   lambda in [-1, 1]:   theta = i phi_n, phi_n = pi (n + n mod 2) + (-1)^n acos(lambda):
//                        every n (a frame that turns phi_n rather than acos(lambda));
//   lambda > 1:          theta = arccosh(lambda), real (n = 0 only);
//   lambda < -1:         none (no real preimage: cosh of a real or imaginary number is >= 1
//                        or in [-1, 1]), so no real UAM exists at all;
//   a complex pair:      theta + 2 pi i k at the first member, its conjugate at the second.
// Where M is derogatory (an eigenvalue with m >= 2 independent eigenvectors), non-primary
// choices exist as well: different real thetas on the eigenspace, or a conjugate pair of
// thetas on a plane of it (a real lambda below -1 or above 1 then has real K after all). They
// form continuous families (K conjugated by whatever commutes with M); each is listed once, as
// a representative whose eigen-directions are a basis of the eigenspace, with the family's
// dimension.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "solver/motion.hpp"
#include "solver/thresholds.hpp"

namespace uam {

/// The pose residual a motion built on an eigenbasis of condition kappa is held to: it rounds
/// like eps kappa^2, so kConditionedResidual eps kappa^2, never beyond kMaxPoseResidual.
inline double basis_pose_bound(double kappa) {
  return std::min(thresholds::kConditionedResidual * thresholds::kEps * kappa * kappa,
                  thresholds::kMaxPoseResidual);
}

/// One real UAM through the poses and the branch it takes.
template <int D>
struct BranchMotion {
  ClosedFormMotion<D> motion;
  /// The eigenvalues lambda of M (X's linear block) one per slot (a conjugate pair twice), the
  /// value theta of arccosh lambda taken at each (sqrt K has s theta), and its index: n for a
  /// real lambda (phi_n above), k for a pair (theta + 2 pi i k). All 0: the principal branch.
  std::vector<cplx> eigenvalue, root;
  std::vector<int> index;
  /// The integral of |A''(t)|_F^2 over [0, 1] in the first pose's frame (acceleration_energy).
  double measure = 0.0;
  /// The answer solve() gives: the principal motion where it exists, else the least measure.
  bool is_default = false;
  /// 0 for an isolated motion; else this motion represents a family of this dimension.
  int family_parameters = 0;
  std::string family;  // what the family's parameters are
};

/// Whether b, of solve_all_closed_form's list, is the principal branch: an isolated motion with
/// every arccosh index 0 (none where the list holds the principal motion alone).
template <int D>
bool on_principal_branch(const BranchMotion<D>& b) {
  if (b.family_parameters > 0) return false;
  for (int k : b.index)
    if (k != 0) return false;
  return true;
}

template <int D>
struct BranchSet {
  std::vector<BranchMotion<D>> motions;  // in increasing measure
  /// What was enumerated: the eigenvalues, the branches and the bound, and what was not.
  std::string searched;
  /// The pose residual every listed motion was held to (max over the poses of |P(t_i) - P_i| /
  /// scale): solve_closed_form's bound, or kConditionedResidual eps kappa(Q)^2 on an
  /// ill-conditioned eigenbasis (thresholds::kMaxBranchBasisCondition).
  double miss_bound = 0.0;
  /// False where a branch could not be built or verified (an ill-conditioned eigenbasis, a
  /// branch that misses its poses): the list may then lack real UAMs.
  bool complete = true;
};

/// The integral of |A''(t)|_F^2 = |A(t) K|_F^2 over [0, 1], relative to the first pose
/// (Gauss-Legendre, thresholds::kMeasureNodes nodes).
template <int D>
double acceleration_energy(const ClosedFormMotion<D>& m);

/// The same quadrature of the linear block alone, |A_l(t) K_l|_F^2, for the motions relative to
/// the first pose whose linear block meets the last pose Gb_l at t = 1 from K_l = P diag(lambda)
/// P^-1 (so V_l = (Gb_l - C_l(1)) S_l(1)^-1): node by node at most acceleration_energy's terms,
/// so a lower bound on it, whatever K's translation column and V's (A_l depends on K_l and V_l
/// alone). Computed in the eigenbasis, where C_l(t) = P cosh(t mu) P^-1 and S_l(t) = P sinh(t mu)
/// / mu P^-1 are diagonal (mu^2 = lambda): A_l(t) K_l = (P cosh(t mu) + W sinh(t mu) / mu)
/// diag(lambda) P^-1 with W = V_l P = (Gb_l P - P cosh(mu)) (sinh(mu) / mu)^-1. With every > 1,
/// the terms of every every-th node only: a lower bound on the full sum, at a fraction of its
/// cost. 0 (no bound) where sinh(mu) / mu vanishes or a term is not finite.
template <int D>
double linear_acceleration_energy(const Eigen::Matrix<cplx, D, D>& basis,
                                  const Eigen::Matrix<cplx, D, D>& basis_inverse,
                                  const Eigen::Matrix<cplx, D, 1>& eigenvalues,
                                  const Eigen::Matrix<double, D, D>& gb, int every = 1);

/// A lower bound, from one eigenpair (lambda, p) alone, on linear_acceleration_energy of every
/// block that has it (and so on those motions' measure): the block's A_l(t) K_l maps p to
/// lambda x(t), x(t) = p cosh(t mu) + w sinh(t mu) / mu with w = (Gb_l p - p cosh(mu)) (sinh(mu) /
/// mu)^-1 (the column of the block's W above, whatever the other eigenpairs), and |M|_F >= |M p|
/// / |p|, so node by node |A_l K_l|_F^2 >= |lambda|^2 |x(t)|^2 / |p|^2. 0 (no bound) where
/// sinh(mu) / mu vanishes or a term is not finite.
template <int D>
double eigenpair_acceleration_energy(const Eigen::Matrix<cplx, D, 1>& p, cplx lambda,
                                     const Eigen::Matrix<double, D, D>& gb);

/// max over i of |P(times[i]) - poses[i]| / configuration_scale(poses), infinity where a vertex is
/// not finite.
template <int D>
double pose_miss(const ClosedFormMotion<D>& m, const std::vector<Vertices<D>>& poses,
                 const std::vector<double>& times);

/// Every real UAM of method m (kUamRest or kUamMid) through `poses` whose arccosh values theta
/// satisfy |Im theta| <= pi + bound (0 <= bound <= thresholds::kMaxBranchBound), each checked
/// against the poses as solve_closed_form checks its motion. Fails with the principal solve's
/// failure for degenerate or invalid input, with no-real-solution only where the criterion
/// above proves that no real UAM exists (a simple eigenvalue below -1), and otherwise answers
/// the motions found (none only where a branch could not be verified: see `complete`).
template <int D>
Result<BranchSet<D>> solve_all_closed_form(Method m, const std::vector<Vertices<D>>& poses,
                                           double bound = thresholds::kBranchBound);

}  // namespace uam
