// The names of the public vocabulary (include/uam/uam.hpp): methods and failure reasons, as the
// command line and the `uam eval` contract spell them. Shared by the solver, the references and
// the drivers, so that a method or a reason has one spelling.
#include <optional>
#include <string_view>
#include <uam/uam.hpp>

namespace uam {

const char* method_name(Method m) {
  switch (m) {
    case Method::kSam:
      return "sam";
    case Method::kUamRest:
      return "uam-rest";
    case Method::kUamMid:
      return "uam-mid";
  }
  return "sam";
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
    if (name == method_name(m)) return m;
  }
  return std::nullopt;
}

int pose_count(Method m) { return m == Method::kUamMid ? 3 : 2; }

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::kNoRealSolution:
      return "no-real-solution";
    case Reason::kDegeneratePose:
      return "degenerate-pose";
    case Reason::kInvalidInput:
      return "invalid-input";
    case Reason::kIllConditioned:
      return "ill-conditioned";
    case Reason::kNotFound:
      return "not-found";
  }
  return "invalid-input";
}

}  // namespace uam
