// The fast reader of `uam eval` lines: the plain-line scanner, for lines in the form the
// contract documents. The general JSON reader of eval.cpp answers every other line and words
// every error; both give the same EvalRequest (include/uam/eval.hpp).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <uam/eval.hpp>

namespace uam {

/// The case of a line that is plainly valid: one JSON object whose id (if any) is an integer of
/// at most 18 digits or a string of printable ASCII without escapes; method and solver plain
/// strings naming a known method and solver; poses with the method's pose count, each of
/// D + 1 points of D numbers (D = 2 or 3, or 1 to kMaxMatfunDimension for matfun); times
/// a list of numbers; other fields ASCII JSON within a few levels of nesting; no key twice;
/// every number normal or zero in double (no overflow, no subnormal); no "key_times", "branches"
/// or "bound". Its numbers
/// are the doubles the JSON reader would give. Any other line gives nothing: the JSON reader then
/// answers it, with its messages.
std::optional<EvalRequest> read_plain_case(std::string_view line);

}  // namespace uam
