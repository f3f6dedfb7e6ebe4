// The one interface of every motion the experiments compare: the closed-form SAM and UAMs and
// the comparison motions (lerp, polar, alexa, bisam, polysam, polyuam). A motion is a world
// frame F(t) for t in [0, 1], made of smooth pieces between knots; each piece's formula may be
// evaluated a little beyond its interval, so that finite differences never straddle a knot.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "solver/motion.hpp"
#include "solver/order_n.hpp"
#include "solver/uam_spline.hpp"

namespace uam {

template <int D>
class AnyMotion {
 public:
  virtual ~AnyMotion() = default;

  /// The method's name, as `uam eval` and the drivers spell it.
  virtual std::string name() const = 0;
  /// Knot times 0 = k_0 < k_1 < ... < k_n = 1: the motion is smooth (C-infinity) inside each
  /// piece [k_i, k_i+1]; its derivatives may jump at the inner knots.
  virtual std::vector<double> knots() const { return {0.0, 1.0}; }
  /// The world frame from piece `piece`'s formula, also just outside its interval.
  virtual Hom<D> piece_pose(int piece, double t) const = 0;
  /// F(t), F'(t), F''(t) in closed form, where the motion has them (else finite differences).
  virtual std::optional<MotionState<D>> analytic_state(double) const { return std::nullopt; }

  /// The piece that holds t (the left one at an inner knot).
  int piece_of(double t) const {
    const std::vector<double> k = knots();
    const auto it = std::lower_bound(k.begin() + 1, k.end() - 1, t);
    return static_cast<int>(it - (k.begin() + 1));
  }
  /// The world frame F(t).
  Hom<D> pose(double t) const { return piece_pose(piece_of(t), t); }
};

/// A closed-form motion (sam, uam-rest, uam-mid) behind the common interface.
template <int D>
class NamedClosedForm final : public AnyMotion<D> {
 public:
  NamedClosedForm(std::string name, ClosedFormMotion<D> motion)
      : name_(std::move(name)), motion_(std::move(motion)) {}
  std::string name() const override { return name_; }
  Hom<D> piece_pose(int, double t) const override { return motion_.pose(t); }
  std::optional<MotionState<D>> analytic_state(double t) const override { return motion_.state(t); }
  const ClosedFormMotion<D>& motion() const { return motion_; }

 private:
  std::string name_;
  ClosedFormMotion<D> motion_;
};

/// A uam-spline (solver/uam_spline.hpp) at key times spanning [0, 1], its knots.
template <int D>
class NamedUamSpline final : public AnyMotion<D> {
 public:
  explicit NamedUamSpline(UamSpline<D> spline) : spline_(std::move(spline)) {}
  std::string name() const override { return "uam-spline"; }
  std::vector<double> knots() const override { return spline_.key_times(); }
  Hom<D> piece_pose(int piece, double t) const override { return spline_.piece_pose(piece, t); }
  std::optional<MotionState<D>> analytic_state(double t) const override { return spline_.state(t); }
  const UamSpline<D>& spline() const { return spline_; }

 private:
  UamSpline<D> spline_;
};

/// A motion with pose(s) and state(s) in its own normalised time s (a closed form at key times,
/// an order-n motion), read in the clock t = t0 + span s of its key times: velocities scale by
/// 1 / span, accelerations by 1 / span^2.
template <int D, class Motion>
class InKeyTimeClock final : public AnyMotion<D> {
 public:
  InKeyTimeClock(std::string name, Motion motion, double t0 = 0.0, double span = 1.0)
      : name_(std::move(name)), motion_(std::move(motion)), t0_(t0), span_(span) {}
  std::string name() const override { return name_; }
  std::vector<double> knots() const override { return {t0_, t0_ + span_}; }
  Hom<D> piece_pose(int, double t) const override { return motion_.pose((t - t0_) / span_); }
  std::optional<MotionState<D>> analytic_state(double t) const override {
    MotionState<D> s = motion_.state((t - t0_) / span_);
    s.velocity /= span_;
    s.acceleration /= span_ * span_;
    return s;
  }
  const Motion& motion() const { return motion_; }
  double span() const { return span_; }

 private:
  std::string name_;
  Motion motion_;
  double t0_, span_;
};

/// An order-n motion (solver/order_n.hpp) behind the common interface.
template <int D>
using NamedOrderN = InKeyTimeClock<D, OrderNMotion<D>>;

}  // namespace uam
