// `uam crosscheck`'s order-n rows: jerk-rest (order 3 from rest through P0, P1) and order-3
// (through four poses at t = 0, 1/3, 2/3, 1) on each configuration, against the references that
// never evaluate F_n or its kernels: Boost.Odeint from the solver's M and initial derivatives,
// the Ceres fit from the polynomial through the poses (reference::fit_order_n), and the MPFR
// Newton refinement of the solver's answer (reference::high_precision_order_n).
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "solver/types.hpp"

namespace uam {

/// One (method, reference) row.
struct OrderNPair {
  std::string method, reference;
  double tolerance = 0.0;  // worst pose difference allowed, per unit of frames_condition
  std::int64_t cases = 0, both = 0, neither = 0;
  std::int64_t solver_only = 0;     // the reference has no answer where the solver has one
  std::int64_t reference_only = 0;  // a real motion (confirmed by the ODE) the solver did not find
  std::int64_t other_motion = 0;    // the fit met the poses with another M (another real motion)
  std::int64_t failures = 0;        // a pose difference above tolerance, or a false claim
  double worst = 0.0, seconds = 0.0;
  std::string worst_case;
  std::vector<std::string> listed;  // the first failing or unanswered cases
};

/// The six rows, in printing order: jerk-rest and order-3, each vs odeint, ceres and mpfr.
using OrderNPairs = std::array<OrderNPair, 6>;
OrderNPairs order_n_pairs();

/// Adds one configuration (its first, middle and last poses; order-3 takes the step from Pm to
/// P1 once more as the fourth) to the rows.
template <int D>
void crosscheck_order_n(const Vertices<D>& p0, const Vertices<D>& pm, const Vertices<D>& p1,
                        const std::string& label, bool high_precision, OrderNPairs* pairs);

/// Prints the rows as a table and returns them as JSON; *failures counts the failing cases.
nlohmann::json report_order_n(const OrderNPairs& pairs, bool high_precision, std::ostream& out,
                              std::int64_t* failures);

}  // namespace uam
