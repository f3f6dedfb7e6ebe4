// The state of a motion at one time: a frame and its first two time derivatives.
#pragma once

#include "solver/types.hpp"

namespace uam {

/// A(t) and its first two time derivatives (or F(t), F', F'' for world frames).
template <int D>
struct MotionState {
  Hom<D> pose;          // A(t)
  Hom<D> velocity;      // A'(t)
  Hom<D> acceleration;  // A''(t)
};

}  // namespace uam
