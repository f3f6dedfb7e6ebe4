// What the least-squares references (least_squares.cpp, least_squares_order_n.cpp) and the
// order-n high-precision reference share: a Jet's value, the frame of a pose formed without the
// solver, and the checks of an order-n problem's sizes.
#pragma once

#include <ceres/jet.h>
#include <ceres/solver.h>

#include <optional>
#include <string>

#include "solver/types.hpp"

namespace uam::reference {

inline double value_of(double x) { return x; }
template <typename T, int N>
double value_of(const ceres::Jet<T, N>& x) {
  return x.a;
}

/// The solver options of both fits: dense QR, tolerances far below double rounding (a fit stops
/// on its iteration cap or on a zero step, and is judged by its misfit), silent.
inline ceres::Solver::Options fit_options(int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-30;
  options.gradient_tolerance = 1e-30;
  options.parameter_tolerance = 1e-20;
  options.logging_type = ceres::SILENT;
  return options;
}

/// The frame [[p1 - p0, ..., p0], [0, 1]] of a pose.
template <int D>
Hom<D> frame_of(const Vertices<D>& p) {
  Hom<D> f = Hom<D>::Identity();
  for (int k = 0; k < D; ++k) f.template block<D, 1>(0, k) = p.col(k + 1) - p.col(0);
  f.template block<D, 1>(0, D) = p.col(0);
  return f;
}

/// An order-n problem through `poses` poses at `times` normalised times, with `free_given`
/// initial derivatives in its start: 2 to order + 1 poses, one time each from 0 to 1, and one
/// initial derivative per pose beyond two.
inline std::optional<Failure> check_order_n_sizes(int order, std::size_t poses,
                                                  const std::vector<double>& times,
                                                  std::size_t free_given) {
  const auto invalid = [](std::string m) { return Failure{Reason::kInvalidInput, std::move(m)}; };
  if (order < 1) return invalid("the order must be positive");
  if (poses < 2 || poses > static_cast<std::size_t>(order) + 1)
    return invalid("an order-n motion takes 2 to n + 1 poses");
  if (times.size() != poses || times.front() != 0.0 || times.back() != 1.0)
    return invalid("one normalised time per pose, from 0 to 1");
  if (free_given != poses - 2)
    return invalid("the start gives one initial derivative per pose beyond two");
  return std::nullopt;
}

}  // namespace uam::reference
