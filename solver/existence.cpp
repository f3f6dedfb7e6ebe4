#include "solver/existence.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/thresholds.hpp"

namespace uam {

std::optional<Failure> branch_cut_failure(const Spectrum& linear, double cut_end,
                                          std::string_view matrix, std::string_view function) {
  // The size below which an eigenvalue's rounding is not resolved: 1 for arccosh, whose branch
  // point -1 sets it, and for a log of a spectrum of size 1 or more; for a log of a shrink it is
  // the spectral radius, since G1 = 1e-20 I is rounded at 1e-36, not at 1e-16 (while
  // diag(1e-20, 1) keeps the size 1: its small eigenvalue is within rounding of 0).
  double size = 1.0;
  if (cut_end == 0.0) {
    double radius = 0.0;
    for (int k = 0; k < linear.size; ++k) radius = std::max(radius, l1_size(linear.node[k]));
    size = std::min(1.0, radius);
  }
  for (int k = 0; k < linear.size; ++k) {
    const cplx z = linear.node[k];
    // Clearly off the cut, decided without a hypot: |w| >= (|re w| + |im w|) / sqrt 2 bounds
    // the distance to the cut from below and |z| <= |re z| + |im z| its scale from above.
    const double cut_bound =
        z.real() > cut_end ? l1_size(z - cut_end) * (1.0 / std::sqrt(2.0)) : std::abs(z.imag());
    if (cut_bound > thresholds::kCutRounding * std::max(size, l1_size(z))) continue;
    const double scale = std::max(size, std::abs(z));
    const double to_cut = z.real() > cut_end ? std::abs(z - cut_end) : std::abs(z.imag());
    const double to_end = std::abs(z - cut_end);
    if (to_cut > thresholds::kCutRounding * scale) continue;
    std::ostringstream msg;
    msg.precision(17);
    msg << "the linear part of " << matrix << " has the eigenvalue ";
    if (z.imag() == 0.0)
      msg << z.real();
    else
      msg << z.real() << (z.imag() > 0 ? " + " : " - ") << std::abs(z.imag()) << "i";
    if (cut_end != 0.0 && to_end <= thresholds::kCutRounding * scale)
      msg << (z == cplx(cut_end) ? " at" : ", within rounding of,") << " the branch point "
          << cut_end << " of " << function
          << " (a half turn): the motion depends on the side of approach";
    else
      msg << (z.imag() == 0.0 && z.real() <= cut_end ? " on" : ", within rounding of,")
          << " the branch cut (-inf, " << cut_end << "] of " << function;
    msg << ", so no real principal " << function << " exists";
    return Failure{Reason::kNoRealSolution, msg.str()};
  }
  return std::nullopt;
}

}  // namespace uam
