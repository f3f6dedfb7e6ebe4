#include "solver/solve.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/existence.hpp"
#include "solver/hyperbolic.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace {

// The matrices whose function a motion is, as failures name them.
constexpr std::string_view kG1Name = "G1 = F0^-1 F1";
constexpr std::string_view kCName = "c = Fm^-1 (F0 + F1) / 2";

// A relative motion (or a function of one) whose entries overflow: poses whose sizes differ by
// more than the range of double precision (e.g. subnormal against unit coordinates). `what`
// names the matrix, or (with `of`) the function of the matrix `of`.
template <int D>
std::optional<Failure> out_of_range(const Hom<D>& m, std::string_view what,
                                    std::string_view of = {}) {
  if (m.allFinite()) return std::nullopt;
  return Failure{Reason::kInvalidInput,
                 std::string(what) + (of.empty() ? "" : " of " + std::string(of)) +
                     " overflows double precision: the poses differ in size by more than "
                     "its range"};
}

// The failure naming an eigenvalue of X's linear block on the cut (-inf, cut_end], tested on the
// computed eigenvalues and on them merged (merged_clusters): a multiple eigenvalue scattered by
// rounding is tested as the one it is (a rounded Jordan block at a negative eigenvalue is on
// the cut), and a cluster that straddles the cut or its end is on it whichever way it is read
// (the Taylor series of a merged cluster would reach past the branch point).
template <int D>
std::optional<Failure> cut_failure(const Hom<D>& x, const Spectrum& s, double cut_end,
                                   std::string_view matrix, std::string_view function) {
  Spectrum linear = s;
  linear.size = D;
  if (auto fail = branch_cut_failure(linear, cut_end, matrix, function)) return fail;
  Spectrum merged = merged_clusters(Lin<D>(x.template topLeftCorner<D, D>()), s);
  merged.size = D;
  return branch_cut_failure(merged, cut_end, matrix, function);
}

// The spectrum of a homogeneous X (corner 1) whose function f has the branch cut
// (-inf, cut_end], or the failure naming the eigenvalue on the cut.
template <int D>
Result<Spectrum> spectrum_off_cut(const Hom<D>& x, double cut_end, std::string_view matrix,
                                  std::string_view function) {
  if (auto fail = out_of_range<D>(x, matrix)) return *fail;
  const Spectrum s = homogeneous_spectrum<D>(x);
  for (int k = 0; k < s.size; ++k)
    if (!std::isfinite(s.node[k].real()) || !std::isfinite(s.node[k].imag()))
      return Failure{Reason::kInvalidInput, "the eigenvalues of " + std::string(matrix) +
                                                " overflow double precision: the poses differ "
                                                "in size by more than its range"};
  if (auto fail = cut_failure<D>(x, s, cut_end, matrix, function)) return *fail;
  return s;
}

// The principal f(X) by divided differences on the spectrum s of X (spectrum_off_cut). The
// result's corner is f(1) = 0 (log and arccosh^2 both vanish at 1).
template <int D>
Result<Hom<D>> principal_function(const Hom<D>& x, const Spectrum& s, const Kernel& f,
                                  std::string_view matrix, std::string_view function) {
  const Hom<D> fx = with_last_row<D>(HomogeneousFunction<D>(x, s)(f), 0.0);
  if (auto fail = out_of_range<D>(fx, function, matrix)) return *fail;
  return fx;
}

// Frames of the two or three poses, or the first failure (names: "pose 0", "pose 1", ...).
template <int D, std::size_t N>
Result<std::array<Hom<D>, N>> frames_of(const std::array<const Vertices<D>*, N>& poses) {
  static_assert(N == 2 || N == 3);
  constexpr std::string_view kPair[] = {"pose 0", "pose 1"};
  constexpr std::string_view kTriple[] = {"pose 0", "pose 1 (the intermediate pose)", "pose 2"};
  std::array<Hom<D>, N> frames;
  for (std::size_t i = 0; i < N; ++i) {
    auto f = world_from_local<D>(*poses[i], N == 2 ? kPair[i] : kTriple[i]);
    if (!f) return f.failure();
    frames[i] = *f;
  }
  return frames;
}

// The inverses of the frames (inverse_of), for the relative motions and the frames' conditions.
template <int D, std::size_t N>
std::array<FrameInverse<D>, N> inverses_of(const std::array<Hom<D>, N>& frames) {
  std::array<FrameInverse<D>, N> inv;
  for (std::size_t i = 0; i < N; ++i) inv[i] = inverse_of<D>(frames[i]);
  return inv;
}

// The eigenbasis of the linear block of X = G1 or c (its eigenvalues lambda_i on the diagonal)
// where the eigenvector path applies: every frame well shaped (cond_F(E) <=
// thresholds::kMaxFastFrameCondition), the basis well conditioned (eigen_basis.hpp).
template <int D, std::size_t N>
std::optional<EigenBasis<D>> relative_basis(const Hom<D>& x, const Spectrum& s,
                                            const std::array<Hom<D>, N>& frames,
                                            const std::array<FrameInverse<D>, N>& inverses) {
  for (std::size_t i = 0; i < N; ++i)
    if (!(frame_condition<D>(frames[i], inverses[i]) <= thresholds::kMaxFastFrameCondition))
      return std::nullopt;
  return eigen_basis<D>(x.template topLeftCorner<D, D>(), s);
}

// f(lambda_i) at the basis' eigenvalues, one evaluation per conjugate pair (f real on the real
// axis: f(conj lambda) = conj f(lambda)).
template <int D, class F>
std::array<cplx, D> at_eigenvalues(const EigenBasis<D>& b, F f) {
  std::array<cplx, D> r;
  for (int i = 0; i < D; ++i) r[i] = i == 1 && b.pair ? std::conj(r[0]) : f(b.value[i]);
  return r;
}

// A principal function f of X = [[M, u], [0, 1]] on the basis: f(X) = [[Q diag(f(lambda))
// Q^-1, Q y], [0, f(1) = 0]] with y_i = f[lambda_i, 1] (Q^-1 u)_i, f[lambda, 1] =
// f(lambda) / (lambda - 1) (lambda - 1 is exact near 1, f(lambda) accurate there) and
// f'(1) at lambda = 1. Overwrites b.value with f(lambda_i) and returns y.
template <int D, class F>
typename EigenBasis<D>::CVec function_on_basis(EigenBasis<D>* b, const Hom<D>& x, F f,
                                               double derivative_at_one) {
  typename EigenBasis<D>::CVec y =
      b->q_inv * x.template topRightCorner<D, 1>().template cast<cplx>();
  for (int i = 0; i < D; ++i) {
    const cplx lambda = b->value[i];
    b->value[i] = f(i, lambda);
    y(i) *= lambda == cplx(1.0) ? cplx(derivative_at_one)
                                : b->value[i] * hyperbolic::reciprocal(lambda - 1.0);
  }
  return y;
}

// The three solves from the poses' frames (frames_of), without the check of solve().
template <int D>
Result<ClosedFormMotion<D>> sam_of_frames(const std::array<Hom<D>, 2>& f) {
  const Hom<D>&f0 = f[0], &f1 = f[1];
  const auto inv = inverses_of<D, 2>(f);
  const Hom<D> g1 = relative_motion<D>(inv[0], f1);
  constexpr std::string_view matrix = kG1Name;
  const auto s = spectrum_off_cut<D>(g1, 0.0, matrix, "log");
  if (!s) return s.failure();
  if (auto b = relative_basis<D, 2>(g1, *s, f, inv)) {
    const auto y = function_on_basis<D>(
        &*b, g1, [](int, cplx z) { return LogKernel().value(z); }, 1.0);
    ClosedFormMotion<D> m = ClosedFormMotion<D>::steady_on(f0, *b, y);
    if (auto fail = out_of_range<D>(m.local_velocity(), "log", matrix)) return *fail;
    return m;
  }
  const auto l = principal_function<D>(g1, *s, LogKernel(), matrix, "log");
  if (!l) return l.failure();
  ClosedFormMotion<D> m =
      ClosedFormMotion<D>::steady(f0, *l, EvaluationPath::kDividedDifferencesOnly);
  if (frame_condition<D>(f0, inv[0]) > thresholds::kFlatFirstPose)
    if (auto p = PencilMotion<D>::build(f0, f1, true)) m.use_pencil(*p);
  return m;
}

template <int D>
Result<ClosedFormMotion<D>> uam_rest_of_frames(const std::array<Hom<D>, 2>& f) {
  const Hom<D>&f0 = f[0], &f1 = f[1];
  const auto inv = inverses_of<D, 2>(f);
  const Hom<D> g1 = relative_motion<D>(inv[0], f1);
  constexpr std::string_view matrix = kG1Name;
  const auto s = spectrum_off_cut<D>(g1, -1.0, matrix, "arccosh");
  if (!s) return s.failure();
  if (auto b = relative_basis<D, 2>(g1, *s, f, inv)) {
    // K = arccosh(G1)^2: eigenvalues theta_i^2, roots theta_i.
    const std::array<cplx, D> theta = at_eigenvalues<D>(*b, hyperbolic::principal_acosh);
    const auto y = function_on_basis<D>(
        &*b, g1, [&](int i, cplx) { return theta[i] * theta[i]; }, 2.0);
    ClosedFormMotion<D> m = ClosedFormMotion<D>::from_rest_on(f0, *b, y, theta);
    if (auto fail = out_of_range<D>(m.local_acceleration(), "arccosh", matrix)) return *fail;
    return m;
  }
  const auto k = principal_function<D>(g1, *s, AcoshSquaredKernel(), matrix, "arccosh");
  if (!k) return k.failure();
  ClosedFormMotion<D> m = ClosedFormMotion<D>::accelerated(f0, *k, Hom<D>::Zero(),
                                                           EvaluationPath::kDividedDifferencesOnly);
  if (frame_condition<D>(f0, inv[0]) > thresholds::kFlatFirstPose)
    if (auto p = PencilMotion<D>::build(f0, f1, false)) m.use_pencil(*p);
  return m;
}

template <int D>
Result<ClosedFormMotion<D>> uam_mid_of_frames(const std::array<Hom<D>, 3>& f) {
  const Hom<D>&f0 = f[0], &fm = f[1], &f1 = f[2];
  // c = Fm^-1 (F0 + F1) / 2 = (Gm0 + Gm1) / 2 with Gmk = Fm^-1 Fk: both relative motions
  // difference their origins first (relative_motion).
  const auto inv = inverses_of<D, 3>(f);
  const Hom<D> c = 0.5 * (relative_motion<D>(inv[1], f0) + relative_motion<D>(inv[1], f1));
  constexpr std::string_view matrix = kCName;
  const auto s = spectrum_off_cut<D>(c, -1.0, matrix, "arccosh");
  if (!s) return s.failure();
  const Hom<D> gm = relative_motion<D>(inv[0], fm);
  if (auto fail = out_of_range<D>(gm, "Gm = F0^-1 Fm")) return *fail;
  const Hom<D> g1 = relative_motion<D>(inv[0], f1);
  if (auto fail = out_of_range<D>(g1, "G1 = F0^-1 F1")) return *fail;
  if (auto b = relative_basis<D, 3>(c, *s, f, inv)) {
    // K = 4 arccosh(c)^2: eigenvalues (2 theta_i)^2, roots 2 theta_i.
    const std::array<cplx, D> root =
        at_eigenvalues<D>(*b, [](cplx z) { return 2.0 * hyperbolic::principal_acosh(z); });
    const auto y = function_on_basis<D>(
        &*b, c, [&](int i, cplx) { return root[i] * root[i]; }, 8.0);
    ClosedFormMotion<D> m = ClosedFormMotion<D>::through_midpoint_on(f0, *b, y, root, gm, g1);
    if (auto fail = out_of_range<D>(m.local_acceleration(), "arccosh", matrix)) return *fail;
    if (auto fail = out_of_range<D>(m.initial_velocity(), "the initial velocity V")) return *fail;
    return m;
  }
  const auto theta2 = principal_function<D>(c, *s, AcoshSquaredKernel(), matrix, "arccosh");
  if (!theta2) return theta2.failure();
  const Hom<D> k = 4.0 * *theta2;
  // V = A'(0) = (Gm - c) S(1/2)^-1 = Gm R'(0) - R'(-1/2), R'(a) = sqrt K cosh(a sqrt K) /
  // sinh(sqrt K / 2) (motion.hpp), with no inverse of S(1/2).
  const HomogeneousFunction<D> of_k(k, homogeneous_spectrum<D>(k));
  const Hom<D> v = with_last_row<D>(
      gm * of_k(SinhRatioKernel(0.0, 0.5, true)) - of_k(SinhRatioKernel(-0.5, 0.5, true)), 0.0);
  if (auto fail = out_of_range<D>(v, "the initial velocity V")) return *fail;
  return ClosedFormMotion<D>::accelerated_through_midpoint(f0, k, v, gm, g1,
                                                           EvaluationPath::kDividedDifferencesOnly);
}

// The solve of method m from N frames (N = pose_count(m)), evaluated from the first.
template <int D, std::size_t N>
Result<ClosedFormMotion<D>> solve_from_first(Method m, const std::array<Hom<D>, N>& f) {
  if constexpr (N == 3) {
    return uam_mid_of_frames<D>(f);
  } else {
    return m == Method::kSam ? sam_of_frames<D>(f) : uam_rest_of_frames<D>(f);
  }
}

// The largest |coordinate| of a frame's vertices (its translation o, and o plus each edge).
template <int D>
double vertex_scale(const Hom<D>& frame) {
  const auto o = frame.template topRightCorner<D, 1>();
  double m = o.cwiseAbs().maxCoeff();
  for (int k = 0; k < D; ++k)
    m = std::max(m, (o + frame.template block<D, 1>(0, k)).cwiseAbs().maxCoeff());
  return m;
}

// The same motion from its other poses, for the times nearer them (docs/math.md, "Evaluating
// from the nearer pose"): F(t) = F0 A(t) carries F0's rounding into every frame, so a later
// pose much smaller than the first (or far from it, relative to its size) would keep only the
// first's digits. Seen from F1 backwards the SAM and the uam-mid are those of the reversed
// frames (log G1^-1 = -log G1 on the principal branch; c is symmetric in F0 and F1); the UAM
// from rest has the same K and, from F1, the velocity -F1^-1 F'(1) = -H A'(1) with H = F1^-1 F0
// and A'(1) = K S(1) (no cancellation: V = 0). The uam-mid seen from Fm is
// C(s) + d R'(0) S(s), d = Fm^-1 (F1 - F0) / 2, R'(0) = sqrt K / sinh(sqrt K / 2) (motion.hpp):
// B(+-1/2) = c +- d. A pose becomes a base only where the first pose is more than
// kNearerPoseScaleRatio times larger (below that F0 keeps its digits), and not where it is
// nearly flat (frame condition above kFlatFirstPose): its inverse would amplify what F0 keeps.
// Where each evaluator takes over: the last pose's past kLateTimes2 (two poses) or kLateTimes3
// (three), the middle pose's in (kMiddleTimes[0], kMiddleTimes[1]]: each time from its nearest
// pose.
constexpr double kLateTimes2 = 0.5, kLateTimes3 = 0.75;
constexpr double kMiddleTimes[2] = {0.25, 0.75};

template <int D, std::size_t N>
void evaluate_from_nearer_poses(Method m, const std::array<Hom<D>, N>& f,
                                const std::array<Hom<D>, N>& world, ClosedFormMotion<D>* motion) {
  if (motion->uses_pencil()) return;
  // f: the frames solved from (the world's or the rigid frame's); sizes are the world's, and
  // looked at first: most motions have no pose 1e3 times smaller than the first. A pose is a
  // base where its inverse amplifies rounding less than evaluating from F0 would: its frame
  // condition at most kFlatFirstPose, or at most the ratio of the first pose's size to its own
  // (F0's rounding, eps |F0|, is that many of its own eps).
  const auto base_worth = [&](std::size_t k, const FrameInverse<D>& inv) {
    const double ratio = vertex_scale<D>(world[0]) / vertex_scale<D>(world[k]);
    return frame_condition<D>(f[k], inv) <= std::max(thresholds::kFlatFirstPose, ratio);
  };
  const auto smaller = [&](std::size_t k) {
    return vertex_scale<D>(world[0]) >
           thresholds::kNearerPoseScaleRatio * vertex_scale<D>(world[k]);
  };
  const Hom<D>& last = f[N - 1];
  const double late = N == 3 ? kLateTimes3 : kLateTimes2;
  if (smaller(N - 1)) {
    const FrameInverse<D> inv = inverse_of<D>(last);
    if (base_worth(N - 1, inv)) {
      if (m == Method::kUamRest) {
        const Hom<D> h = relative_motion<D>(inv, f[0]);
        const Hom<D> w = with_last_row<D>(h * motion->relative_state(1.0).velocity, 0.0);
        motion->evaluate_late_times_from(
            ClosedFormMotion<D>::accelerated(last, motion->local_acceleration(), -w), late);
      } else {
        std::array<Hom<D>, N> reversed;
        for (std::size_t i = 0; i < N; ++i) reversed[i] = f[N - 1 - i];
        Result<ClosedFormMotion<D>> end = solve_from_first<D, N>(m, reversed);
        if (end) motion->evaluate_late_times_from(std::move(end.value()), late);
      }
    }
  }
  if constexpr (N == 3) {
    if (!smaller(1)) return;
    const FrameInverse<D> inv_m = inverse_of<D>(f[1]);
    if (!base_worth(1, inv_m)) return;
    const Hom<D>& k = motion->local_acceleration();
    const Hom<D> d = 0.5 * (relative_motion<D>(inv_m, f[2]) - relative_motion<D>(inv_m, f[0]));
    const HomogeneousFunction<D> of_k(k, homogeneous_spectrum<D>(k));
    const Hom<D> w = with_last_row<D>(d * of_k(SinhRatioKernel(0.0, 0.5, true)), 0.0);
    if (!w.allFinite()) return;
    motion->evaluate_middle_times_from(ClosedFormMotion<D>::accelerated(f[1], k, w),
                                       kMiddleTimes[0], kMiddleTimes[1]);
  }
}

// The solve of method m from N frames, each time evaluated from its nearest pose.
template <int D, std::size_t N>
Result<ClosedFormMotion<D>> unchecked_solve(Method m, const std::array<Hom<D>, N>& f,
                                            const std::array<Hom<D>, N>& world) {
  Result<ClosedFormMotion<D>> r = solve_from_first<D, N>(m, f);
  if (r) evaluate_from_nearer_poses<D, N>(m, f, world, &r.value());
  return r;
}

// How far a motion's vertices lie from its poses, max_i |P(t_i) - P_i| / scale (t_i = 0, 1/2,
// 1 as the method has poses), evaluated from the first pose; and where it evaluates from the
// nearer pose (evaluate_from_nearer_poses), how far each other evaluator lies from its own pose
// and from the first's at the times where it takes over: the same motion, checked. Infinity
// where a vertex is not finite (the evaluation overflowed: poses whose sizes differ by more
// than double range, whose G1 or K entries are beyond the square root of the largest double).
template <int D>
double pose_residual(const ClosedFormMotion<D>& motion, const std::vector<Vertices<D>>& poses,
                     double scale) {
  using Base = typename ClosedFormMotion<D>::Base;
  const std::size_t n = poses.size();
  double worst = 0.0;
  const auto miss = [&](const std::optional<Hom<D>>& f, const Vertices<D>& target) {
    const Vertices<D> v = vertices_of<D>(*f);
    worst = v.allFinite() ? std::max(worst, (v - target).cwiseAbs().maxCoeff() / scale) : HUGE_VAL;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double t = n == 2 ? double(i) : 0.5 * double(i);
    if (t == 0.0 && motion.uses_eigenbasis() && !motion.is_reframed()) continue;  // A(0) = I
    miss(motion.pose_from(Base::kFirst, t), poses[i]);
  }
  const auto agrees = [&](Base base, double own_time, const Vertices<D>& own,
                          std::initializer_list<double> switches) {
    if (!motion.pose_from(base, own_time)) return;
    miss(motion.pose_from(base, own_time), own);
    for (double t : switches)
      miss(motion.pose_from(base, t), vertices_of<D>(*motion.pose_from(Base::kFirst, t)));
  };
  if (n == 2) {
    agrees(Base::kLast, 1.0, poses[1], {kLateTimes2});
  } else {
    agrees(Base::kLast, 1.0, poses[2], {kLateTimes3});
    agrees(Base::kMiddle, 0.5, poses[1], {kMiddleTimes[0], kMiddleTimes[1]});
  }
  return worst;
}

// The matrix whose function the method takes: G1 = F0^-1 F1, or c = Fm^-1 (F0 + F1) / 2.
template <int D, std::size_t N>
Hom<D> argument_of(const std::array<Hom<D>, N>& f) {
  if constexpr (N == 3) {
    const FrameInverse<D> fm = inverse_of<D>(f[1]);
    return 0.5 * (relative_motion<D>(fm, f[0]) + relative_motion<D>(fm, f[2]));
  } else {
    return relative_motion<D>(f[0], f[1]);
  }
}

// The residual a solve may leave (thresholds::kConditionedResidual): kConditionedResidual eps
// kappa_F kappa_cut, kappa_F the largest cond_F of the poses' edge matrices and kappa_cut the
// largest (1 + |z - a|) / dist(z, cut) over the eigenvalues z of G1 or c (cut (-inf, a]: the
// log's and arccosh's derivatives grow like the inverse distance to it, a turn near a half
// turn or an eigenvalue near -1), both at least 1; never more than kMaxPoseResidual.
template <int D, std::size_t N>
double residual_bound(Method m, const std::array<Hom<D>, N>& frames) {
  double kappa = 1.0;
  for (const Hom<D>& f : frames) kappa = std::max(kappa, frame_condition<D>(f));
  const double cut_end = m == Method::kSam ? 0.0 : -1.0;
  const Spectrum s = linear_spectrum<D>(argument_of<D, N>(frames));
  double kappa_cut = 1.0;
  for (int k = 0; k < s.size; ++k) {
    const cplx z = s.node[k];
    const double to_cut = z.real() > cut_end ? std::abs(z - cut_end) : std::abs(z.imag());
    kappa_cut = std::max(kappa_cut, (1.0 + std::abs(z - cut_end)) / to_cut);
  }
  return std::min(thresholds::kConditionedResidual * thresholds::kEps * kappa * kappa_cut,
                  thresholds::kMaxPoseResidual);
}

// The ratio of the longest to the shortest edge (largest |entry| of an edge) of the frames.
template <int D, std::size_t N>
double size_ratio(const std::array<Hom<D>, N>& frames) {
  double lo = HUGE_VAL, hi = 0.0;
  for (const Hom<D>& f : frames)
    for (int k = 0; k < D; ++k) {
      const double size = f.col(k).cwiseAbs().maxCoeff();
      lo = std::min(lo, size), hi = std::max(hi, size);
    }
  return hi / lo;
}

template <int D, std::size_t N>
Result<ClosedFormMotion<D>> checked_solve(Method m, const std::vector<Vertices<D>>& poses) {
  std::array<const Vertices<D>*, N> pointers;
  for (std::size_t i = 0; i < N; ++i) pointers[i] = &poses.at(i);
  const auto f = frames_of<D, N>(pointers);
  if (!f) return f.failure();
  const double scale = configuration_scale<D>(poses);
  Result<ClosedFormMotion<D>> r = unchecked_solve<D, N>(m, *f, *f);
  if (!r) return r;
  // Most solves pass at the first test; the frame conditions are formed only when needed.
  const double residual = pose_residual<D>(*r, poses, scale);
  if (residual <= thresholds::kPoseResidual * thresholds::kEps) return r;
  // Else the same motion solved in the rigid frame of the first pose, and the closer of the two.
  const double bound = residual_bound<D, N>(m, *f);
  const auto [x, r0] = rigid_frame<D>((*f)[0]);
  std::array<Hom<D>, N> rigid;
  rigid[0] = x;
  for (std::size_t i = 1; i < N; ++i) rigid[i] = right_divided<D>((*f)[i], r0);
  Result<ClosedFormMotion<D>> again = unchecked_solve<D, N>(m, rigid, *f);
  double second = HUGE_VAL;
  if (again) {
    again.value().reframe((*f)[0], r0);
    second = pose_residual<D>(*again, poses, scale);
  }
  if (second < residual && second <= bound) return again;
  if (residual <= bound) return r;  // (false for an infinite residual: its bound is finite)
  if (!std::isfinite(std::min(residual, second)) &&
      size_ratio<D, N>(*f) > thresholds::kRangeSizeRatio)
    return Failure{Reason::kInvalidInput,
                   "the motion overflows double precision at its poses: the poses differ in "
                   "size by more than its range"};
  return missed_poses_failure(std::min(residual, second), bound);
}

}  // namespace

Failure missed_poses_failure(double residual, double bound) {
  std::ostringstream msg;
  msg.precision(3);
  if (!std::isfinite(residual))
    msg << "the computed motion overflows double precision at its poses";
  else
    msg << "the computed motion misses its poses by " << residual << " of their scale";
  msg << ", beyond the " << bound
      << " that their conditioning allows (solved in the first pose's frame and in its "
      << "rigid frame)";
  return Failure{Reason::kIllConditioned, msg.str()};
}

template <int D>
Result<ClosedFormMotion<D>> unchecked_sam(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f = frames_of<D, 2>({&p0, &p1});
  if (!f) return f.failure();
  return sam_of_frames<D>(*f);
}

template <int D>
Result<ClosedFormMotion<D>> unchecked_uam_rest(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f = frames_of<D, 2>({&p0, &p1});
  if (!f) return f.failure();
  return uam_rest_of_frames<D>(*f);
}

template <int D>
Result<ClosedFormMotion<D>> unchecked_uam_mid(const Vertices<D>& p0, const Vertices<D>& pm,
                                              const Vertices<D>& p1) {
  const auto f = frames_of<D, 3>({&p0, &pm, &p1});
  if (!f) return f.failure();
  return uam_mid_of_frames<D>(*f);
}

// invalid-input unless `poses` holds pose_count(m) poses.
std::optional<Failure> wrong_pose_count(Method m, std::size_t count) {
  if (count == static_cast<std::size_t>(pose_count(m))) return std::nullopt;
  return Failure{Reason::kInvalidInput, std::string(method_name(m)) + " takes " +
                                            std::to_string(pose_count(m)) + " poses, not " +
                                            std::to_string(count)};
}

template <int D>
Result<Hom<D>> closed_form_argument(Method m, const std::vector<Vertices<D>>& poses) {
  if (auto fail = wrong_pose_count(m, poses.size())) return *fail;
  if (m == Method::kUamMid) {
    const auto f = frames_of<D, 3>({&poses.at(0), &poses.at(1), &poses.at(2)});
    if (!f) return f.failure();
    return argument_of<D, 3>(*f);
  }
  const auto f = frames_of<D, 2>({&poses.at(0), &poses.at(1)});
  if (!f) return f.failure();
  return argument_of<D, 2>(*f);
}

template <int D>
std::optional<Failure> classify_principal(Method m, const std::vector<Vertices<D>>& poses) {
  const auto argument = closed_form_argument<D>(m, poses);
  if (!argument) return argument.failure();
  const Hom<D>& x = *argument;
  const std::string_view matrix = m == Method::kUamMid ? kCName : kG1Name;
  if (auto fail = out_of_range<D>(x, matrix)) return fail;
  return cut_failure<D>(x, homogeneous_spectrum<D>(x), m == Method::kSam ? 0.0 : -1.0, matrix,
                        m == Method::kSam ? "log" : "arccosh");
}

template <int D>
Result<ClosedFormMotion<D>> solve_principal(Method m, const std::vector<Vertices<D>>& poses) {
  if (auto fail = wrong_pose_count(m, poses.size())) return *fail;
  if (m == Method::kUamMid) return checked_solve<D, 3>(m, poses);
  return checked_solve<D, 2>(m, poses);
}

template <int D>
double closed_form_residual_bound(Method m, const std::vector<Vertices<D>>& poses) {
  if (wrong_pose_count(m, poses.size())) return thresholds::kMaxPoseResidual;
  if (m == Method::kUamMid) {
    const auto f = frames_of<D, 3>({&poses[0], &poses[1], &poses[2]});
    return f ? residual_bound<D, 3>(m, *f) : thresholds::kMaxPoseResidual;
  }
  const auto f = frames_of<D, 2>({&poses[0], &poses[1]});
  return f ? residual_bound<D, 2>(m, *f) : thresholds::kMaxPoseResidual;
}

#define UAM_INSTANTIATE(D)                                                                        \
  template Result<ClosedFormMotion<D>> unchecked_sam<D>(const Vertices<D>&, const Vertices<D>&);  \
  template Result<ClosedFormMotion<D>> unchecked_uam_rest<D>(const Vertices<D>&,                  \
                                                             const Vertices<D>&);                 \
  template Result<ClosedFormMotion<D>> unchecked_uam_mid<D>(                                      \
      const Vertices<D>&, const Vertices<D>&, const Vertices<D>&);                                \
  template Result<ClosedFormMotion<D>> solve_principal<D>(Method,                                 \
                                                          const std::vector<Vertices<D>>&);       \
  template std::optional<Failure> classify_principal<D>(Method, const std::vector<Vertices<D>>&); \
  template double closed_form_residual_bound<D>(Method, const std::vector<Vertices<D>>&);         \
  template Result<Hom<D>> closed_form_argument<D>(Method, const std::vector<Vertices<D>>&);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam
