// A 2D animation as an SVG document that plays in a browser (docs/animate.md, "SVG"): the
// shape's paths in world coordinates under a CSS animation of matrix(...) keyframes, one per
// frame, each the frame's carrier F(t) F(t0)^-1 exactly (to 12 digits); the poses drawn still.
#pragma once

#include <string>

#include "animate/animation.hpp"

namespace uam::animate {

/// Writes `a` (2D) to `file`; false with the reason in *error.
bool write_svg_animation(const SampledAnimation& a, const std::string& file, std::string* error);

/// The SVG text write_svg_animation writes.
std::string svg_animation_text(const SampledAnimation& a);

}  // namespace uam::animate
