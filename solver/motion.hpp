// An affine motion A(t) relative to the first pose, with A(0) = I and A'' = A K (docs/math.md):
//   UAM: A(t) = C(t) + V S(t), C(t) = cosh(t sqrt K), S(t) = sinh(t sqrt K) / sqrt K,
//        A'(t) = K S(t) + V C(t), A''(t) = A(t) K;
//   UAM through Gm at t = 1/2 and G1 at t = 1, in two equivalent forms
//        A(t) = Gm R(t) - R(t - 1/2)            for t <= 1/2,
//        A(t) = G1 R(t - 1/2) - Gm R(t - 1)     for t > 1/2,
//        R(a) = sinh(a sqrt K) / sinh(sqrt K / 2) = U_2a-1(c), from docs/math.md's
//        T_2t(c) + (Gm - c) U_2t-1(c) with T_nu - x U_nu-1 = -U_nu-2, U_nu-1 = 2 x U_nu-2 -
//        U_nu-3 and Gm c = (I + G1) / 2. Where |c| is large (a nearly flat intermediate pose)
//        C + V S cancels from |c|^2 (from e^|sqrt K| in general); these forms only from
//        |R| <= 1, and need no inverse of S(1/2);
//   SAM: A(t) = exp(t L), A' = A L, A'' = A L^2 (so K = L^2, V = L).
// Two evaluation paths: on a well-conditioned eigenbasis of the generator's linear block (L or
// K; the same as that of G1 or c), one scalar function and its divided difference with the
// corner per eigenvalue (pair) (eigen_basis.hpp, hyperbolic.hpp); elsewhere divided differences
// of entire kernels of the generator (matrix_function.hpp), so no square root of K is formed. World
// frames are F(t) = F0 A(t), with F0 the frame of the first pose.
#pragma once

#include <optional>

#include "solver/eigen_basis.hpp"
#include "solver/hyperbolic.hpp"
#include "solver/kernels.hpp"
#include "solver/matrix_function.hpp"
#include "solver/pencil_motion.hpp"
#include "solver/pose.hpp"
#include "solver/types.hpp"

namespace uam {

/// How a motion built from its generator is evaluated: on the generator's eigenbasis where that
/// and the first pose are well conditioned (else divided differences), or by divided
/// differences alone.
enum class EvaluationPath { kEigenbasisWhereConditioned, kDividedDifferencesOnly };

template <int D>
class ClosedFormMotion {
 public:
  using CVec = typename EigenBasis<D>::CVec;

  /// The steady motion A(t) = exp(t L) from the frame F0 (L: homogeneous, corner 0).
  /// `path`: whether the eigenvector path may be used (not when the poses are poorly
  /// conditioned, thresholds::kMaxFastFrameCondition).
  static ClosedFormMotion steady(
      const Hom<D>& world_from_local0, const Hom<D>& log_motion,
      EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned) {
    ClosedFormMotion m(world_from_local0, log_motion * log_motion, log_motion, true);
    m.use_divided_differences(log_motion, path);
    return m;
  }
  /// The uniformly accelerated motion with A(0) = I, A'(0) = V, A'' = A K from the frame F0.
  static ClosedFormMotion accelerated(
      const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v,
      EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned) {
    ClosedFormMotion m(world_from_local0, k, v, false);
    m.use_divided_differences(k, path);
    return m;
  }
  /// The same motion when it passes through Gm at t = 1/2 and G1 at t = 1 (evaluated in the
  /// cancellation-free midpoint forms above).
  static ClosedFormMotion accelerated_through_midpoint(
      const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v, const Hom<D>& gm,
      const Hom<D>& g1, EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned) {
    ClosedFormMotion m(world_from_local0, k, v, false);
    m.set_midpoint(gm, g1);
    m.use_divided_differences(k, path);
    return m;
  }

  /// The SAM on an eigenbasis of L's linear block (basis.value: its eigenvalues log lambda_i;
  /// y = Q^-1 times L's translation column).
  static ClosedFormMotion steady_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                                    const CVec& y) {
    return on_basis(world_from_local0, basis, y, true);
  }
  /// The UAM from rest on an eigenbasis of K's linear block (basis.value: its eigenvalues k_i,
  /// `root`: a square root w_i of each; y = Q^-1 times K's translation column), V = 0.
  static ClosedFormMotion from_rest_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                                       const CVec& y, const std::array<cplx, D>& root) {
    ClosedFormMotion m = on_basis(world_from_local0, basis, y, false);
    m.set_roots(root);
    return m;
  }
  /// The UAM through Gm at t = 1/2 and G1 at t = 1 on an eigenbasis of K's linear block, with
  /// V = A'(0) = Gm R'(0) - R'(-1/2) (no inverse of S(1/2)).
  static ClosedFormMotion through_midpoint_on(const Hom<D>& world_from_local0,
                                              const EigenBasis<D>& basis, const CVec& y,
                                              const std::array<cplx, D>& root, const Hom<D>& gm,
                                              const Hom<D>& g1) {
    ClosedFormMotion m = from_rest_on(world_from_local0, basis, y, root);
    m.set_midpoint(gm, g1);
    m.gm_sum_.emplace(basis, y, gm);
    m.g1_sum_.emplace(basis, y, g1);
    m.v_ = with_last_row<D>(m.midpoint_form(0.0, true), 0.0);
    return m;
  }

  bool is_steady() const { return steady_; }
  /// Whether evaluation uses the eigenbasis (else divided differences or the pencil).
  bool uses_eigenbasis() const { return sum_.has_value() && !pencil_; }
  /// Whether the motion was solved in the rigid frame of the first pose (reframe()).
  bool is_reframed() const { return reframe_.has_value(); }
  /// Frame of the first pose, F0.
  const Hom<D>& world_from_local0() const { return reframe_ ? reframe_->f0 : f0_; }
  /// The constant local acceleration K = A^-1 A'' (L^2 for a SAM).
  const Hom<D>& local_acceleration() const { return reframe_ ? reframe_->k : k_; }
  /// The initial local velocity V = A'(0) (L for a SAM).
  const Hom<D>& initial_velocity() const { return reframe_ ? reframe_->v : v_; }
  /// L = A^-1 A' of a SAM (meaningful only when is_steady()).
  const Hom<D>& local_velocity() const { return initial_velocity(); }

  /// Declares that this motion was solved from the frames X, Fk R^-1 instead of F0, Fk, where
  /// F0 = X R: its own relative motions A_X(t) are those in the frame X, and the motion relative
  /// to the first pose is A(t) = R^-1 A_X(t) R (docs/math.md, "Solving in the rigid frame").
  /// World frames are F0 A(t) = X A_X(t) R.
  void reframe(const Hom<D>& f0, const Hom<D>& r) {
    Reframe f{f0, r, r.inverse(), {}, {}};
    f.k = f.r_inv * k_ * r;
    f.v = f.r_inv * v_ * r;
    reframe_ = std::move(f);
  }

  /// A(t), A'(t), A''(t) relative to the first pose. Cost: one scalar function per eigenvalue
  /// on the eigenbasis, else the divided differences of two entire kernels (one for a SAM) at
  /// the D+1 eigenvalues of K (or L) and a few products.
  MotionState<D> relative_state(double t) const {
    MotionState<D> s = own_state(t);
    if (reframe_) {
      s.pose = to_local(s.pose);
      s.velocity = to_local(s.velocity);
      s.acceleration = to_local(s.acceleration);
    }
    return s;
  }
  Hom<D> relative_pose(double t) const { return reframe_ ? to_local(own_pose(t)) : own_pose(t); }

  /// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K of a UAM (not of a SAM): the
  /// blocks of exp(t [[0, K], [I, 0]]) that advance its state, (A, A')(s + t) =
  /// (A C(t) + A' S(t), A K S(t) + A' C(t)).
  Hom<D> cosh_part(double t) const {
    return reframe_ ? to_local(own_cosh_part(t)) : own_cosh_part(t);
  }
  Hom<D> sinhc_part(double t) const {
    return reframe_ ? to_local(own_sinhc_part(t)) : own_sinhc_part(t);
  }

  /// World frame F(t) = F0 A(t) and its derivatives.
  MotionState<D> state(double t) const {
    if (pencil_) return pencil_->state(t);
    MotionState<D> s = own_state(t);
    s.pose = to_world(s.pose);
    s.velocity = to_world(s.velocity);
    s.acceleration = to_world(s.acceleration);
    return s;
  }
  Hom<D> pose(double t) const { return pencil_ ? pencil_->pose(t) : to_world(own_pose(t)); }

  /// World frames from the pencil (F1, F0) for a nearly flat first pose (pencil_motion.hpp):
  /// pose() and state() then use it; the relative forms keep the divided differences.
  void use_pencil(PencilMotion<D> p) { pencil_ = std::move(p); }
  bool uses_pencil() const { return pencil_.has_value(); }
  /// Vertex positions at t (column k: vertex k).
  Vertices<D> vertices(double t) const { return vertices_of<D>(pose(t)); }
  /// Vertex velocities and accelerations at t.
  Vertices<D> vertex_velocities(double t) const { return vertices_of<D>(state(t).velocity); }
  Vertices<D> vertex_accelerations(double t) const { return vertices_of<D>(state(t).acceleration); }

 private:
  ClosedFormMotion(const Hom<D>& f0, const Hom<D>& k, const Hom<D>& v, bool steady)
      : f0_(f0), k_(k), v_(v), steady_(steady) {}

  // A motion solved in the frame X = f0_ (reframe()): F0 = X r, local quantities r^-1 (.) r.
  struct Reframe {
    Hom<D> f0, r, r_inv, k, v;
  };
  Hom<D> to_local(const Hom<D>& own) const { return reframe_->r_inv * own * reframe_->r; }
  Hom<D> to_world(const Hom<D>& own) const {
    return reframe_ ? Hom<D>(f0_ * own * reframe_->r) : Hom<D>(f0_ * own);
  }

  // The forms below are relative to the motion's own frame f0_ (the first pose's frame unless
  // reframed).
  MotionState<D> own_state(double t) const {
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
      const Hom<D> r0 = (*generator_)(SinhRatioKernel(t0, 0.5, false));
      const Hom<D> r1 = (*generator_)(SinhRatioKernel(t1, 0.5, false));
      const Hom<D> dr0 = (*generator_)(SinhRatioKernel(t0, 0.5, true));
      const Hom<D> dr1 = (*generator_)(SinhRatioKernel(t1, 0.5, true));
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
  Hom<D> own_pose(double t) const {
    if (sum_) return basis_pose(t);
    if (!steady_ && midpoint_) {
      if (t <= 0.5)
        return gm_ * (*generator_)(SinhRatioKernel(t, 0.5, false)) -
               (*generator_)(SinhRatioKernel(t - 0.5, 0.5, false));
      return g1_ * (*generator_)(SinhRatioKernel(t - 0.5, 0.5, false)) -
             gm_ * (*generator_)(SinhRatioKernel(t - 1.0, 0.5, false));
    }
    if (!steady_) return (*generator_)(CoshSqrtKernel(t)) + v_ * (*generator_)(SinhcSqrtKernel(t));
    return (*generator_)(ExpKernel(t));
  }

  Hom<D> own_cosh_part(double t) const {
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
  Hom<D> own_sinhc_part(double t) const {
    if (!sum_) return (*generator_)(SinhcSqrtKernel(t));
    return lifted([&](int i) { return hyperbolic::sinhc_lifted(root_[i], t); }, t);
  }

  // The motion whose generator is [[Q diag(value) Q^-1, Q y], [0, 0]] (f(k) = k: f[k, 0] = 1):
  // L (steady; K = L^2, V = L) or K (V = 0 until the caller sets it).
  static ClosedFormMotion on_basis(const Hom<D>& f0, const EigenBasis<D>& b, const CVec& y,
                                   bool steady) {
    const SpectralSum<D> sum(b, y);
    std::array<hyperbolic::Lifted, D> f;
    for (int i = 0; i < D; ++i) f[i] = {b.value[i], 1.0};
    const Hom<D> x = sum(f, 0.0);
    ClosedFormMotion m(f0, steady ? Hom<D>(x * x) : x, steady ? x : Hom<D>::Zero(), steady);
    m.sum_ = sum;
    m.value_ = b.value;
    return m;
  }
  // (What R(a) needs is formed only at the eigenvalues the spectral sum reads.)
  void set_roots(const std::array<cplx, D>& root) {
    root_ = root;
    for (int j = 0; j < sum_->size(); ++j)
      ratio_root_[sum_->eigenvalue(j)] = hyperbolic::ratio_root(root[sum_->eigenvalue(j)]);
  }

  void set_midpoint(const Hom<D>& gm, const Hom<D>& g1) {
    midpoint_ = true;
    gm_ = gm;
    g1_ = g1;
  }

  // The divided-difference path for the generator (L or K), and its eigenbasis as well where
  // that is well conditioned and the first pose is well shaped.
  void use_divided_differences(const Hom<D>& generator, EvaluationPath path) {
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

  // f of the generator on the basis, f(i) giving the Lifted pair of eigenvalue i (evaluated
  // only where the spectral sum reads it: once per conjugate pair).
  template <class F>
  std::array<hyperbolic::Lifted, D> lifted_values(F f) const {
    std::array<hyperbolic::Lifted, D> v;
    for (int j = 0; j < sum_->size(); ++j) v[sum_->eigenvalue(j)] = f(sum_->eigenvalue(j));
    return v;
  }
  template <class F>
  Hom<D> lifted(F f, double corner) const {
    return (*sum_)(lifted_values(f), corner);
  }
  // What R(a) = sinh(a sqrt K) / sinh(sqrt K / 2) and R'(a) are on the basis (corners 2a and
  // 2).
  std::array<hyperbolic::Lifted, D> ratio_values(double a) const {
    return lifted_values([&](int i) { return hyperbolic::ratio_lifted(a, ratio_root_[i]); });
  }
  std::array<hyperbolic::Lifted, D> ratio_derivative_values(double a) const {
    return lifted_values(
        [&](int i) { return hyperbolic::ratio_derivative_lifted(a, ratio_root_[i]); });
  }

  // The midpoint forms from the spectral sums of R, Gm R and G1 R (no 3x3 product):
  //   t <= 1/2: Gm R(t) - R(t - 1/2);   t > 1/2: G1 R(t - 1/2) - Gm R(t - 1);
  // `derivative`: the same with R'.
  Hom<D> midpoint_form(double t, bool derivative) const {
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

  // A(t): exp(t L) (SAM), C + V S (UAM), or the midpoint forms Gm R(t) - R(t - 1/2) and
  // G1 R(t - 1/2) - Gm R(t - 1).
  Hom<D> basis_pose(double t) const {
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
  // A'(t) of a UAM: K S + V C, or the derivatives of the midpoint forms.
  Hom<D> basis_velocity(double t) const {
    Hom<D> v;
    if (midpoint_) {
      v = midpoint_form(t, true);
    } else {
      v = lifted([&](int i) { return hyperbolic::k_sinhc_lifted(root_[i], t); }, 0.0);
      if (!v_.isZero()) v += v_ * own_cosh_part(t);
    }
    return with_last_row<D>(v, 0.0);
  }

  Hom<D> f0_;
  Hom<D> k_;
  Hom<D> v_;
  bool steady_;
  bool midpoint_ = false;  // evaluated in the midpoint forms
  Hom<D> gm_ = Hom<D>::Zero(), g1_ = Hom<D>::Zero();
  // The divided-difference path: functions of L (SAM) or of K (UAM).
  std::optional<HomogeneousFunction<D>> generator_;
  // The eigenvector path (eigen_basis.hpp): the spectral sum on the basis of the generator's
  // linear block, its eigenvalues value_, root_: their square roots for K (and what R(a) needs
  // of them).
  std::optional<SpectralSum<D>> sum_;
  std::optional<SpectralSum<D>> gm_sum_, g1_sum_;  // Gm f(K), G1 f(K) (uam-mid)
  std::array<cplx, D> value_{};
  std::array<cplx, D> root_{};
  std::array<hyperbolic::RatioRoot, D> ratio_root_{};
  std::optional<PencilMotion<D>> pencil_;
  std::optional<Reframe> reframe_;
};

}  // namespace uam
