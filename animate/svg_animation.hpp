// A 2D animation as an SVG document that plays in a browser (docs/animate.md, "SVG"): the
// shape's paths in world coordinates under a CSS animation of matrix(...) keyframes, one per
// frame, each the frame's carrier F(t) F(t0)^-1 exactly (to 12 digits); the poses drawn still.
#pragma once

#include <string>

#include "animate/animation.hpp"

namespace uam::animate {

/// Writes `a` (2D) to `file`; false with the reason in *error.
bool write_svg_animation(const SampledAnimation& a, const std::string& file, std::string* error);

/// The SVG text of animations side by side, each in its own panel under its label, all panels
/// at one scale (the bounds of all of them); write_svg_animation writes one, unlabelled.
std::string svg_animation_text(const std::vector<SampledAnimation>& panels,
                               const std::vector<std::string>& labels);

/// Writes the panels side by side to `file`; false with the reason in *error.
bool write_svg_animations(const std::vector<SampledAnimation>& panels,
                          const std::vector<std::string>& labels, const std::string& file,
                          std::string* error);

}  // namespace uam::animate
