// Existence of real motions (docs/math.md, "Existence (real, primary branch)").
#pragma once

#include <optional>
#include <string_view>
#include <uam/uam.hpp>

#include "solver/spectrum.hpp"

namespace uam {

/// The principal real function exists iff no real eigenvalue of the linear part lies on the
/// branch cut (-inf, cut_end]: cut_end = 0 for log (SAM), -1 for arccosh^2 (UAM, both cases).
/// An eigenvalue at cut_end = -1 itself is the branch point (a half turn): reported as such.
/// Returns the failure naming the eigenvalue and the cut, or nothing when the motion exists.
std::optional<Failure> branch_cut_failure(const Spectrum& linear, double cut_end,
                                          std::string_view matrix, std::string_view function);

}  // namespace uam
