// An affine motion A(t) relative to the first pose, with A(0) = I and A'' = A K (MATH.md):
//   UAM: A(t) = C(t) + V S(t), C(t) = cosh(t sqrt K), S(t) = sinh(t sqrt K) / sqrt K,
//        A'(t) = K S(t) + V C(t), A''(t) = A(t) K;
//   UAM through Gm at t = 1/2 and G1 at t = 1, in two equivalent forms
//        A(t) = Gm R(t) - R(t - 1/2)            for t <= 1/2,
//        A(t) = G1 R(t - 1/2) - Gm R(t - 1)     for t > 1/2,
//        R(a) = sinh(a sqrt K) / sinh(sqrt K / 2) = U_2a-1(c), from MATH.md's
//        T_2t(c) + (Gm - c) U_2t-1(c) with T_nu - x U_nu-1 = -U_nu-2, U_nu-1 = 2 x U_nu-2 -
//        U_nu-3 and Gm c = (I + G1) / 2. Where |c| is large (a nearly flat intermediate pose)
//        C + V S cancels from |c|^2 (from e^|sqrt K| in general); these forms only from
//        |R| <= 1, and need no inverse of S(1/2);
//   SAM: A(t) = exp(t L), A' = A L, A'' = A L^2 (so K = L^2, V = L).
// Two evaluation paths: on a well-conditioned eigenbasis of the generator (L or K, the same as
// that of G1 or c), X = P diag(lambda) P^-1, one scalar function per eigenvalue (pair)
// (eigen_basis.hpp, hyperbolic.hpp); elsewhere divided differences of entire kernels of the
// generator (matrix_function.hpp), so no square root of K is ever formed. World frames are
// F(t) = F0 A(t), with F0 the frame of the first pose.
#pragma once

#include <optional>

#include "solver/eigen_basis.hpp"
#include "solver/hyperbolic.hpp"
#include "solver/kernels.hpp"
#include "solver/matrix_function.hpp"
#include "solver/motion_state.hpp"
#include "solver/pencil_motion.hpp"
#include "solver/pose.hpp"

namespace uam {

template <int D>
class Motion {
 public:
  using CMat = typename EigenBasis<D>::CMat;

  /// The steady motion A(t) = exp(t L) from the frame F0 (L: homogeneous, corner 0).
  /// `fast`: whether the eigenvector path may be used (false when the poses are poorly
  /// conditioned, thresholds::kMaxFastFrameCondition).
  static Motion steady(const Hom<D>& world_from_local0, const Hom<D>& log_motion,
                       bool fast = true) {
    Motion m(world_from_local0, log_motion * log_motion, log_motion, true);
    m.use_divided_differences(log_motion, fast);
    return m;
  }
  /// The uniformly accelerated motion with A(0) = I, A'(0) = V, A'' = A K from the frame F0.
  static Motion accelerated(const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v,
                            bool fast = true) {
    Motion m(world_from_local0, k, v, false);
    m.use_divided_differences(k, fast);
    return m;
  }
  /// The same motion when it passes through Gm at t = 1/2 and G1 at t = 1 (evaluated in the
  /// cancellation-free midpoint forms above).
  static Motion accelerated_through_midpoint(const Hom<D>& world_from_local0, const Hom<D>& k,
                                             const Hom<D>& v, const Hom<D>& gm, const Hom<D>& g1,
                                             bool fast = true) {
    Motion m(world_from_local0, k, v, false);
    m.set_midpoint(gm, g1);
    m.use_divided_differences(k, fast);
    return m;
  }

  /// The SAM on an eigenbasis of L (basis.value: the eigenvalues log lambda_i of L).
  static Motion steady_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis) {
    const Hom<D> l = on_basis(basis, basis.value, 0.0);
    Motion m(world_from_local0, l * l, l, true);
    m.basis_ = basis;
    return m;
  }
  /// The UAM from rest on an eigenbasis of K (basis.value: its eigenvalues k_i, `root`: a
  /// square root w_i of each): K = P diag(k) P^-1, V = 0.
  static Motion from_rest_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                             const std::array<cplx, D + 1>& root) {
    Motion m(world_from_local0, on_basis(basis, basis.value, 0.0), Hom<D>::Zero(), false);
    m.basis_ = basis;
    m.root_ = root;
    return m;
  }
  /// The UAM through Gm at t = 1/2 and G1 at t = 1 on an eigenbasis of K, with
  /// V = A'(0) = Gm R'(0) - R'(-1/2) (no inverse of S(1/2)).
  static Motion through_midpoint_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                                    const std::array<cplx, D + 1>& root, const Hom<D>& gm,
                                    const Hom<D>& g1) {
    Motion m(world_from_local0, on_basis(basis, basis.value, 0.0), Hom<D>::Zero(), false);
    m.basis_ = basis;
    m.root_ = root;
    m.set_midpoint(gm, g1);
    CMat a, b;
    for (int i = 0; i <= D; ++i) {
      a.col(i) = m.gmp_.col(i) * hyperbolic::sinh_ratio_derivative(0.0, root[i]);
      b.col(i) = basis.p.col(i) * hyperbolic::sinh_ratio_derivative(-0.5, root[i]);
    }
    m.v_ = real_part(CMat(a - b), basis, 0.0);
    return m;
  }

  bool is_steady() const { return steady_; }
  /// Whether evaluation uses the eigenbasis (else divided differences or the pencil).
  bool uses_eigenbasis() const { return basis_.has_value() && !pencil_; }
  /// Frame of the first pose, F0.
  const Hom<D>& world_from_local0() const { return f0_; }
  /// The constant local acceleration K = A^-1 A'' (L^2 for a SAM).
  const Hom<D>& local_acceleration() const { return k_; }
  /// The initial local velocity V = A'(0) (L for a SAM).
  const Hom<D>& initial_velocity() const { return v_; }
  /// L = A^-1 A' of a SAM (meaningful only when is_steady()).
  const Hom<D>& local_velocity() const { return v_; }

  /// A(t), A'(t), A''(t) relative to the first pose. Cost: one scalar function per eigenvalue
  /// on the eigenbasis, else the divided differences of two entire kernels (one for a SAM) at
  /// the D+1 eigenvalues of K (or L) and a few products.
  MotionState<D> relative_state(double t) const {
    MotionState<D> s;
    if (steady_) {
      s.pose = relative_pose(t);
      s.velocity = s.pose * v_;
      s.acceleration = s.velocity * v_;
      return s;
    }
    if (basis_) {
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
  Hom<D> relative_pose(double t) const {
    if (basis_) return basis_pose(t);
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

  /// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K of a UAM (not of a SAM): the
  /// blocks of exp(t [[0, K], [I, 0]]) that advance its state, (A, A')(s + t) =
  /// (A C(t) + A' S(t), A K S(t) + A' C(t)).
  Hom<D> cosh_part(double t) const {
    if (!basis_) return (*generator_)(CoshSqrtKernel(t));
    // I + P diag(cosh(t w) - 1) P^-1, cosh z - 1 = 2 sinh^2(z / 2): the three-term recurrence of
    // uniform_frames (frames.hpp) amplifies the error of C(h) - I = O(h^2), which this form
    // keeps relative (P diag(cosh) P^-1 would leave kappa eps of I in it).
    CMat m;
    for_each_column(
        [&](int i) {
          const cplx half = std::sinh(0.5 * t * root_[i]);
          return CVec(basis_->p.col(i) * (2.0 * half * half));
        },
        &m);
    return Hom<D>(real_part(m, *basis_, 0.0) + Hom<D>::Identity());
  }
  Hom<D> sinhc_part(double t) const {
    if (!basis_) return (*generator_)(SinhcSqrtKernel(t));
    CMat m;
    for_each_column(
        [&](int i) {
          cplx c, s;
          hyperbolic::cosh_sinhc(root_[i], t, &c, &s);
          return CVec(basis_->p.col(i) * s);
        },
        &m);
    return real_part(m, *basis_, t);  // S(t) = t at the corner eigenvalue 0
  }

  /// World frame F(t) = F0 A(t) and its derivatives.
  MotionState<D> state(double t) const {
    if (pencil_) return pencil_->state(t);
    MotionState<D> s = relative_state(t);
    s.pose = f0_ * s.pose;
    s.velocity = f0_ * s.velocity;
    s.acceleration = f0_ * s.acceleration;
    return s;
  }
  Hom<D> pose(double t) const { return pencil_ ? pencil_->pose(t) : f0_ * relative_pose(t); }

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
  using CVec = Eigen::Matrix<cplx, D + 1, 1>;

  Motion(const Hom<D>& f0, const Hom<D>& k, const Hom<D>& v, bool steady)
      : f0_(f0), k_(k), v_(v), steady_(steady) {}

  void set_midpoint(const Hom<D>& gm, const Hom<D>& g1) {
    midpoint_ = true;
    gm_ = gm;
    g1_ = g1;
    if (basis_) set_midpoint_basis();
  }
  void set_midpoint_basis() {
    gmp_ = gm_.template cast<cplx>() * basis_->p;
    g1p_ = g1_.template cast<cplx>() * basis_->p;
  }

  // The divided-difference path for the generator (L or K), and its eigenbasis as well where
  // that is well conditioned and the first pose is well shaped.
  void use_divided_differences(const Hom<D>& generator, bool fast) {
    generator_.emplace(generator, homogeneous_spectrum<D>(generator));
    if (fast && frame_condition<D>(f0_) <= thresholds::kMaxFastFrameCondition)
      basis_ = eigen_basis<D>(generator, generator_->spectrum());
    if (!basis_) return;
    if (steady_) return;
    for (int i = 0; i <= D; ++i) root_[i] = std::sqrt(basis_->value[i]);
    vp_ = v_.template cast<cplx>() * basis_->p;
    if (midpoint_) set_midpoint_basis();
  }

  // Re(M P^-1) with the last row exactly [0 .. 0, corner].
  static Hom<D> real_part(const CMat& m, const EigenBasis<D>& b, double corner) {
    Hom<D> r = (m * b.p_inv).real();
    r.row(D).setZero();
    r(D, D) = corner;
    return r;
  }
  // P diag(f) P^-1 (real, last row [0 .. 0, corner]).
  static Hom<D> on_basis(const EigenBasis<D>& b, const std::array<cplx, D + 1>& f, double corner) {
    CMat m;
    for (int i = 0; i <= D; ++i) m.col(i) = b.p.col(i) * f[i];
    return real_part(m, b, corner);
  }

  // m.col(i) = column(i) for every i, with the column of a conjugate pair's second eigenvalue
  // (node 1 = conj node 0, column 1 = conj column 0) taken as the conjugate of the first.
  template <class F>
  void for_each_column(F column, CMat* m) const {
    for (int i = 0; i <= D; ++i)
      m->col(i) = i == 1 && basis_->pair ? CVec(m->col(0).conjugate()) : column(i);
  }

  // A(t) = P diag(e^{t lambda}) P^-1 (SAM), (P diag(C) + V P diag(S)) P^-1 (UAM), or the
  // midpoint forms (Gm P diag(R(t)) - P diag(R(t - 1/2))) P^-1 and
  // (G1 P diag(R(t - 1/2)) - Gm P diag(R(t - 1))) P^-1.
  Hom<D> basis_pose(double t) const {
    CMat m;
    const bool first = t <= 0.5;
    const double a0 = first ? t : t - 0.5, a1 = a0 - 0.5;
    const CMat& lead = first ? gmp_ : g1p_;
    const CMat& trail = first ? basis_->p : gmp_;
    for_each_column(
        [&](int i) -> CVec {
          if (steady_)
            return basis_->value[i] == cplx(0.0)
                       ? CVec(basis_->p.col(i))
                       : CVec(basis_->p.col(i) * std::exp(t * basis_->value[i]));
          if (midpoint_)
            return lead.col(i) * hyperbolic::sinh_ratio(a0, root_[i]) -
                   trail.col(i) * hyperbolic::sinh_ratio(a1, root_[i]);
          cplx c, s;
          hyperbolic::cosh_sinhc(root_[i], t, &c, &s);
          return basis_->p.col(i) * c + vp_col(i) * s;
        },
        &m);
    return real_part(m, *basis_, 1.0);
  }
  // A'(t) of a UAM: (K P diag(S) + V P diag(C)) P^-1, or the derivatives of the midpoint forms.
  Hom<D> basis_velocity(double t) const {
    CMat m;
    const bool first = t <= 0.5;
    const double a0 = first ? t : t - 0.5, a1 = a0 - 0.5;
    const CMat& lead = first ? gmp_ : g1p_;
    const CMat& trail = first ? basis_->p : gmp_;
    for_each_column(
        [&](int i) -> CVec {
          if (midpoint_)
            return lead.col(i) * hyperbolic::sinh_ratio_derivative(a0, root_[i]) -
                   trail.col(i) * hyperbolic::sinh_ratio_derivative(a1, root_[i]);
          cplx c, s;
          hyperbolic::cosh_sinhc(root_[i], t, &c, &s);
          return basis_->p.col(i) * (basis_->value[i] * s) + vp_col(i) * c;
        },
        &m);
    return real_part(m, *basis_, 0.0);
  }
  // Column i of V P (zero from rest and on the midpoint forms, which do not use it).
  auto vp_col(int i) const { return vp_.col(i); }

  Hom<D> f0_;
  Hom<D> k_;
  Hom<D> v_;
  bool steady_;
  bool midpoint_ = false;  // evaluated in the midpoint forms
  Hom<D> gm_ = Hom<D>::Zero(), g1_ = Hom<D>::Zero();
  // The divided-difference path: functions of L (SAM) or of K (UAM).
  std::optional<HomogeneousFunction<D>> generator_;
  // The eigenvector path (eigen_basis.hpp): root_, square roots of K's eigenvalues;
  std::optional<EigenBasis<D>> basis_;
  std::array<cplx, D + 1> root_{};
  // vp_ = V P; gmp_ = Gm P, g1p_ = G1 P for the midpoint forms.
  CMat vp_ = CMat::Zero(), gmp_ = CMat::Zero(), g1p_ = CMat::Zero();
  std::optional<PencilMotion<D>> pencil_;
};

}  // namespace uam
