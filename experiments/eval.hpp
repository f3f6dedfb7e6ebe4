// `uam eval`: the machine-readable contract. JSON Lines in, one JSON line out per input line:
//   in:  {"id": ..., "method": "sam" | "uam-rest" | "uam-mid", "poses": [P0, (Pm,) P1],
//         "times": [t, ...]}   (P: D+1 points of D numbers, D = 2 or 3; extra fields ignored)
//   out: {"id": ..., "exists": true, "frames": [P(t) for each t]}      (17 significant digits)
//     or {"id": ..., "exists": false, "reason": "no-real-solution" | "degenerate-pose" |
//         "invalid-input", "message": "..."}
#pragma once

#include <iosfwd>
#include <string>

namespace uam {

struct EvalSummary {
  long lines = 0;    // input lines answered
  long invalid = 0;  // lines answered with reason invalid-input
  long exists = 0;   // lines answered with a motion
};

/// Answers every line of `in` on `out`, in order. A malformed line gets an invalid-input answer
/// and does not stop the others.
EvalSummary run_eval(std::istream& in, std::ostream& out);

/// The answer to one input line (without the trailing newline); `invalid` is set when the line
/// was answered with reason invalid-input.
std::string eval_line(const std::string& line, bool* invalid, bool* exists);

}  // namespace uam
