// One `uam eval` line, read and checked: everything its answer needs. Two readers make it: the
// plain-line reader here (the fast path, for lines in the form the contract documents) and the
// general JSON reader of eval.cpp, which answers every other line and words every error.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "comparison/catalog.hpp"

namespace uam {

struct EvalCase {
  std::string id = "null";  // the id as the answer prints it (JSON text)
  const MotionKind* kind = nullptr;
  bool general = false;  // "solver": "matfun"
  int dimension = 0;
  std::vector<Eigen::MatrixXd> poses;  // dimension x (dimension + 1): a column per point
  std::vector<double> times;
  std::vector<double> key_times;  // "key_times": one time per pose (uam-mid), or none
  bool all_branches = false;      // "branches": "all" (uam-rest, uam-mid; solver/branches.hpp)
  double bound = 0.0;             // "bound" (with "branches"), else thresholds::kBranchBound
};

/// The case's poses as fixed-size vertices, for its dimension D (2 or 3).
template <int D>
std::vector<Vertices<D>> fixed_poses(const EvalCase& c) {
  return std::vector<Vertices<D>>(c.poses.begin(), c.poses.end());
}

/// The case of a line that is plainly valid: one JSON object whose id (if any) is an integer of
/// at most 18 digits or a string of printable ASCII without escapes; method and solver plain
/// strings naming a known method and solver; poses with the method's pose count, each of
/// D + 1 points of D numbers (D = 2 or 3, or 1 to kMaxGeneralDimension for matfun); times
/// a list of numbers; other fields ASCII JSON within a few levels of nesting; no key twice;
/// every number normal or zero in double (no overflow, no subnormal); no "key_times", "branches"
/// or "bound". Its numbers
/// are the doubles the JSON reader would give. Any other line gives nothing: the JSON reader then
/// answers it, with its messages.
std::optional<EvalCase> read_plain_case(std::string_view line);

/// The case of any line, read and checked as `uam eval` reads it (the JSON reader), or nothing,
/// with the message of its invalid-input answer in *error. *id is the line's id as JSON text
/// ("null" when it gives none), set even when the line is invalid.
std::optional<EvalCase> read_eval_case(const std::string& line, std::string* id,
                                       std::string* error);

}  // namespace uam
