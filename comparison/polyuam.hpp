// polyUAM (thesis ch. 6, "Blended UAMs"): N >= 4 poses P_0 .. P_N-1 on equal spans of [0, 1].
// U_i is the UAM through P_i, P_i+1, P_i+2 (at its times 0, 1/2, 1). The first span follows the
// first half of U_0, the last span the second half of U_N-3, and span j in between blends
// linearly, with s the time within the span, (1 - s) U_j-1((1 + s) / 2) + s U_j(s / 2); both
// reach P_j at s = 0 and P_j+1 at s = 1. Each UAM's time runs at (N - 1) / 2 the global speed
// (3/2 for the thesis's four triangles). The middle spans are not UAMs.
#pragma once

#include <memory>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_polyuam(const std::vector<Vertices<D>>& poses);

}  // namespace uam
