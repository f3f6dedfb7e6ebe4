// Piecewise and blended SAMs (thesis sec. 3.6, after Rossignac & Vinacua 2011). With
// SAM(FA, t, FB) = FA (FA^-1 FB)^t the pose at t along the SAM from FA to FB, and
// SAM(FX, FA, t, FB) = SAM(FA, t, FB) FA^-1 FX the image of FX under that motion:
//   bisam:   bezier(FA, FB, FC, t) = SAM(SAM(FA, t, FB), t, SAM(FB, t, FC)), and
//            F(t) = bezier(FA, FL, FB, 2t) for t <= 1/2, bezier(FB, FR, FC, 2t - 1) after,
//            FL = leftControl(FA, FB, FC), FR = leftControl(FC, FB, FA),
//            leftControl(FA, FB, FC) = SAM(SAM(FA, 0.75, FB), FC, 0.25, FB)  (as printed);
//   polysam: the SAMs between consecutive poses, each on an equal share of [0, 1];
//   polysam-four-point: polysam through the poses refined by an interpolatory four-point rule:
//            the pose inserted between B and C is the cubic through A, B, C, D (at 0, 1, 2, 3)
//            at 3/2, evaluated by Neville's scheme with SAM(., s, .) in place of the linear
//            interpolation (quadratic through three poses at the ends). On poses related by one
//            affinity it reproduces that affinity's SAM, as the linear rule reproduces a line.
#pragma once

#include <memory>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

/// Fails where a SAM of the construction does not exist; the SAM between the two inner Bezier
/// poses is checked at thresholds-named sample times (kBisamExistenceSamples per half).
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_bisam(const Vertices<D>& pa, const Vertices<D>& pb,
                                                       const Vertices<D>& pc);

template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_polysam(const std::vector<Vertices<D>>& poses);

/// `rounds` subdivision rounds (each doubles the spans).
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_polysam_four_point(
    const std::vector<Vertices<D>>& poses, int rounds = 3);

/// Sample times per half of a bisam at which the inner SAM must exist: the construction fails
/// if it does not at any of them (between samples it is assumed to, as the poses move smoothly).
inline constexpr int kBisamExistenceSamples = 64;

}  // namespace uam
