// Comparison motions between two poses that interpolate the frame matrices directly:
//   lerp:  F(t) = (1 - t) F0 + t F1;
//   polar: M = R S (polar decomposition of the linear part); the rotation is interpolated by
//          angle (about the fixed axis of R0^T R1 in 3D), the stretch S and the translation
//          linearly (Shoemake & Duff 1992);
//   alexa: F(t) = exp((1 - t) log F0 + t log F1), principal real logarithms (Alexa 2002).
// lerp and polar interpolate world-frame quantities and alexa depends on the world origin: none
// is affine invariant, which `uam check` measures.
#pragma once

#include <memory>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_lerp(const Vertices<D>& p0, const Vertices<D>& p1);

/// Fails (no-real-solution) when P1 is a mirror image of P0: no rotation path exists.
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_polar(const Vertices<D>& p0,
                                                       const Vertices<D>& p1);

/// Fails (no-real-solution) when a world frame has a real eigenvalue in (-inf, 0].
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_alexa(const Vertices<D>& p0,
                                                       const Vertices<D>& p1);

}  // namespace uam
