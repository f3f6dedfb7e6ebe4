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
// C and S are entire in K, so no square root of K is ever formed. World frames are
// F(t) = F0 A(t), with F0 the frame of the first pose.
#pragma once

#include <optional>

#include "solver/eigen_basis.hpp"
#include "solver/kernels.hpp"
#include "solver/matrix_function.hpp"
#include "solver/motion_state.hpp"
#include "solver/pencil_motion.hpp"
#include "solver/pose.hpp"

namespace uam {

template <int D>
class Motion {
 public:
  /// The steady motion A(t) = exp(t L) from the frame F0 (L: homogeneous, corner 0).
  /// `fast`: whether the eigenvector path may be used (false when the poses are poorly
  /// conditioned, thresholds::kMaxFastFrameCondition).
  static Motion steady(const Hom<D>& world_from_local0, const Hom<D>& log_motion,
                       bool fast = true) {
    return Motion(world_from_local0, log_motion * log_motion, log_motion, log_motion, true, fast);
  }
  /// The uniformly accelerated motion with A(0) = I, A'(0) = V, A'' = A K from the frame F0.
  static Motion accelerated(const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v,
                            bool fast = true) {
    return Motion(world_from_local0, k, v, k, false, fast);
  }
  /// The same motion when it passes through Gm at t = 1/2 and G1 at t = 1 (evaluated in the
  /// cancellation-free midpoint forms above).
  static Motion accelerated_through_midpoint(const Hom<D>& world_from_local0, const Hom<D>& k,
                                             const Hom<D>& v, const Hom<D>& gm, const Hom<D>& g1,
                                             bool fast = true) {
    Motion m(world_from_local0, k, v, k, false, fast);
    m.midpoint_ = true;
    m.gm_ = gm;
    m.g1_ = g1;
    // The fast path adds C and V S; where they cancel (a nearly flat intermediate pose) only
    // the midpoint forms are accurate.
    if (m.basis_) {
      const double gamma = std::max(m.cancellation(0.5) / gm.cwiseAbs().maxCoeff(),
                                    m.cancellation(1.0) / g1.cwiseAbs().maxCoeff());
      if (!(gamma <= thresholds::kMaxCancellation)) m.basis_.reset();
    }
    return m;
  }

  bool is_steady() const { return steady_; }
  /// Frame of the first pose, F0.
  const Hom<D>& world_from_local0() const { return f0_; }
  /// The constant local acceleration K = A^-1 A'' (L^2 for a SAM).
  const Hom<D>& local_acceleration() const { return k_; }
  /// The initial local velocity V = A'(0) (L for a SAM).
  const Hom<D>& initial_velocity() const { return v_; }
  /// L = A^-1 A' of a SAM (meaningful only when is_steady()).
  const Hom<D>& local_velocity() const { return v_; }

  /// A(t), A'(t), A''(t) relative to the first pose. Cost: the divided differences of two
  /// entire kernels (one for a SAM) at the D+1 eigenvalues of K (or L) and a few products.
  MotionState<D> relative_state(double t) const {
    MotionState<D> s;
    if (steady_) {
      s.pose = generator_(ExpKernel(t));
      s.velocity = s.pose * v_;
      s.acceleration = s.velocity * v_;
    } else if (midpoint_) {
      // First half: Gm R(t) - R(t - 1/2); second half: G1 R(t - 1/2) - Gm R(t - 1).
      const bool first = t <= 0.5;
      const Hom<D>& a = first ? gm_ : g1_;
      const double t0 = first ? t : t - 0.5, t1 = t0 - 0.5;
      const Hom<D> r0 = generator_(SinhRatioKernel(t0, 0.5, false));
      const Hom<D> r1 = generator_(SinhRatioKernel(t1, 0.5, false));
      const Hom<D> dr0 = generator_(SinhRatioKernel(t0, 0.5, true));
      const Hom<D> dr1 = generator_(SinhRatioKernel(t1, 0.5, true));
      s.pose = a * r0 - (first ? r1 : Hom<D>(gm_ * r1));
      s.velocity = a * dr0 - (first ? dr1 : Hom<D>(gm_ * dr1));
      s.acceleration = s.pose * k_;
    } else {
      const Hom<D> c = generator_(CoshSqrtKernel(t));
      const Hom<D> sh = generator_(SinhcSqrtKernel(t));
      s.pose = c + v_ * sh;
      s.velocity = k_ * sh + v_ * c;
      s.acceleration = s.pose * k_;
    }
    return s;
  }
  Hom<D> relative_pose(double t) const {
    if (basis_) return basis_pose(t);
    if (!steady_ && midpoint_) {
      if (t <= 0.5)
        return gm_ * generator_(SinhRatioKernel(t, 0.5, false)) -
               generator_(SinhRatioKernel(t - 0.5, 0.5, false));
      return g1_ * generator_(SinhRatioKernel(t - 0.5, 0.5, false)) -
             gm_ * generator_(SinhRatioKernel(t - 1.0, 0.5, false));
    }
    if (!steady_) return generator_(CoshSqrtKernel(t)) + v_ * generator_(SinhcSqrtKernel(t));
    return generator_(ExpKernel(t));
  }

  /// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K of a UAM (not of a SAM): the
  /// blocks of exp(t [[0, K], [I, 0]]) that advance its state, (A, A')(s + t) =
  /// (A C(t) + A' S(t), A K S(t) + A' C(t)).
  Hom<D> cosh_part(double t) const { return generator_(CoshSqrtKernel(t)); }
  Hom<D> sinhc_part(double t) const { return generator_(SinhcSqrtKernel(t)); }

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
  using CMat = typename EigenBasis<D>::CMat;

  Motion(const Hom<D>& f0, const Hom<D>& k, const Hom<D>& v, const Hom<D>& generator, bool steady,
         bool fast)
      : f0_(f0),
        k_(k),
        v_(v),
        steady_(steady),
        generator_(generator, homogeneous_spectrum<D>(generator)) {
    if (fast && frame_condition<D>(f0_) <= thresholds::kMaxFastFrameCondition)
      basis_ = eigen_basis<D>(generator, generator_.spectrum());
    if (basis_ && !steady_) {
      for (int i = 0; i <= D; ++i) root_[i] = std::sqrt(basis_->value[i]);
      vp_ = v_.template cast<cplx>() * basis_->p;
    }
  }

  // cosh(t w) and sinh(t w) / w (t at w = 0): one complex exponential, or csinh where
  // e^{tw} - e^{-tw} would cancel.
  static void cosh_sinhc(cplx w, double t, cplx* c, cplx* s) {
    const cplx z = t * w;
    if (std::abs(z) < 0.5) {
      *c = std::cosh(z);
      *s = w == cplx(0.0) ? cplx(t) : std::sinh(z) / w;
      return;
    }
    const cplx e = std::exp(z), inv = 1.0 / e;
    *c = 0.5 * (e + inv);
    *s = 0.5 * (e - inv) / w;
  }

  // A(t) = P diag(e^{t lambda}) P^-1 (SAM) or (P diag(C) + V P diag(S)) P^-1 (UAM).
  // The corner (eigenvalue 0) contributes exp(0) = 1, or C = 1 and S = t; a conjugate pair
  // (node 1 = conj node 0, column 1 = conj column 0) needs one transcendental evaluation.
  Hom<D> basis_pose(double t) const {
    CMat m;
    const bool pair = generator_.spectrum().has_pair;
    for (int i = 0; i <= D; ++i) {
      if (i == D) {
        if (steady_) {
          m.col(i) = basis_->p.col(i);
        } else {
          m.col(i) = basis_->p.col(i) + vp_.col(i) * t;
        }
      } else if (i == 1 && pair) {
        m.col(1) = m.col(0).conjugate();
      } else if (steady_) {
        m.col(i) = basis_->p.col(i) * std::exp(t * basis_->value[i]);
      } else {
        cplx c, s;
        cosh_sinhc(root_[i], t, &c, &s);
        m.col(i) = basis_->p.col(i) * c + vp_.col(i) * s;
      }
    }
    Hom<D> a = (m * basis_->p_inv).real();
    a.row(D).setZero();
    a(D, D) = 1.0;
    return a;
  }

  // max(|C(t)|, |V S(t)|) (largest entries): how much C + V S cancels against |A(t)|.
  double cancellation(double t) const {
    CMat c = CMat::Zero(), s = CMat::Zero();
    for (int i = 0; i <= D; ++i) {
      cplx ci, si;
      cosh_sinhc(root_[i], t, &ci, &si);
      c.col(i) = basis_->p.col(i) * ci;
      s.col(i) = vp_.col(i) * si;
    }
    return std::max((c * basis_->p_inv).cwiseAbs().maxCoeff(),
                    (s * basis_->p_inv).cwiseAbs().maxCoeff());
  }

  Hom<D> f0_;
  Hom<D> k_;
  Hom<D> v_;
  bool steady_;
  HomogeneousFunction<D> generator_;  // functions of L (SAM) or of K (UAM)
  bool midpoint_ = false;             // evaluated in the midpoint form
  // The eigenvector fast path (eigen_basis.hpp), when well conditioned: A(t) from one complex
  // exponential per eigenvalue. root_: square roots of K's eigenvalues; vp_ = V P.
  std::optional<EigenBasis<D>> basis_;
  std::optional<PencilMotion<D>> pencil_;
  std::array<cplx, D + 1> root_{};
  CMat vp_ = CMat::Zero();
  Hom<D> gm_ = Hom<D>::Zero(), g1_ = Hom<D>::Zero();
};

}  // namespace uam
