// Independent reference: the motion's ODE integrated numerically with Boost.Odeint, never
// calling the closed form. Given K and V from any source it reproduces A(t), so the closed
// form's K and V can be checked against the poses (A(1) = G1, A(1/2) = Gm) and its evaluation
// against the integrated path.
#pragma once

#include <vector>

#include "solver/types.hpp"

namespace uam::reference {

/// How the second-order ODE is written as a first-order system.
enum class OdeForm {
  /// A'' = A K on the whole homogeneous matrix: state (A, A'), right-multiplication by K.
  kMatrix,
  /// The thesis's form (eqs. 3.20-3.26): each row r of A obeys r'' = r K, i.e. the column
  /// z = (r^T, r'^T) obeys Z' = B Z with B = [[0, I], [K^T, 0]] (the thesis's M = K^T on the
  /// linear block), integrated row by row.
  kThesisRows,
};

struct OdeOptions {
  double relative_tolerance = 1e-13;
  double absolute_tolerance = 1e-13;
  OdeForm form = OdeForm::kMatrix;
};

/// A(t) for each requested time (any order, negative times integrated backwards from 0), from
/// A(0) = I, A'(0) = V, A'' = A K, by Runge-Kutta-Fehlberg 7(8) with step-size control.
template <int D>
std::vector<Hom<D>> integrate_motion(const Hom<D>& k, const Hom<D>& v,
                                     const std::vector<double>& times, const OdeOptions& options);

/// A(t) of the order-n motion (solver/order_n.hpp) for each requested time, from A(0) = I,
/// A^(k)(0) = initial[k - 1] for 0 < k < n (0 past the list: from rest), A^(n) = A M: the state
/// (A, A', .., A^(n-1)) integrated by the same stepper, never through F_n.
template <int D>
std::vector<Hom<D>> integrate_order_n(const Hom<D>& m, int n, const std::vector<double>& times,
                                      const OdeOptions& options,
                                      const std::vector<Hom<D>>& initial = {});

}  // namespace uam::reference
