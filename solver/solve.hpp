// Poses to motions in closed form: SAM, UAM from rest (thesis sec. 3.4), UAM through an
// intermediate pose at t = 1/2 (thesis sec. 3.5, ch. 5), in 2D and 3D.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solver/motion.hpp"

namespace uam {

/// SAM: A(t) = G1^t = exp(t L), L = log G1 (principal), G1 = F0^-1 F1.
/// Exists iff the linear part of G1 has no real eigenvalue in (-inf, 0] (docs/math.md).
template <int D>
Result<ClosedFormMotion<D>> unchecked_sam(const Vertices<D>& p0, const Vertices<D>& p1);

/// UAM from rest (thesis case 1): A(0) = I, A'(0) = 0, A(1) = G1, so
/// A(t) = cosh(t arccosh G1) = T_t(G1), K = (arccosh G1)^2 (principal).
/// Exists iff the linear part of G1 has no real eigenvalue in (-inf, -1] (docs/math.md).
template <int D>
Result<ClosedFormMotion<D>> unchecked_uam_rest(const Vertices<D>& p0, const Vertices<D>& p1);

/// UAM through Gm = F0^-1 Fm at t = 1/2 (thesis case 2): with c = C(1/2) = Fm^-1 (F0 + F1) / 2
/// (the doubling formula, docs/math.md), K = 4 arccosh(c)^2 and V = (Gm - c) S(1/2)^-1, so that
/// A(t) = T_2t(c) + (Gm - c) U_2t-1(c). Exists iff the linear part of c has no real eigenvalue
/// in (-inf, -1] (docs/math.md).
template <int D>
Result<ClosedFormMotion<D>> unchecked_uam_mid(const Vertices<D>& p0, const Vertices<D>& pm,
                                              const Vertices<D>& p1);

/// The principal motion (every function on its principal branch), dispatched on the method:
/// `poses` holds pose_count(m) poses. A motion is returned only if it
/// reproduces its own poses (t = 0, 1, and 1/2 for uam-mid): within thresholds::kPoseResidual
/// eps of their scale, or else, solved again in the rigid frame of the first pose, the closer
/// of the two within the bound their conditioning allows (thresholds::kConditionedResidual).
/// Otherwise the failure is ill-conditioned, with the residual in its message (invalid-input
/// where the evaluation overflows double range). unchecked_sam, unchecked_uam_rest and
/// unchecked_uam_mid are the unchecked first attempts.
template <int D>
Result<ClosedFormMotion<D>> solve_principal(Method m, const std::vector<Vertices<D>>& poses);

/// The motion solve() returns: solve_principal's where it exists; where that fails with
/// no-real-solution but another real UAM exists (a derogatory G1 or c, an eigenvalue at -1:
/// solve_all_closed_form, branches.hpp), the default of those; else solve_principal's failure.
/// Defined in branches.cpp.
template <int D>
Result<ClosedFormMotion<D>> solve_closed_form(Method m, const std::vector<Vertices<D>>& poses);

/// classify() of the principal motion alone: its failure for a degenerate pose or an eigenvalue
/// on the method's branch cut.
template <int D>
std::optional<Failure> classify_principal(Method m, const std::vector<Vertices<D>>& poses);

/// The matrix whose function the method takes, in the first pose's frame: G1 = F0^-1 F1 (sam,
/// uam-rest) or c = Fm^-1 (F0 + F1) / 2 (uam-mid); or the failure of a wrong pose count or a
/// degenerate pose.
template <int D>
Result<Hom<D>> closed_form_argument(Method m, const std::vector<Vertices<D>>& poses);

/// The ill-conditioned failure of a motion that misses its poses by `residual` (relative to
/// their scale; infinite where it overflows) after the rigid-frame retry, beyond `bound`.
Failure missed_poses_failure(double residual, double bound);

/// The largest pose residual that solve_closed_form accepts after its rigid-frame retry:
/// kConditionedResidual eps kappa_F kappa_cut (at most kMaxPoseResidual), for poses whose frames
/// exist (else kMaxPoseResidual).
template <int D>
double closed_form_residual_bound(Method m, const std::vector<Vertices<D>>& poses);

}  // namespace uam
