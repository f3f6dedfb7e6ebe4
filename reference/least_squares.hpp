// Independent reference: a Ceres least-squares fit of the local acceleration K and initial
// velocity V to the poses, with automatic differentiation through a power-series evaluation of
// the motion (never the closed form):
//   A(t) = C(t) + V S(t),  C(t) = sum_k (t^2 K)^k / (2k)!,  S(t) = t sum_k (t^2 K)^k / (2k+1)!,
// summed on t / 2^j with |t^2 K / 4^j| <= 1 and doubled back with C(2t) = 2 C(t)^2 - I,
// S(2t) = 2 C(t) S(t) (cosh and sinh doubling). Residuals: A(1) - G1 (uam-rest, V held at 0),
// or A(1/2) - Gm and A(1) - G1 (uam-mid; A(tau) - Gm at other key times), top rows. The default
// start is the parabola through the poses; a caller may pass its own (e.g. the closed form's
// answer). A multistart mode collects the distinct solutions from random starts (docs/math.md:
// other branches exist), each confirmed by the ODE reference.
#pragma once

#include <vector>

#include "solver/types.hpp"

namespace uam::reference {

/// A fit is converged when the worst misfit to the poses is below this, in units of the
/// relative motion: the power series are exact to ~1e-16, so a true root leaves ~1e-15.
constexpr double kFitConverged = 1e-12;

/// A converged fit: its worst misfit is within kFitConverged.
template <int D>
struct Fit {
  Hom<D> k = Hom<D>::Zero(), v = Hom<D>::Zero();
  double misfit = 0.0;  // worst |A(t_i) - G_i| over the fitted poses
  int iterations = 0;
};

/// Fits uam-rest (poses P0, P1) or uam-mid (poses P0, Pm, P1). Starts from (*start_k, *start_v)
/// when given, else from the parabola through the poses: K = 4 (I - 2 Gm + G1),
/// V = 4 Gm - 3 I - G1 (uam-rest: K = 2 (G1 - I)). Fails with kIllConditioned when the fit does
/// not converge (the message gives the misfit, the iterations and Ceres's termination message:
/// a local fit missing a far solution is no evidence that none exists), and with kInvalidInput
/// for sam or a wrong pose count.
template <int D>
Result<Fit<D>> fit_motion(Method method, const std::vector<Vertices<D>>& poses,
                          const Hom<D>* start_k = nullptr, const Hom<D>* start_v = nullptr);

/// Fits the UAM through three poses at s = 0, tau, 1 (solver/key_times.hpp's problem), with the
/// residuals A(tau) - Ga and A(1) - Gb; starts from (*start_k, *start_v) when given, else from
/// the parabola I + V s + K s^2 / 2 through the poses at those times,
/// K = 2 (Ga - I - tau (Gb - I)) / (tau (tau - 1)), V = Gb - I - K / 2. Fails as fit_motion does,
/// and with kInvalidInput for a pose count other than 3 or tau outside (0, 1).
template <int D>
Result<Fit<D>> fit_at_key_time(const std::vector<Vertices<D>>& poses, double tau,
                               const Hom<D>* start_k = nullptr, const Hom<D>* start_v = nullptr);

/// A distinct solution found by multistart, with its check against the ODE reference.
template <int D>
struct Branch {
  Fit<D> fit;
  double ode_misfit = 0.0;  // worst |A_ode(t_i) - G_i|, A_ode integrated from K, V
  int found = 0;            // how many starts reached it
};

/// Runs `starts` fits from random starts (fixed seed; K's linear part of random size up to
/// (4 pi)^2 so that branches with extra turns are reachable) and returns the distinct converged
/// solutions, smallest |K| first.
template <int D>
std::vector<Branch<D>> multistart(Method method, const std::vector<Vertices<D>>& poses, int starts,
                                  unsigned seed);

/// A converged fit of an order-n motion A^(n) = A M: M and the free initial derivatives
/// D_k = A^(k)(0) (k = 1 .. poses - 2), in the first pose's frame.
template <int D>
struct OrderNFit {
  Hom<D> m = Hom<D>::Zero();
  std::vector<Hom<D>> initial;
  double misfit = 0.0;  // worst |A(s_i) - G_i| over the poses
  int iterations = 0;
};

/// Fits the order-n motion through `poses` at normalised `times` (one per pose, 0 first and 1
/// last; 2 to order + 1 poses, the D_k beyond the free ones held at 0), by Ceres with automatic
/// differentiation through the block-companion exponential (reference/least_squares_order_n.cpp;
/// never F_n or the solver's kernels). Starts from (*start_m, *start_initial) when given, else from
/// the polynomial through the poses: from rest M = n! (G1 - I); otherwise D_k = k! a_k and
/// M = n! a_p for the polynomial sum_k a_k s^k of degree p = poses - 1 through them. Fails with
/// kIllConditioned where the fit does not converge (no evidence that no motion exists), and with
/// kInvalidInput on wrong sizes.
template <int D>
Result<OrderNFit<D>> fit_order_n(int order, const std::vector<Vertices<D>>& poses,
                                 const std::vector<double>& times, const Hom<D>* start_m = nullptr,
                                 const std::vector<Hom<D>>* start_initial = nullptr);

}  // namespace uam::reference
