// The evaluators behind uam::SolvedMotion (include/uam/engine.hpp): one for every motion in 2D
// and 3D (any motion behind comparison/any_motion.hpp's interface, on fixed-size matrices) and
// one for the matrix-function path in any dimension (reference/matfun.hpp).
#pragma once

#include <memory>
#include <optional>
#include <uam/engine.hpp>
#include <vector>

#include "comparison/any_motion.hpp"
#include "reference/matfun.hpp"

namespace uam::detail {

class MotionModel {
 public:
  explicit MotionModel(Problem problem) : problem_(std::move(problem)) {}
  virtual ~MotionModel() = default;

  const Problem& problem() const { return problem_; }
  int dimension() const { return static_cast<int>(problem_.poses.front().rows()); }
  virtual bool unit_interval() const = 0;
  virtual std::vector<double> knots() const = 0;
  virtual Eigen::MatrixXd frame(double t) const = 0;
  virtual void vertices(double t, double* out) const = 0;
  virtual Failure undefined_at(double t) const = 0;
  virtual bool has_analytic_derivatives() const = 0;
  virtual std::optional<FrameState> state(double t) const = 0;
  /// SolvedMotion::uniform_frames; here frame(t_i) each.
  virtual void uniform_frames(int n, double t0, double t1, double* out) const;

  std::optional<Eigen::MatrixXd> k, v;  // local acceleration and initial velocity, if any
  std::optional<Eigen::MatrixXd> m;     // the order-n motions' A^-1 A^(n)

 private:
  Problem problem_;
};

/// A motion in 2D or 3D behind the experiments' interface.
template <int D>
class FixedModel final : public MotionModel {
 public:
  FixedModel(Problem problem, std::shared_ptr<const AnyMotion<D>> motion, bool unit_interval)
      : MotionModel(std::move(problem)),
        motion_(std::move(motion)),
        unit_(unit_interval),
        analytic_(motion_->analytic_state(0.0).has_value()) {}

  const AnyMotion<D>& motion() const { return *motion_; }

  bool unit_interval() const override { return unit_; }
  std::vector<double> knots() const override { return motion_->knots(); }
  Eigen::MatrixXd frame(double t) const override { return motion_->pose(t); }
  void vertices(double t, double* out) const override {
    Eigen::Map<Vertices<D>> target(out);
    target = vertices_of<D>(motion_->pose(t));
  }
  Failure undefined_at(double t) const override;
  bool has_analytic_derivatives() const override { return analytic_; }
  std::optional<FrameState> state(double t) const override;
  /// By solver/frames.hpp's recurrences where the motion is a closed form (in its own clock).
  void uniform_frames(int n, double t0, double t1, double* out) const override;

 private:
  std::shared_ptr<const AnyMotion<D>> motion_;
  bool unit_;
  bool analytic_;  // F' and F'' in closed form (the motion's own analytic_state)
};

/// A closed-form motion in normalised time s = (t - t0) / span (uam-mid at key times t0, t1,
/// t0 + span: solver/key_times.hpp), read in the key times' own clock.
template <int D>
using KeyTimedClosedForm = InKeyTimeClock<D, ClosedFormMotion<D>>;

/// The general path in any dimension (no analytic derivatives).
class MatfunModel final : public MotionModel {
 public:
  MatfunModel(Problem problem, reference::MatfunMotion motion);

  bool unit_interval() const override { return false; }
  std::vector<double> knots() const override { return {0.0, 1.0}; }
  Eigen::MatrixXd frame(double t) const override { return motion_.f0 * motion_.relative_pose(t); }
  void vertices(double t, double* out) const override;
  Failure undefined_at(double t) const override;
  bool has_analytic_derivatives() const override { return false; }
  std::optional<FrameState> state(double) const override { return std::nullopt; }

 private:
  reference::MatfunMotion motion_;
};

/// The message of a pose beyond double range at t (invalid-input).
Failure beyond_range_at(double t);

}  // namespace uam::detail
