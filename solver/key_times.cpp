#include "solver/key_times.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "solver/cosh_sinh_series.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace {

template <int D>
struct Residual {
  Hom<D> f, v;  // F(K) and V(K)
  bool ok = false;
};

// F(K) and V(K) at tau (key_times.hpp), from C and S at tau and at 1.
template <int D>
Residual<D> residual(const Hom<D>& k, double tau, const Hom<D>& ga, const Hom<D>& gb) {
  const CoshSinhc<D> at_tau = cosh_sinhc<D>(k, tau), at_one = cosh_sinhc<D>(k, 1.0);
  Eigen::FullPivLU<Hom<D>> lu(at_one.s);
  if (!lu.isInvertible()) return {};
  Residual<D> r;
  r.v = with_last_row<D>((gb - at_one.c) * lu.inverse(), 0.0);
  r.f = with_last_row<D>(at_tau.c + r.v * at_tau.s - ga, 0.0);
  r.ok = r.f.allFinite() && r.v.allFinite();
  return r;
}

// dF(K)[E] = L_C(tau)[E] + V L_S(tau)[E] - (L_C(1)[E] + V L_S(1)[E]) S(1)^-1 S(tau), for each
// unit E in K's top rows: the Jacobian of F in the unknowns.
template <int D>
Eigen::Matrix<double, kUnknowns(D), kUnknowns(D)> jacobian(const Hom<D>& k, double tau,
                                                           const Hom<D>& v) {
  const CoshSinhc<D> at_tau = cosh_sinhc_derivatives<D>(k, tau),
                     at_one = cosh_sinhc_derivatives<D>(k, 1.0);
  const Hom<D> carry = at_one.s.fullPivLu().solve(at_tau.s);
  Eigen::Matrix<double, kUnknowns(D), kUnknowns(D)> j;
  for (int col = 0; col < kUnknowns(D); ++col) {
    const std::size_t i = static_cast<std::size_t>(col);
    j.col(col) =
        unknowns_of<D>(at_tau.dc[i] + v * at_tau.ds[i] - (at_one.dc[i] + v * at_one.ds[i]) * carry);
  }
  return j;
}

// Newton's method for F(K) = 0 at tau from `start`: K when max |F| falls within
// kKeyTimeNewtonTolerance eps of the poses' relative motions, or nothing.
template <int D>
std::optional<Hom<D>> newton(Hom<D> k, double tau, const Hom<D>& ga, const Hom<D>& gb) {
  const double size = std::max({1.0, ga.cwiseAbs().maxCoeff(), gb.cwiseAbs().maxCoeff()});
  const double tolerance = thresholds::kKeyTimeNewtonTolerance * thresholds::kEps * size;
  for (int step = 0; step < thresholds::kKeyTimeNewtonSteps; ++step) {
    const Residual<D> r = residual<D>(k, tau, ga, gb);
    if (!r.ok) return std::nullopt;
    if (r.f.cwiseAbs().maxCoeff() <= tolerance) return k;
    const auto lu = jacobian<D>(k, tau, r.v).fullPivLu();
    if (!lu.isInvertible()) return std::nullopt;
    const Hom<D> update = matrix_of<D>(lu.solve(unknowns_of<D>(r.f)));
    k -= update;
    if (!k.allFinite()) return std::nullopt;
    // An update at the rounding of K: F is then at the rounding of its evaluation.
    if (update.cwiseAbs().maxCoeff() <=
        thresholds::kKeyTimeUpdateTolerance * thresholds::kEps * (1.0 + k.cwiseAbs().maxCoeff()))
      return k;
  }
  return std::nullopt;
}

// Where a continuation is: the intermediate key time and relative pose Ga.
template <int D>
struct Stop {
  double tau;
  Hom<D> ga;
};

// K at the end (p = 1) of a path p -> stop(p) from K = start at p = 0, by Newton's method at
// each step; steps grow by kKeyTimeStepGrowth after a success and halve after a failure, and
// each starts from the secant predictor through the last two solutions. Nothing, with the p
// reached in *reached, where the steps fall below kKeyTimeMinStep or number kKeyTimeMaxSteps.
template <int D, class Path>
std::optional<Hom<D>> continue_path(const Hom<D>& start, Path stop, const Hom<D>& gb,
                                    double* reached) {
  Hom<D> k = start, previous_k = start;
  double at = 0.0, previous_at = 0.0, step = 1.0;
  for (int taken = 0; at != 1.0; ++taken) {
    if (taken == thresholds::kKeyTimeMaxSteps) {
      *reached = at;
      return std::nullopt;
    }
    const double next = 1.0 - at <= step ? 1.0 : at + step;
    const Stop<D> s = stop(next);
    const Hom<D> predicted =
        at == previous_at ? k : Hom<D>(k + (k - previous_k) * ((next - at) / (at - previous_at)));
    auto solved = newton<D>(predicted, s.tau, s.ga, gb);
    if (!solved && at != previous_at) solved = newton<D>(k, s.tau, s.ga, gb);
    if (solved) {
      previous_k = k, previous_at = at;
      k = *solved, at = next;
      step *= thresholds::kKeyTimeStepGrowth;
      continue;
    }
    step *= 0.5;
    if (step < thresholds::kKeyTimeMinStep) {
      *reached = at;
      return std::nullopt;
    }
  }
  *reached = 1.0;
  return k;
}

// The largest vertex miss at s = 0, tau, 1, relative to the configuration's scale.
template <int D>
double pose_miss(const ClosedFormMotion<D>& m, const std::vector<Vertices<D>>& poses, double tau) {
  const double scale = configuration_scale<D>(poses);
  const double s[] = {0.0, tau, 1.0};
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Vertices<D> v = m.vertices(s[i]);
    if (!v.allFinite()) return HUGE_VAL;
    worst = std::max(worst, (v - poses[static_cast<std::size_t>(i)]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace

template <int D>
Result<ClosedFormMotion<D>> solve_uam_at_tau(const std::vector<Vertices<D>>& poses, double tau) {
  if (poses.size() != 3)
    return Failure{Reason::kInvalidInput,
                   "uam-mid takes 3 poses, not " + std::to_string(poses.size())};
  if (!(tau > 0.0 && tau < 1.0))
    return Failure{Reason::kInvalidInput,
                   "the intermediate key time must lie strictly between the others"};
  Result<ClosedFormMotion<D>> half = solve_closed_form<D>(Method::kUamMid, poses);
  if (tau == 0.5) return half;
  std::array<Hom<D>, 3> frames;
  for (std::size_t i = 0; i < 3; ++i) {
    auto f = world_from_local<D>(
        poses[i], i == 1 ? "pose 1 (the intermediate pose)" : (i == 0 ? "pose 0" : "pose 2"));
    if (!f) return f.failure();
    frames[i] = *f;
  }
  const FrameInverse<D> inv0 = inverse_of<D>(frames[0]);
  const Hom<D> ga = relative_motion<D>(inv0, frames[1]), gb = relative_motion<D>(inv0, frames[2]);

  // The motion of K, with V and F taken from the closed form's own C and S; then Newton steps
  // on that F (the series and the closed form round differently, by up to hundreds of eps),
  // keeping the K whose motion misses its poses least.
  auto motion_of = [&](const Hom<D>& kk, Hom<D>* f) -> std::optional<ClosedFormMotion<D>> {
    const ClosedFormMotion<D> unit =
        ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), kk, Hom<D>::Zero());
    const Eigen::FullPivLU<Hom<D>> s1(unit.sinhc_part(1.0));
    if (!s1.isInvertible()) return std::nullopt;
    const Hom<D> v = with_last_row<D>((gb - unit.cosh_part(1.0)) * s1.inverse(), 0.0);
    *f = with_last_row<D>(unit.cosh_part(tau) + v * unit.sinhc_part(tau) - ga, 0.0);
    if (!v.allFinite() || !f->allFinite()) return std::nullopt;
    return ClosedFormMotion<D>::accelerated(frames[0], kk, v);
  };
  struct Polished {
    std::optional<ClosedFormMotion<D>> motion;
    double miss = HUGE_VAL;
  };
  auto polish = [&](const Hom<D>& k) {
    Hom<D> f, best_k = k;
    Polished p{motion_of(k, &f)};
    if (p.motion) p.miss = pose_miss<D>(*p.motion, poses, tau);
    for (int step = 0; step < thresholds::kKeyTimePolishSteps && p.motion &&
                       p.miss > thresholds::kPoseResidual * thresholds::kEps;
         ++step) {
      const Residual<D> r = residual<D>(best_k, tau, ga, gb);
      if (!r.ok) break;
      const auto lu = jacobian<D>(best_k, tau, r.v).fullPivLu();
      if (!lu.isInvertible()) break;
      const Hom<D> polished = best_k - matrix_of<D>(lu.solve(unknowns_of<D>(f)));
      Hom<D> polished_f;
      auto candidate = motion_of(polished, &polished_f);
      if (!candidate) break;
      const double candidate_miss = pose_miss<D>(*candidate, poses, tau);
      if (!(candidate_miss < p.miss)) break;
      p.motion = std::move(candidate), p.miss = candidate_miss, best_k = polished, f = polished_f;
    }
    return p;
  };

  // The branches tried, in order (docs/math.md, "Key times"): from the closed form at
  // tau = 1/2 along tau, then along the intermediate pose at tau from that motion's own pose
  // there to Ga; then, along the intermediate pose likewise, from the UAM from rest and from the
  // SAM through the first and last poses (which need no tau = 1/2 motion to exist). The first
  // branch whose motion meets the poses within kPoseResidual eps is returned; where none does
  // (a branch of large K, whose evaluation rounds above it), the one that meets them best.
  std::ostringstream tried;
  Polished best;
  bool reached_any = false;
  const auto take = [&](const std::optional<Hom<D>>& k) {
    if (!k) return;
    reached_any = true;
    Polished p = polish(*k);
    if (p.motion && p.miss < best.miss) best = std::move(p);
  };
  const auto done = [&] { return best.miss <= thresholds::kPoseResidual * thresholds::kEps; };
  auto along_pose = [&](const ClosedFormMotion<D>& from, const char* name) {
    if (done()) return;
    const Hom<D> on_it = from.relative_pose(tau);
    double reached = 0.0;
    const auto k = continue_path<D>(
        from.local_acceleration(),
        [&](double p) {
          return Stop<D>{tau, Hom<D>((1.0 - p) * on_it + p * ga)};
        },
        gb, &reached);
    if (!k)
      tried << "; from the " << name << " along the intermediate pose, to " << reached
            << " of the way";
    take(k);
  };
  if (half) {
    double reached = 0.0;
    const auto k = continue_path<D>(
        half->local_acceleration(),
        [&](double p) {
          return Stop<D>{0.5 + p * (tau - 0.5), ga};
        },
        gb, &reached);
    if (!k)
      tried << "; from the closed form at tau = 1/2 along tau, to tau = "
            << 0.5 + reached * (tau - 0.5);
    take(k);
    along_pose(*half, "closed form at tau = 1/2");
  } else {
    tried << "; none from tau = 1/2 (" << half.failure().message << ")";
  }
  const std::vector<Vertices<D>> ends = {poses[0], poses[2]};
  for (const auto& [method, name] :
       {std::pair{Method::kUamRest, "UAM from rest through the first and last poses"},
        std::pair{Method::kSam, "SAM through the first and last poses"}}) {
    if (done()) break;
    const auto start = solve_closed_form<D>(method, ends);
    if (start)
      along_pose(*start, name);
    else
      tried << "; none from the " << name << " (it does not exist)";
  }
  if (!reached_any) {
    std::ostringstream msg;
    msg << "no real UAM meets the poses at tau = " << tau
        << " on the branches continued from known motions (Newton's method finds no solution"
        << " beyond where each ends, where two real solutions meet)" << tried.str();
    return Failure{Reason::kNoRealSolution, msg.str()};
  }
  if (!best.motion)
    return Failure{
        Reason::kIllConditioned,
        "the UAM found has a singular S(1) = sinh(sqrt K) / sqrt K: its initial velocity "
        "is not determined by its poses"};
  const double bound = newton_pose_bound<D>(std::vector<Hom<D>>(frames.begin(), frames.end()));
  if (best.miss <= bound) return *best.motion;
  std::ostringstream msg;
  msg.precision(3);
  msg << "the UAM found at tau = " << tau << " misses its poses by " << best.miss
      << " of their scale, beyond the " << bound << " their conditioning allows";
  return Failure{Reason::kIllConditioned, msg.str()};
}

template Result<ClosedFormMotion<2>> solve_uam_at_tau<2>(const std::vector<Vertices<2>>&, double);
template Result<ClosedFormMotion<3>> solve_uam_at_tau<3>(const std::vector<Vertices<3>>&, double);

}  // namespace uam
