// `uam eval`: the machine-readable contract (docs/eval.md), as a library. JSON Lines in, one
// JSON line out per input line:
//   in:  {"id": ..., "method": NAME, "poses": [P0, ...], "times": [t, ...],
//         ("key_times": [...], "solver": "closed-form" | "matfun", "branches": "all" | "default",
//          "bound": radians)}   (P: D+1 points of D numbers; other fields are ignored)
//   out: {"id": ..., "exists": true, "frames": [P(t) for each t]}      (17 significant digits)
//     or {"id": ..., "exists": true, "motions": [...], "complete", "searched"}  ("branches": "all")
//     or {"id": ..., "exists": false, "reason": REASON, "message": "..."}
// Every line is answered by the engine (include/uam/engine.hpp): a line is a Problem, its
// times, and whether every branch is asked for.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <uam/engine.hpp>
#include <vector>

namespace uam {

// Limits of one input line, each answered with invalid-input (docs/reliability.md "Limits"):
// far beyond any research use (a thousand poses, 10^5 sample times), and small enough that
// one line's answer stays within a few hundred MB whatever it asks for.
inline constexpr std::size_t kMaxLineBytes = std::size_t{8} << 20;  // 8 MiB of JSON
inline constexpr int kMaxNesting = 32;            // [ and { levels (a pose list needs 3)
inline constexpr std::size_t kMaxPoses = 1000;    // poses per line
inline constexpr std::size_t kMaxTimes = 100000;  // sample times per line

/// One line, read and checked: the problem, the times to answer, and the id.
struct EvalRequest {
  std::string id = "null";  // the id as the answer prints it (JSON text)
  Problem problem;
  std::vector<double> times;
  bool all_branches = false;  // "branches": "all" (solve_all)
};

/// The request of any line, read and checked as `uam eval` reads it, or nothing, with the
/// message of its invalid-input answer in *error. *id is the line's id as JSON text ("null"
/// when it gives none), set even when the line is invalid.
std::optional<EvalRequest> read_eval_request(const std::string& line, std::string* id,
                                             std::string* error);

struct EvalSummary {
  long lines = 0;             // input lines answered
  long invalid = 0;           // lines answered with reason invalid-input
  long exists = 0;            // lines answered with a motion
  bool write_failed = false;  // `out` failed (a full device, a closed pipe): reading stopped
  bool read_failed = false;   // `in` failed other than at its end (e.g. it is a folder)
};

/// Answers every line of `in` on `out`, in order, lines in parallel. A malformed line gets an
/// invalid-input answer and does not stop the others; a line longer than kMaxLineBytes is
/// answered without being held in memory. Stops at the first failed write.
EvalSummary run_eval(std::istream& in, std::ostream& out);

/// The answer to one input line (without the trailing newline); `invalid` is set when the line
/// was answered with reason invalid-input, `exists` when with a motion.
/// Lines in the documented form are read by a strict scanner, the others by nlohmann::json,
/// which words every error.
std::string eval_line(const std::string& line, bool* invalid, bool* exists);

/// The same answer through the JSON reader alone: what eval_line must equal byte for byte.
std::string eval_line_by_json_reader(const std::string& line, bool* invalid, bool* exists);

}  // namespace uam
