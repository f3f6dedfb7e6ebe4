// Fuzz target: one `uam eval` input line (JSON reader, validation, solver, printer).
// Invariants beyond "no crash, no sanitizer finding": the answer is one JSON object with a
// boolean "exists"; a motion's frames are all finite numbers; a non-existence has a known
// reason and a non-empty message.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <uam/eval.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string line(reinterpret_cast<const char*>(data), size);
  if (line.find('\n') != std::string::npos) return 0;  // one line at a time, as run_eval reads
  bool invalid = false, exists = false;
  const std::string out = uam::eval_line(line, &invalid, &exists);
  const nlohmann::json answer = nlohmann::json::parse(out);  // throws (and aborts) if malformed
  if (!answer.is_object() || !answer.contains("exists") || !answer["exists"].is_boolean())
    __builtin_trap();
  if (answer["exists"].get<bool>() != exists) __builtin_trap();
  if (exists) {
    for (const auto& frame : answer["frames"])
      for (const auto& point : frame)
        for (const auto& x : point)
          if (!x.is_number() || !std::isfinite(x.get<double>())) __builtin_trap();
  } else {
    const std::string reason = answer["reason"].get<std::string>();
    if (reason != "no-real-solution" && reason != "degenerate-pose" && reason != "invalid-input" &&
        reason != "ill-conditioned")
      __builtin_trap();
    if (answer["message"].get<std::string>().empty()) __builtin_trap();
    if (invalid != (reason == "invalid-input")) __builtin_trap();
  }
  return 0;
}
