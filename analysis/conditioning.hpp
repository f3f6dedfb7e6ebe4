// The conditioning of a configuration, computed independently of the solver (Eigen's iterative
// eigensolver for the eigenvalues of G1 or c): what the tests and the stress run hold a
// motion's residual at its poses to, restating solve()'s own bound (solver/thresholds.hpp).
#pragma once

#include <vector>

#include "solver/solve.hpp"

namespace uam {

/// The largest cond_F(E) = |E|_F |E^-1|_F of the poses' edge matrices, at least 1.
template <int D>
double frames_condition(const std::vector<Vertices<D>>& poses);

/// The largest (1 + |z - a|) / dist(z, cut) over the eigenvalues z of the linear part of G1
/// (sam, uam-rest) or c (uam-mid), the method's cut being (-inf, a], a = 0 (log) or -1
/// (arccosh), at least 1: the log's and arccosh's derivatives grow like the inverse distance.
template <int D>
double cut_condition(Method m, const std::vector<Vertices<D>>& poses);

/// The residual at the poses that solve() allows: 1e4 eps frames_condition cut_condition, at
/// most 1e-6 of the configuration's scale (thresholds::kConditionedResidual,
/// kMaxPoseResidual).
template <int D>
double stated_pose_bound(Method m, const std::vector<Vertices<D>>& poses);

}  // namespace uam
