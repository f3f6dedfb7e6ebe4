// uam-spline (docs/math.md, "UAM splines"): N >= 2 poses P_0 .. P_N-1 met at increasing key times
// t_0 < ... < t_N-1 by N - 1 UAM pieces, F(t) = F_i A_i((t - t_i) / h_i) on [t_i, t_i+1],
// h_i = t_i+1 - t_i, each with its own constant local acceleration K_i = F^-1 F'' (real time),
// joined with continuous velocity. Each piece's velocity is eliminated by its two poses; the
// (N - 2) joins then leave one K's worth of freedom, spent on the smallest acceleration jumps:
//   minimise  sum_j |K_j+1 - K_j|^2   subject to   F^-1 F' continuous at t_1 .. t_N-2,
// solved by Gauss-Newton sequential quadratic programming on the K_i. Poses sampled from one UAM
// give back that UAM (its K is a feasible point with no jumps); three poses give the UAM at key
// times (key_times.hpp) wherever it is reached; two poses give the SAM, the steady one.
#pragma once

#include <vector>

#include "solver/motion.hpp"

namespace uam {

template <int D>
class UamSpline {
 public:
  UamSpline(std::vector<double> key_times, std::vector<ClosedFormMotion<D>> pieces, int iterations)
      : key_times_(std::move(key_times)), pieces_(std::move(pieces)), iterations_(iterations) {}

  const std::vector<double>& key_times() const { return key_times_; }
  int piece_count() const { return static_cast<int>(pieces_.size()); }
  /// Piece i on its normalised time s = (t - t_i) / h_i in [0, 1].
  const ClosedFormMotion<D>& piece(int i) const { return pieces_[static_cast<std::size_t>(i)]; }
  /// The piece that holds t: the left one at an inner key time; the first before t_0 and the
  /// last after t_N-1 (each piece is a UAM for all t, so the spline extends past its ends).
  int piece_of(double t) const {
    int i = 0;
    while (i + 1 < piece_count() && t > key_times_[static_cast<std::size_t>(i) + 1]) ++i;
    return i;
  }
  /// Piece i's formula at t, also outside its interval.
  MotionState<D> piece_state(int i, double t) const {
    const double t0 = key_times_[static_cast<std::size_t>(i)];
    const double h = key_times_[static_cast<std::size_t>(i) + 1] - t0;
    MotionState<D> s = piece(i).state((t - t0) / h);
    s.velocity /= h;
    s.acceleration /= h * h;
    return s;
  }
  Hom<D> piece_pose(int i, double t) const {
    const double t0 = key_times_[static_cast<std::size_t>(i)];
    return piece(i).pose((t - t0) / (key_times_[static_cast<std::size_t>(i) + 1] - t0));
  }
  /// World frame F(t) and its derivatives in real time.
  MotionState<D> state(double t) const { return piece_state(piece_of(t), t); }
  Hom<D> pose(double t) const { return piece_pose(piece_of(t), t); }
  Vertices<D> vertices(double t) const { return vertices_of<D>(pose(t)); }
  /// K_i = F^-1 F'' on piece i, in real time.
  Hom<D> local_acceleration(int i) const {
    const double h =
        key_times_[static_cast<std::size_t>(i) + 1] - key_times_[static_cast<std::size_t>(i)];
    return piece(i).local_acceleration() / (h * h);
  }
  /// The largest entry of the acceleration jumps K_j+1 - K_j (0 for a single piece).
  double largest_acceleration_jump() const {
    double worst = 0.0;
    for (int j = 0; j + 1 < piece_count(); ++j)
      worst = std::max(worst,
                       (local_acceleration(j + 1) - local_acceleration(j)).cwiseAbs().maxCoeff());
    return worst;
  }
  /// Gauss-Newton steps the solve took (0 when its start was already the answer).
  int iterations() const { return iterations_; }

 private:
  std::vector<double> key_times_;
  std::vector<ClosedFormMotion<D>> pieces_;
  int iterations_;
};

/// The uam-spline through `poses` at `key_times` (one per pose, increasing; empty: uniform over
/// [0, 1]). Fails with kInvalidInput for fewer than 2 poses or bad key times, with a pose's
/// reason for a degenerate one, kNoRealSolution when two poses have no SAM (N = 2: a proof),
/// kNotFound when the Gauss-Newton iteration finds no real C1 spline from its starts (which
/// proves nothing), and kIllConditioned when the
/// spline found misses its poses beyond their conditioning.
template <int D>
Result<UamSpline<D>> solve_uam_spline(const std::vector<Vertices<D>>& poses,
                                      std::vector<double> key_times = {});

}  // namespace uam
