// The measures of one motion (analysis/measures.hpp) as JSON: the fields `uam compare` writes
// in compare.json and the viewer's /api/measures answers.
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/measures.hpp"

namespace uam {

/// A number as JSON, or "inf" / "-inf" / "nan" where it is not finite (JSON has no such number).
nlohmann::json finite_or_string(double v);

/// Every measure of `m`, by name (local_acceleration_*, unsteadiness_*, vertices, volumes,
/// rigidity and similarity), with "analytic_derivatives"; not the method or its existence.
nlohmann::json measures_json(const MotionMeasures& m);

}  // namespace uam
