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

// The member functions are compiled once, in motion.cpp, for D = 2 and 3 (explicit
// instantiation): every file that evaluates a motion links them instead of instantiating the
// eigenbasis, divided-difference and pencil paths at -O3 again (docs/building.md).
#include <array>
#include <memory>
#include <optional>

#include "solver/eigen_basis.hpp"
#include "solver/hyperbolic.hpp"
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
  static ClosedFormMotion steady(const Hom<D>& world_from_local0, const Hom<D>& log_motion,
                                 EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned);
  /// The uniformly accelerated motion with A(0) = I, A'(0) = V, A'' = A K from the frame F0.
  static ClosedFormMotion accelerated(
      const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v,
      EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned);
  /// The same motion when it passes through Gm at t = 1/2 and G1 at t = 1 (evaluated in the
  /// cancellation-free midpoint forms above).
  static ClosedFormMotion accelerated_through_midpoint(
      const Hom<D>& world_from_local0, const Hom<D>& k, const Hom<D>& v, const Hom<D>& gm,
      const Hom<D>& g1, EvaluationPath path = EvaluationPath::kEigenbasisWhereConditioned);

  /// The SAM on an eigenbasis of L's linear block (basis.value: its eigenvalues log lambda_i;
  /// y = Q^-1 times L's translation column).
  static ClosedFormMotion steady_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                                    const CVec& y);
  /// The UAM from rest on an eigenbasis of K's linear block (basis.value: its eigenvalues k_i,
  /// `root`: a square root w_i of each; y = Q^-1 times K's translation column), V = 0.
  static ClosedFormMotion from_rest_on(const Hom<D>& world_from_local0, const EigenBasis<D>& basis,
                                       const CVec& y, const std::array<cplx, D>& root);
  /// The UAM through Gm at t = 1/2 and G1 at t = 1 on an eigenbasis of K's linear block, with
  /// V = A'(0) = Gm R'(0) - R'(-1/2) (no inverse of S(1/2)).
  static ClosedFormMotion through_midpoint_on(const Hom<D>& world_from_local0,
                                              const EigenBasis<D>& basis, const CVec& y,
                                              const std::array<cplx, D>& root, const Hom<D>& gm,
                                              const Hom<D>& g1);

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
  void reframe(const Hom<D>& f0, const Hom<D>& r);

  /// A(t), A'(t), A''(t) relative to the first pose. Cost: one scalar function per eigenvalue
  /// on the eigenbasis, else the divided differences of two entire kernels (one for a SAM) at
  /// the D+1 eigenvalues of K (or L) and a few products.
  MotionState<D> relative_state(double t) const;
  Hom<D> relative_pose(double t) const;

  /// C(t) = cosh(t sqrt K) and S(t) = sinh(t sqrt K) / sqrt K of a UAM (not of a SAM): the
  /// blocks of exp(t [[0, K], [I, 0]]) that advance its state, (A, A')(s + t) =
  /// (A C(t) + A' S(t), A K S(t) + A' C(t)).
  Hom<D> cosh_part(double t) const;
  Hom<D> sinhc_part(double t) const;

  /// World frame F(t) = F0 A(t) and its derivatives.
  MotionState<D> state(double t) const;
  Hom<D> pose(double t) const;

  /// Declares `end`, the same motion solved from the last pose backwards (its frame F1 at u = 0,
  /// the first pose at u = 1): world frames at t > after are then end's at u = 1 - t, so that
  /// each pose keeps its own digits (docs/math.md, "Evaluating from the nearer pose"). The
  /// relative forms A(t) stay those from F0. Not with the pencil, which covers every t.
  void evaluate_late_times_from(ClosedFormMotion end, double after);
  /// The same for a motion from the middle pose Fm at s = 0: world frames at lo < t <= hi are
  /// middle's at s = t - 1/2 (uam-mid).
  void evaluate_middle_times_from(ClosedFormMotion middle, double lo, double hi);
  bool evaluates_from_both_ends() const { return end_ != nullptr; }
  /// Which frame an evaluation starts from: the first pose's, the middle pose's, the last's.
  enum class Base { kFirst, kMiddle, kLast };
  /// The world frame at t evaluated from that base whatever the nearer pose (the first: F0 A(t),
  /// or the pencil), or nothing where the motion has no evaluator from it: the checks of every
  /// evaluator at every pose (solve.cpp).
  std::optional<Hom<D>> pose_from(Base base, double t) const;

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
  Hom<D> to_local(const Hom<D>& own) const;
  Hom<D> to_world(const Hom<D>& own) const;

  // The forms below are relative to the motion's own frame f0_ (the first pose's frame unless
  // reframed).
  MotionState<D> own_state(double t) const;
  Hom<D> own_pose(double t) const;
  Hom<D> own_cosh_part(double t) const;
  Hom<D> own_sinhc_part(double t) const;

  // The motion whose generator is [[Q diag(value) Q^-1, Q y], [0, 0]] (f(k) = k: f[k, 0] = 1):
  // L (steady; K = L^2, V = L) or K (V = 0 until the caller sets it).
  static ClosedFormMotion on_basis(const Hom<D>& f0, const EigenBasis<D>& b, const CVec& y,
                                   bool steady);
  // (What R(a) needs is formed only at the eigenvalues the spectral sum reads.)
  void set_roots(const std::array<cplx, D>& root);
  void set_midpoint(const Hom<D>& gm, const Hom<D>& g1);
  // The divided-difference path for the generator (L or K), and its eigenbasis as well where
  // that is well conditioned and the first pose is well shaped.
  void use_divided_differences(const Hom<D>& generator, EvaluationPath path);

  // f of the generator on the basis, f(i) giving the Lifted pair of eigenvalue i (evaluated
  // only where the spectral sum reads it: once per conjugate pair).
  template <class F>
  std::array<hyperbolic::Lifted, D> lifted_values(F f) const;
  template <class F>
  Hom<D> lifted(F f, double corner) const;
  // What R(a) = sinh(a sqrt K) / sinh(sqrt K / 2) and R'(a) are on the basis (corners 2a and
  // 2).
  std::array<hyperbolic::Lifted, D> ratio_values(double a) const;
  std::array<hyperbolic::Lifted, D> ratio_derivative_values(double a) const;
  // The midpoint forms from the spectral sums of R, Gm R and G1 R (no 3x3 product):
  //   t <= 1/2: Gm R(t) - R(t - 1/2);   t > 1/2: G1 R(t - 1/2) - Gm R(t - 1);
  // `derivative`: the same with R'.
  Hom<D> midpoint_form(double t, bool derivative) const;
  // A(t): exp(t L) (SAM), C + V S (UAM), or the midpoint forms Gm R(t) - R(t - 1/2) and
  // G1 R(t - 1/2) - Gm R(t - 1).
  Hom<D> basis_pose(double t) const;
  // A'(t) of a UAM: K S + V C, or the derivatives of the midpoint forms.
  Hom<D> basis_velocity(double t) const;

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
  // The reversed motion from the last pose (evaluate_late_times_from) and the motion from the
  // middle pose (evaluate_middle_times_from), shared by copies, with the times they cover.
  std::shared_ptr<const ClosedFormMotion> end_, middle_;
  double end_after_ = 0.5, middle_lo_ = 0.0, middle_hi_ = 0.0;
  // The world state from end_ or middle_ where they cover t (else nothing).
  std::optional<MotionState<D>> nearer_state(double t) const;
};

extern template class ClosedFormMotion<2>;
extern template class ClosedFormMotion<3>;

}  // namespace uam
