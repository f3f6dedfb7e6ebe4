#include "solver/existence.hpp"

#include <sstream>

namespace uam {

const char* reason_name(Reason r) {
  switch (r) {
    case Reason::kNoRealSolution:
      return "no-real-solution";
    case Reason::kDegeneratePose:
      return "degenerate-pose";
    case Reason::kInvalidInput:
      return "invalid-input";
  }
  return "invalid-input";
}

std::optional<Failure> branch_cut_failure(const Spectrum& linear, double cut_end,
                                          const std::string& matrix, const std::string& function) {
  for (int k = 0; k < linear.size; ++k) {
    const cplx z = linear.node[k];
    if (z.imag() != 0.0 || z.real() > cut_end) continue;
    std::ostringstream msg;
    msg.precision(17);
    msg << "the linear part of " << matrix << " has the real eigenvalue " << z.real();
    if (z.real() == cut_end && cut_end != 0.0)
      msg << " at the branch point " << cut_end << " of " << function
          << " (a half turn): the motion depends on the side of approach";
    else
      msg << " on the branch cut (-inf, " << cut_end << "] of " << function;
    msg << ", so no real principal " << function << " exists";
    return Failure{Reason::kNoRealSolution, msg.str()};
  }
  return std::nullopt;
}

}  // namespace uam
