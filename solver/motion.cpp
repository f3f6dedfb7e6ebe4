// ClosedFormMotion's evaluation (motion.hpp), compiled once for D = 2 and 3.
#include "solver/motion.hpp"

#include <utility>

#include "solver/kernels.hpp"

namespace uam {

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::steady(const Hom<D>& world_from_local0,
                                                const Hom<D>& log_motion, EvaluationPath path) {
  ClosedFormMotion m(world_from_local0, log_motion * log_motion, log_motion, true);
  m.use_divided_differences(log_motion, path);
  return m;
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::accelerated(const Hom<D>& world_from_local0,
                                                     const Hom<D>& k, const Hom<D>& v,
                                                     EvaluationPath path) {
  ClosedFormMotion m(world_from_local0, k, v, false);
  m.use_divided_differences(k, path);
  return m;
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::accelerated_through_midpoint(
    const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v, const Hom<D>& gm,
    const Hom<D>& g1, EvaluationPath path) {
  ClosedFormMotion m(world_from_local0, k, v, false);
  m.set_midpoint(gm, g1);
  m.use_divided_differences(k, path);
  return m;
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::steady_on(const Hom<D>& world_from_local0,
                                                   const EigenBasis<D>& basis, const CVec& y) {
  return on_basis(world_from_local0, basis, y, true);
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::from_rest_on(const Hom<D>& world_from_local0,
                                                      const EigenBasis<D>& basis, const CVec& y,
                                                      const std::array<cplx, D>& root) {
  ClosedFormMotion m = on_basis(world_from_local0, basis, y, false);
  m.set_roots(root);
  return m;
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::through_midpoint_on(const Hom<D>& world_from_local0,
                                                             const EigenBasis<D>& basis,
                                                             const CVec& y,
                                                             const std::array<cplx, D>& root,
                                                             const Hom<D>& gm, const Hom<D>& g1) {
  ClosedFormMotion m = from_rest_on(world_from_local0, basis, y, root);
  m.set_midpoint(gm, g1);
  m.gm_sum_.emplace(basis, y, gm);
  m.g1_sum_.emplace(basis, y, g1);
  m.v_ = with_last_row<D>(m.midpoint_form(0.0, true), 0.0);
  return m;
}

template <int D>
void ClosedFormMotion<D>::reframe(const Hom<D>& f0, const Hom<D>& r) {
  Reframe f{f0, r, r.inverse(), {}, {}};
  f.k = f.r_inv * k_ * r;
  f.v = f.r_inv * v_ * r;
  reframe_ = std::move(f);
}

template <int D>
MotionState<D> ClosedFormMotion<D>::relative_state(double t) const {
  MotionState<D> s = own_state(t);
  if (reframe_) {
    s.pose = to_local(s.pose);
    s.velocity = to_local(s.velocity);
    s.acceleration = to_local(s.acceleration);
  }
  return s;
}

template <int D>
Hom<D> ClosedFormMotion<D>::relative_pose(double t) const {
  return reframe_ ? to_local(own_pose(t)) : own_pose(t);
}

template <int D>
Hom<D> ClosedFormMotion<D>::cosh_part(double t) const {
  return reframe_ ? to_local(own_cosh_part(t)) : own_cosh_part(t);
}

template <int D>
Hom<D> ClosedFormMotion<D>::sinhc_part(double t) const {
  return reframe_ ? to_local(own_sinhc_part(t)) : own_sinhc_part(t);
}

template <int D>
void ClosedFormMotion<D>::evaluate_late_times_from(ClosedFormMotion end, double after) {
  end_ = std::make_shared<const ClosedFormMotion>(std::move(end));
  end_after_ = after;
}

template <int D>
void ClosedFormMotion<D>::evaluate_middle_times_from(ClosedFormMotion middle, double lo,
                                                     double hi) {
  middle_ = std::make_shared<const ClosedFormMotion>(std::move(middle));
  middle_lo_ = lo;
  middle_hi_ = hi;
}

template <int D>
std::optional<Hom<D>> ClosedFormMotion<D>::pose_from(Base base, double t) const {
  const Hom<D> right = reframe_ ? reframe_->r : Hom<D>::Identity();
  switch (base) {
    case Base::kFirst:
      return pencil_ ? pencil_->pose(t) : to_world(own_pose(t));
    case Base::kMiddle:
      if (!middle_) return std::nullopt;
      return Hom<D>(middle_->pose(t - 0.5) * right);
    case Base::kLast:
      if (!end_) return std::nullopt;
      return Hom<D>(end_->pose(1.0 - t) * right);
  }
  return std::nullopt;
}

template <int D>
std::optional<MotionState<D>> ClosedFormMotion<D>::nearer_state(double t) const {
  MotionState<D> s;
  if (middle_ && t > middle_lo_ && t <= middle_hi_) {
    s = middle_->state(t - 0.5);
  } else if (end_ && t > end_after_) {
    // F(t) = F1 B(1 - t): d/dt = -d/du, d^2/dt^2 = d^2/du^2.
    s = end_->state(1.0 - t);
    s.velocity = -s.velocity;
  } else {
    return std::nullopt;
  }
  // A reframed motion's ends were solved from Fk R^-1 (checked_solve in solve.cpp), whose world
  // frames are F(t) R^-1.
  if (reframe_) {
    s.pose = s.pose * reframe_->r;
    s.velocity = s.velocity * reframe_->r;
    s.acceleration = s.acceleration * reframe_->r;
  }
  return s;
}

template <int D>
MotionState<D> ClosedFormMotion<D>::state(double t) const {
  if (pencil_) return pencil_->state(t);
  if (auto nearer = nearer_state(t)) return *nearer;
  MotionState<D> s = own_state(t);
  s.pose = to_world(s.pose);
  s.velocity = to_world(s.velocity);
  s.acceleration = to_world(s.acceleration);
  return s;
}

template <int D>
Hom<D> ClosedFormMotion<D>::pose(double t) const {
  if (pencil_) return pencil_->pose(t);
  const ClosedFormMotion* nearer = nullptr;
  double at = t;
  if (middle_ && t > middle_lo_ && t <= middle_hi_)
    nearer = middle_.get(), at = t - 0.5;
  else if (end_ && t > end_after_)
    nearer = end_.get(), at = 1.0 - t;
  if (!nearer) return to_world(own_pose(t));
  return reframe_ ? Hom<D>(nearer->pose(at) * reframe_->r) : nearer->pose(at);
}

template <int D>
Hom<D> ClosedFormMotion<D>::to_local(const Hom<D>& own) const {
  return reframe_->r_inv * own * reframe_->r;
}

template <int D>
Hom<D> ClosedFormMotion<D>::to_world(const Hom<D>& own) const {
  return reframe_ ? Hom<D>(f0_ * own * reframe_->r) : Hom<D>(f0_ * own);
}

template <int D>
MotionState<D> ClosedFormMotion<D>::own_state(double t) const {
  MotionState<D> s;
  if (steady_) {
    s.pose = own_pose(t);
    s.velocity = s.pose * v_;
    s.acceleration = s.velocity * v_;
    return s;
  }
  if (sum_) {
    s.pose = basis_pose(t);
    s.velocity = basis_velocity(t);
  } else if (midpoint_) {
    // First half: Gm R(t) - R(t - 1/2); second half: G1 R(t - 1/2) - Gm R(t - 1).
    const bool first = t <= 0.5;
    const Hom<D>& a = first ? gm_ : g1_;
    const double t0 = first ? t : t - 0.5, t1 = t0 - 0.5;
    const auto [r0, r1, dr0, dr1] =
        (*generator_)(SinhRatioKernel(t0, 0.5, false), SinhRatioKernel(t1, 0.5, false),
                      SinhRatioKernel(t0, 0.5, true), SinhRatioKernel(t1, 0.5, true));
    s.pose = a * r0 - (first ? r1 : Hom<D>(gm_ * r1));
    s.velocity = a * dr0 - (first ? dr1 : Hom<D>(gm_ * dr1));
  } else {
    const Hom<D> c = (*generator_)(CoshSqrtKernel(t));
    const Hom<D> sh = (*generator_)(SinhcSqrtKernel(t));
    s.pose = c + v_ * sh;
    s.velocity = k_ * sh + v_ * c;
  }
  s.acceleration = s.pose * k_;
  return s;
}

template <int D>
Hom<D> ClosedFormMotion<D>::own_pose(double t) const {
  if (sum_) return basis_pose(t);
  if (!steady_ && midpoint_) {
    // First half: Gm R(t) - R(t - 1/2); second half: G1 R(t - 1/2) - Gm R(t - 1).
    const bool first = t <= 0.5;
    const double t0 = first ? t : t - 0.5, t1 = first ? t - 0.5 : t - 1.0;
    const auto [r0, r1] =
        (*generator_)(SinhRatioKernel(t0, 0.5, false), SinhRatioKernel(t1, 0.5, false));
    return first ? Hom<D>(gm_ * r0 - r1) : Hom<D>(g1_ * r0 - gm_ * r1);
  }
  if (!steady_) {
    const Hom<D> c = (*generator_)(CoshSqrtKernel(t));
    if (v_.isZero()) return c;  // from rest: A = C(t)
    return c + v_ * (*generator_)(SinhcSqrtKernel(t));
  }
  return (*generator_)(ExpKernel(t));
}

template <int D>
Hom<D> ClosedFormMotion<D>::own_cosh_part(double t) const {
  if (!sum_) return (*generator_)(CoshSqrtKernel(t));
  // I + (C - I) with C - 1 = w^2 (C - 1) / w^2: the three-term recurrence of uniform_frames
  // (frames.hpp) amplifies the error of C(h) - I = O(h^2), which this form keeps relative.
  return Hom<D>(lifted(
                    [&](int i) {
                      const hyperbolic::Lifted c = hyperbolic::cosh_lifted(root_[i], t);
                      return hyperbolic::Lifted{root_[i] * root_[i] * c.over_node, c.over_node};
                    },
                    0.0) +
                Hom<D>::Identity());
}

template <int D>
Hom<D> ClosedFormMotion<D>::own_sinhc_part(double t) const {
  if (!sum_) return (*generator_)(SinhcSqrtKernel(t));
  return lifted([&](int i) { return hyperbolic::sinhc_lifted(root_[i], t); }, t);
}

template <int D>
ClosedFormMotion<D> ClosedFormMotion<D>::on_basis(const Hom<D>& f0, const EigenBasis<D>& b,
                                                  const CVec& y, bool steady) {
  const SpectralSum<D> sum(b, y);
  std::array<hyperbolic::Lifted, D> f;
  for (int i = 0; i < D; ++i) f[i] = {b.value[i], 1.0};
  const Hom<D> x = sum(f, 0.0);
  ClosedFormMotion m(f0, steady ? Hom<D>(x * x) : x, steady ? x : Hom<D>::Zero(), steady);
  m.sum_ = sum;
  m.value_ = b.value;
  return m;
}

template <int D>
void ClosedFormMotion<D>::set_roots(const std::array<cplx, D>& root) {
  root_ = root;
  for (int j = 0; j < sum_->size(); ++j)
    ratio_root_[sum_->eigenvalue(j)] = hyperbolic::ratio_root(root[sum_->eigenvalue(j)]);
}

template <int D>
void ClosedFormMotion<D>::set_midpoint(const Hom<D>& gm, const Hom<D>& g1) {
  midpoint_ = true;
  gm_ = gm;
  g1_ = g1;
}

template <int D>
void ClosedFormMotion<D>::use_divided_differences(const Hom<D>& generator, EvaluationPath path) {
  generator_.emplace(generator, homogeneous_spectrum<D>(generator));
  if (path == EvaluationPath::kDividedDifferencesOnly ||
      !(frame_condition<D>(f0_) <= thresholds::kMaxFastFrameCondition))
    return;
  const auto b = eigen_basis<D>(generator.template topLeftCorner<D, D>(), generator_->spectrum());
  if (!b) return;
  const CVec y = b->q_inv * generator.template topRightCorner<D, 1>().template cast<cplx>();
  sum_ = SpectralSum<D>(*b, y);
  if (midpoint_) {  // set_midpoint came first: the midpoint forms' own sums
    gm_sum_.emplace(*b, y, gm_);
    g1_sum_.emplace(*b, y, g1_);
  }
  value_ = b->value;
  std::array<cplx, D> root;
  for (int i = 0; i < D; ++i) root[i] = std::sqrt(b->value[i]);
  set_roots(root);
}

template <int D>
template <class F>
std::array<hyperbolic::Lifted, D> ClosedFormMotion<D>::lifted_values(F f) const {
  std::array<hyperbolic::Lifted, D> v;
  for (int j = 0; j < sum_->size(); ++j) v[sum_->eigenvalue(j)] = f(sum_->eigenvalue(j));
  return v;
}

template <int D>
template <class F>
Hom<D> ClosedFormMotion<D>::lifted(F f, double corner) const {
  return (*sum_)(lifted_values(f), corner);
}

template <int D>
std::array<hyperbolic::Lifted, D> ClosedFormMotion<D>::ratio_values(double a) const {
  return lifted_values([&](int i) { return hyperbolic::ratio_lifted(a, ratio_root_[i]); });
}

template <int D>
std::array<hyperbolic::Lifted, D> ClosedFormMotion<D>::ratio_derivative_values(double a) const {
  return lifted_values(
      [&](int i) { return hyperbolic::ratio_derivative_lifted(a, ratio_root_[i]); });
}

template <int D>
Hom<D> ClosedFormMotion<D>::midpoint_form(double t, bool derivative) const {
  const bool first = t <= 0.5;
  const double a0 = first ? t : t - 0.5, a1 = a0 - 0.5;
  const SpectralSum<D>& s0 = first ? *gm_sum_ : *g1_sum_;
  const SpectralSum<D>& s1 = first ? *sum_ : *gm_sum_;
  typename SpectralSum<D>::Parts p;
  if (derivative) {
    s0.add_to(&p, ratio_derivative_values(a0), 2.0);
    s1.add_to(&p, ratio_derivative_values(a1), 2.0, -1.0);
  } else {
    s0.add_to(&p, ratio_values(a0), 2.0 * a0);
    s1.add_to(&p, ratio_values(a1), 2.0 * a1, -1.0);
  }
  return p.hom();
}

template <int D>
Hom<D> ClosedFormMotion<D>::basis_pose(double t) const {
  Hom<D> a;
  if (steady_) {
    a = lifted([&](int i) { return hyperbolic::exp_lifted(value_[i], t); }, 1.0);
  } else if (midpoint_) {
    a = midpoint_form(t, false);
  } else {
    a = lifted([&](int i) { return hyperbolic::cosh_lifted(root_[i], t); }, 1.0);
    if (!v_.isZero())
      a += v_ * lifted([&](int i) { return hyperbolic::sinhc_lifted(root_[i], t); }, t);
  }
  return with_last_row<D>(a, 1.0);
}

template <int D>
Hom<D> ClosedFormMotion<D>::basis_velocity(double t) const {
  Hom<D> v;
  if (midpoint_) {
    v = midpoint_form(t, true);
  } else {
    v = lifted([&](int i) { return hyperbolic::k_sinhc_lifted(root_[i], t); }, 0.0);
    if (!v_.isZero()) v += v_ * own_cosh_part(t);
  }
  return with_last_row<D>(v, 0.0);
}

template class ClosedFormMotion<2>;
template class ClosedFormMotion<3>;

}  // namespace uam
