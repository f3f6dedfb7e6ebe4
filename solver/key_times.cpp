#include "solver/key_times.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <ostream>
#include <queue>
#include <random>
#include <sstream>

#include "solver/branches.hpp"
#include "solver/cosh_sinh_series.hpp"
#include "solver/key_time_spectrum.hpp"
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
// kKeyTimeNewtonTolerance eps of the poses' relative motions, or nothing. Nothing also as soon as
// max |F| rises above kKeyTimeNewtonGrowth times the least it has reached, while above
// kKeyTimeNewtonStallFloor of them: the start lay outside the basin of the root the path is on
// (the continuation then halves its step), and an iteration that wanders may end on another.
template <int D>
std::optional<Hom<D>> newton(Hom<D> k, double tau, const Hom<D>& ga, const Hom<D>& gb) {
  const double size = std::max({1.0, ga.cwiseAbs().maxCoeff(), gb.cwiseAbs().maxCoeff()});
  const double tolerance = thresholds::kKeyTimeNewtonTolerance * thresholds::kEps * size;
  const double stall_floor = thresholds::kKeyTimeNewtonStallFloor * size;
  double least = HUGE_VAL;
  for (int step = 0; step < thresholds::kKeyTimeNewtonSteps; ++step) {
    const Residual<D> r = residual<D>(k, tau, ga, gb);
    if (!r.ok) return std::nullopt;
    const double miss = r.f.cwiseAbs().maxCoeff();
    if (miss <= tolerance) return k;
    if (miss > stall_floor && miss > thresholds::kKeyTimeNewtonGrowth * least) return std::nullopt;
    least = std::min(least, miss);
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

// The search at one tau (docs/math.md, "Key times"): Newton continuation of K from a seed motion
// to the poses at s = 0, tau, 1, along tau (from a motion through the poses at tau = 1/2) or
// along the intermediate pose at tau (from any motion through the first and last poses: its own
// pose there moved to Ga), then polished on the closed form's own C and S.
template <int D>
class KeyTimeSearch {
 public:
  struct Found {
    std::optional<ClosedFormMotion<D>> motion;
    double miss = HUGE_VAL;
    /// The pose residual it is held to beyond the poses' own bound (0: none): that of an
    /// eigenbasis of condition kappa, kConditionedResidual eps kappa^2 (branches.hpp).
    double bound = 0.0;
    /// Whether it meets its poses within the larger of `poses_bound` and its own bound.
    bool admitted(double poses_bound) const { return miss <= std::max(poses_bound, bound); }
  };

  KeyTimeSearch(const std::vector<Vertices<D>>& poses, const std::array<Hom<D>, 3>& frames,
                double tau)
      : poses_(poses), frames_(frames), tau_(tau) {
    const FrameInverse<D> inv0 = inverse_of<D>(frames[0]);
    ga_ = relative_motion<D>(inv0, frames[1]);
    gb_ = relative_motion<D>(inv0, frames[2]);
  }

  /// From the motion through the poses at tau = 1/2 with local acceleration `k`, along tau.
  std::optional<Found> along_tau(const Hom<D>& k, std::ostream& tried, const char* name) const {
    double reached = 0.0;
    const auto end = continue_path<D>(
        k,
        [&](double p) {
          return Stop<D>{0.5 + p * (tau_ - 0.5), ga_};
        },
        gb_, &reached);
    if (!end) {
      tried << "; from the " << name << " along tau, to tau = " << 0.5 + reached * (tau_ - 0.5);
      return std::nullopt;
    }
    return polish(*end);
  }

  /// From `from` (through the first and last poses), along the intermediate pose at tau.
  std::optional<Found> along_pose(const ClosedFormMotion<D>& from, std::ostream& tried,
                                  const char* name) const {
    const Hom<D> on_it = from.relative_pose(tau_);
    double reached = 0.0;
    const auto end = continue_path<D>(
        from.local_acceleration(),
        [&](double p) {
          return Stop<D>{tau_, Hom<D>((1.0 - p) * on_it + p * ga_)};
        },
        gb_, &reached);
    if (!end) {
      tried << "; from the " << name << " along the intermediate pose, to " << reached
            << " of the way";
      return std::nullopt;
    }
    return polish(*end);
  }

  /// From the UAM with local acceleration k through the first and last poses (through_ends),
  /// along the intermediate pose; nothing where S(1) is singular.
  std::optional<Found> along_pose_from(const Hom<D>& k, std::ostream& tried,
                                       const char* name) const {
    const auto from = through_ends(k);
    if (!from) return std::nullopt;
    return along_pose(*from, tried, name);
  }

  /// From K with its linear block from the spectrum (key_time_spectrum.hpp): Newton's method on
  /// the closed form's F at tau itself (F is affine in K's translation column, so one step finds
  /// it, and the linear block is a root already).
  Found at_tau(const Hom<D>& k, double condition) const {
    Found f = polish(k, thresholds::kKeyTimeSpectrumPolishSteps);
    f.bound = basis_pose_bound(condition);
    return f;
  }

  /// The UAM with local acceleration k through the first and last poses, V = (Gb - C(1))
  /// S(1)^-1, relative to the first; nothing where S(1) is singular.
  std::optional<ClosedFormMotion<D>> through_ends(const Hom<D>& k) const {
    const ClosedFormMotion<D> unit =
        ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), k, Hom<D>::Zero());
    const Eigen::FullPivLU<Hom<D>> s1(unit.sinhc_part(1.0));
    if (!s1.isInvertible()) return std::nullopt;
    const Hom<D> v = with_last_row<D>((gb_ - unit.cosh_part(1.0)) * s1.inverse(), 0.0);
    if (!v.allFinite()) return std::nullopt;
    return ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), k, v);
  }

  /// The roots of det T for these poses (key_time_spectrum.hpp) within `max_turn`.
  KeyTimeSpectrum<D> spectrum(double max_turn) const {
    return key_time_spectrum<D>(ga_.template topLeftCorner<D, D>(),
                                gb_.template topLeftCorner<D, D>(), tau_, max_turn);
  }

  double tau() const { return tau_; }
  /// The last pose relative to the first, Gb.
  const Hom<D>& last_pose() const { return gb_; }

 private:
  // The motion of K, with V and F taken from the closed form's own C and S.
  std::optional<ClosedFormMotion<D>> motion_of(const Hom<D>& kk, Hom<D>* f) const {
    const ClosedFormMotion<D> unit =
        ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), kk, Hom<D>::Zero());
    const Eigen::FullPivLU<Hom<D>> s1(unit.sinhc_part(1.0));
    if (!s1.isInvertible()) return std::nullopt;
    const Hom<D> v = with_last_row<D>((gb_ - unit.cosh_part(1.0)) * s1.inverse(), 0.0);
    *f = with_last_row<D>(unit.cosh_part(tau_) + v * unit.sinhc_part(tau_) - ga_, 0.0);
    if (!v.allFinite() || !f->allFinite()) return std::nullopt;
    return ClosedFormMotion<D>::accelerated(frames_[0], kk, v);
  }

  // Newton steps on the closed form's F (the series and the closed form round differently, by
  // up to hundreds of eps), keeping the K whose motion misses its poses least.
  Found polish(const Hom<D>& k, int steps = thresholds::kKeyTimePolishSteps) const {
    Hom<D> f, best_k = k;
    Found p{motion_of(k, &f)};
    const std::vector<double> times = {0.0, tau_, 1.0};
    if (p.motion) p.miss = pose_miss<D>(*p.motion, poses_, times);
    for (int step = 0;
         step < steps && p.motion && p.miss > thresholds::kPoseResidual * thresholds::kEps;
         ++step) {
      const Residual<D> r = residual<D>(best_k, tau_, ga_, gb_);
      if (!r.ok) break;
      const auto lu = jacobian<D>(best_k, tau_, r.v).fullPivLu();
      if (!lu.isInvertible()) break;
      const Hom<D> polished = best_k - matrix_of<D>(lu.solve(unknowns_of<D>(f)));
      Hom<D> polished_f;
      auto candidate = motion_of(polished, &polished_f);
      if (!candidate) break;
      const double candidate_miss = pose_miss<D>(*candidate, poses_, times);
      if (!(candidate_miss < p.miss)) break;
      p.motion = std::move(candidate), p.miss = candidate_miss, best_k = polished, f = polished_f;
    }
    return p;
  }

  const std::vector<Vertices<D>>& poses_;
  std::array<Hom<D>, 3> frames_;
  double tau_;
  Hom<D> ga_, gb_;
};

// The checks both entry points share, and the frames; or the failure.
template <int D>
Result<std::array<Hom<D>, 3>> key_time_frames(const std::vector<Vertices<D>>& poses, double tau) {
  if (poses.size() != 3)
    return Failure{Reason::kInvalidInput,
                   "uam-mid takes 3 poses, not " + std::to_string(poses.size())};
  if (!(tau > 0.0 && tau < 1.0))
    return Failure{Reason::kInvalidInput,
                   "the intermediate key time must lie strictly between the others"};
  std::array<Hom<D>, 3> frames;
  for (std::size_t i = 0; i < 3; ++i) {
    auto f = world_from_local<D>(
        poses[i], i == 1 ? "pose 1 (the intermediate pose)" : (i == 0 ? "pose 0" : "pose 2"));
    if (!f) return f.failure();
    frames[i] = *f;
  }
  return frames;
}

// The answer for the best motion found (or the failure naming what was searched).
template <int D>
Result<ClosedFormMotion<D>> checked(const typename KeyTimeSearch<D>::Found& best, bool reached_any,
                                    double tau, const std::array<Hom<D>, 3>& frames,
                                    const std::string& searched) {
  if (!reached_any) {
    std::ostringstream msg;
    msg << "no real UAM was found through the poses at tau = " << tau
        << " (Newton continuation ends where two real solutions meet and leave the reals, and "
           "no proof rules out a real UAM off the branches searched)"
        << searched;
    return Failure{Reason::kNotFound, msg.str()};
  }
  if (!best.motion)
    return Failure{
        Reason::kIllConditioned,
        "the UAM found has a singular S(1) = sinh(sqrt K) / sqrt K: its initial velocity "
        "is not determined by its poses"};
  const double bound =
      std::max(best.bound, newton_pose_bound<D>(std::vector<Hom<D>>(frames.begin(), frames.end())));
  if (best.miss <= bound) return *best.motion;
  std::ostringstream msg;
  msg.precision(3);
  msg << "the UAM found at tau = " << tau << " misses its poses by " << best.miss
      << " of their scale, beyond the " << bound << " their conditioning allows";
  return Failure{Reason::kIllConditioned, msg.str()};
}

// Every UAM whose K has its eigenvalues within the default branch bound (|Im sqrt K| <=
// 2 (pi + kBranchBound), the turns the tau = 1/2 listing reaches) and an eigenbasis of condition
// at most kKeyTimeMaxBasisCondition, from the spectrum (key_time_spectrum.hpp). Whether that list
// is complete: every root the argument principle counts was found (the K on worse bases are
// outside it, as those beyond the bound are, and are counted in `tried`).
//
// With `least_within` (solve_uam_at_tau: only the least measure among the motions within that
// pose bound is wanted, least_measure), the choices of roots are taken best first by lower bounds
// on their motions' measure, each made tighter only when it comes up: the largest of the
// eigenpairs' own (eigenpair_acceleration_energy: no block built), then the block's
// linear_acceleration_energy in its eigenbasis over every kKeyTimeCoarseEnergyStride-th node,
// then over all; a block is polished when its tightest bound comes up, and the search ends once
// the least bound left exceeds the least measure found within the pose bound: the others cannot
// have a lesser one. The polish leaves K's linear block a root at its rounding, and V's linear
// block is then (Gb_l - C_l(1)) S_l(1)^-1 (the functions of a homogeneous K are block triangular).
template <int D, class Take>
bool spectrum_branches(const KeyTimeSearch<D>& search, std::ostream& tried, Take take,
                       std::optional<double> least_within = std::nullopt) {
  const KeyTimeSpectrum<D> spectrum =
      search.spectrum(2.0 * (std::numbers::pi + thresholds::kBranchBound));
  const auto k_of = [](const KeyTimeBlock<D>& block) {
    Hom<D> k = Hom<D>::Zero();
    k.template topLeftCorner<D, D>() = block.k;
    return k;
  };
  int skipped = 0;
  std::size_t built = 0, not_built = 0;
  if (!least_within) {
    const std::vector<KeyTimeBlock<D>> blocks =
        key_time_linear_blocks<D>(spectrum, thresholds::kKeyTimeMaxBasisCondition, &skipped);
    built = blocks.size();
    for (const KeyTimeBlock<D>& block : blocks) take(search.at_tau(k_of(block), block.condition));
  } else {
    const Linear<D> gb = search.last_pose().template topLeftCorner<D, D>();
    std::vector<double> root_bound;
    root_bound.reserve(spectrum.roots.size());
    for (const KeyTimeRoot<D>& r : spectrum.roots)
      root_bound.push_back(eigenpair_acceleration_energy<D>(r.p, r.lambda, gb));
    const std::vector<KeyTimeRootChoice<D>> choices = key_time_root_choices<D>(spectrum);
    // A choice with its tightest bound so far: from its eigenpairs (stage 0), its block's
    // coarse (1) or full (2) quadrature; `block` indexes `blocks` from stage 1 on.
    struct Candidate {
      double bound;
      int stage;
      std::size_t choice, block;
    };
    const auto later = [](const Candidate& a, const Candidate& b) {
      return a.bound != b.bound ? a.bound > b.bound : a.choice > b.choice;
    };
    std::vector<Candidate> candidates;
    candidates.reserve(choices.size());
    for (std::size_t c = 0; c < choices.size(); ++c) {
      double bound = 0.0;
      for (int i : choices[c])
        if (i >= 0) bound = std::max(bound, root_bound[std::size_t(i)]);
      candidates.push_back({bound, 0, c, 0});
    }
    std::priority_queue<Candidate, std::vector<Candidate>, decltype(later)> queue(
        later, std::move(candidates));
    std::vector<KeyTimeBlock<D>> blocks;
    const double keep = 1.0 - thresholds::kKeyTimeEnergyBoundMargin;
    double least = HUGE_VAL;
    while (!queue.empty() && !(queue.top().bound * keep > least)) {
      Candidate next = queue.top();
      queue.pop();
      if (next.stage == 0) {
        auto block = key_time_linear_block<D>(spectrum, choices[next.choice],
                                              thresholds::kKeyTimeMaxBasisCondition);
        if (!block) {
          ++skipped;
          continue;
        }
        next.block = blocks.size();
        blocks.push_back(std::move(*block));
      }
      if (next.stage < 2) {
        const KeyTimeBlock<D>& b = blocks[next.block];
        const int every = next.stage == 0 ? thresholds::kKeyTimeCoarseEnergyStride : 1;
        next.bound = std::max(next.bound, linear_acceleration_energy<D>(b.basis, b.basis_inverse,
                                                                        b.eigenvalues, gb, every));
        ++next.stage;
        queue.push(next);
        continue;
      }
      const KeyTimeBlock<D>& b = blocks[next.block];
      const auto found = search.at_tau(k_of(b), b.condition);
      if (found.motion && found.admitted(*least_within))
        least = std::min(least, acceleration_energy<D>(*found.motion));
      take(found);
    }
    built = blocks.size();
    not_built = choices.size() - built - std::size_t(skipped);
  }
  tried << "; the spectrum: " << spectrum.found << " of the " << spectrum.count
        << " roots of det T (argument principle) with 0 <= Re sqrt K <= " << spectrum.max_stretch
        << ", |Im sqrt K| <= " << spectrum.max_turn << " found";
  if (spectrum.undetermined > 0)
    tried << " (" << spectrum.undetermined << " at sinh(sqrt K) = 0, whose velocity is free)";
  tried << ", " << built << " real K built on them";
  if (not_built > 0)
    tried << " (" << not_built
          << " more choices of roots not built: their eigenpairs bound the measure above the "
             "least)";
  if (skipped > 0)
    tried << ", " << skipped << " more on eigenbases of condition above "
          << thresholds::kKeyTimeMaxBasisCondition << " not listed";
  return spectrum.count >= 0 && spectrum.found >= spectrum.count;
}

// The seeds off the principal branch: every UAM from the spectrum; where that is not complete,
// also every other real UAM through the poses at tau = 1/2 (continued along tau, then along the
// pose) and every other UAM from rest through the first and last poses (along the pose), within
// the default branch bound (branches.hpp), and the seeds below.
template <int D, class Take>
void other_branches(const KeyTimeSearch<D>& search, const std::vector<Vertices<D>>& poses,
                    std::ostream& tried, Take take, bool* complete,
                    std::optional<double> least_within) {
  *complete = spectrum_branches<D>(search, tried, take, least_within);
  if (*complete) return;
  const auto half = solve_all_closed_form<D>(Method::kUamMid, poses);
  if (half) {
    for (const BranchMotion<D>& b : half->motions) {
      if (on_principal_branch(b)) continue;
      if (!take(search.along_tau(b.motion.local_acceleration(), tried,
                                 "real UAM of another branch at tau = 1/2")))
        take(search.along_pose(b.motion, tried, "real UAM of another branch at tau = 1/2"));
    }
    tried << "; " << half->motions.size() << " real UAM(s) at tau = 1/2 (" << half->searched << ")";
  }
  const std::vector<Vertices<D>> ends = {poses[0], poses[2]};
  const auto rest = solve_all_closed_form<D>(Method::kUamRest, ends);
  if (rest)
    for (const BranchMotion<D>& b : rest->motions) {
      if (on_principal_branch(b)) continue;
      take(search.along_pose(b.motion, tried, "UAM from rest (any branch) through the ends"));
    }
  // The UAMs from rest through the first pose at 0 and the intermediate one at tau, every branch
  // (K = arccosh(Ga)^2 / tau^2: as many turns by tau as the poses ask), with V refitted to the
  // last pose, along the intermediate pose.
  const auto rest_to_tau = solve_all_closed_form<D>(Method::kUamRest, {poses[0], poses[1]});
  if (rest_to_tau)
    for (const BranchMotion<D>& b : rest_to_tau->motions)
      take(search.along_pose_from(b.motion.local_acceleration() / (search.tau() * search.tau()),
                                  tried, "UAM from rest through the first two poses (any branch)"));
  // Seeds that need no closed form: the UAMs through the ends with K = 0 (A = I + t (Gb - I))
  // and with thresholds::kKeyTimeRandomSeeds fixed pseudo-random K (entries N(0, s^2), s
  // cycling through 0.5, 1, 2: local accelerations of the sizes a configuration of unit size
  // has), each continued along the intermediate pose.
  take(search.along_pose_from(Hom<D>::Zero(), tried, "UAM through the ends with K = 0"));
  std::mt19937_64 rng(thresholds::kKeyTimeSeedOfSeeds);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int seed = 0; seed < thresholds::kKeyTimeRandomSeeds; ++seed) {
    const double size = 0.5 * double(1 << (seed % 3));
    Hom<D> k = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) k(r, c) = size * normal(rng);
    take(search.along_pose_from(k, tried, "UAM through the ends with a pseudo-random K"));
  }
}

// What the paths from known motions reached, in the order tried (docs/math.md, "Key times"):
// from the closed form at tau = 1/2 along tau, then along the intermediate pose at tau from that
// motion's own pose there to Ga; then, along the intermediate pose likewise, from the UAM from
// rest and from the SAM through the first and last poses (which need no tau = 1/2 motion to
// exist). Unless `every_path`, the paths stop at the first motion that meets the poses within
// kPoseResidual eps.
template <int D>
struct Reached {
  std::vector<typename KeyTimeSearch<D>::Found> found;  // the motions, in the order reached
  bool any = false;                                     // some path reached tau
  bool complete = false;  // the spectrum's list is complete (other_paths)
};

template <int D>
Reached<D> principal_paths(const KeyTimeSearch<D>& search, const std::vector<Vertices<D>>& poses,
                           const Result<ClosedFormMotion<D>>& half, bool every_path,
                           std::ostream& tried) {
  Reached<D> r;
  const auto met = [](const typename KeyTimeSearch<D>::Found& f) {
    return f.miss <= thresholds::kPoseResidual * thresholds::kEps;
  };
  const auto done = [&] { return !every_path && !r.found.empty() && met(r.found.back()); };
  const auto take = [&](const std::optional<typename KeyTimeSearch<D>::Found>& f) {
    if (!f) return;
    r.any = true;
    if (f->motion) r.found.push_back(*f);
  };
  if (half) {
    take(search.along_tau(half->local_acceleration(), tried, "closed form at tau = 1/2"));
    if (!done()) take(search.along_pose(*half, tried, "closed form at tau = 1/2"));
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
      take(search.along_pose(*start, tried, name));
    else
      tried << "; none from the " << name << " (it does not exist)";
  }
  return r;
}

// The answer of the paths above: the first motion that meets the poses within kPoseResidual eps,
// else (a branch of large K, whose evaluation rounds above it) the one that meets them best.
template <int D>
typename KeyTimeSearch<D>::Found first_meeting(const Reached<D>& r) {
  typename KeyTimeSearch<D>::Found best;
  for (const auto& f : r.found) {
    if (f.miss < best.miss) best = f;
    if (best.miss <= thresholds::kPoseResidual * thresholds::kEps) break;
  }
  return best;
}

// Of motions from the other branches: the least measure among those within `bound`, else the one
// that meets the poses best.
template <int D>
typename KeyTimeSearch<D>::Found least_measure(
    const std::vector<typename KeyTimeSearch<D>::Found>& found, double bound) {
  typename KeyTimeSearch<D>::Found best;
  double least = HUGE_VAL;
  for (const auto& f : found) {
    if (!f.admitted(bound)) continue;
    const double measure = acceleration_energy<D>(*f.motion);
    if (measure < least) least = measure, best = f;
  }
  if (!best.motion)
    for (const auto& f : found)
      if (f.miss < best.miss) best = f;
  return best;
}

// The motions continued from every other branch (other_branches), and whether any reached tau;
// with `least_within`, only those that may have the least measure among the motions within
// that pose bound (spectrum_branches).
template <int D>
Reached<D> other_paths(const KeyTimeSearch<D>& search, const std::vector<Vertices<D>>& poses,
                       std::ostream& tried, std::optional<double> least_within = std::nullopt) {
  Reached<D> r;
  other_branches<D>(
      search, poses, tried,
      [&](const std::optional<typename KeyTimeSearch<D>::Found>& f) {
        if (!f) return false;
        r.any = true;
        if (f->motion) r.found.push_back(*f);
        return true;
      },
      &r.complete, least_within);
  return r;
}

}  // namespace

template <int D>
Result<ClosedFormMotion<D>> solve_uam_at_tau(const std::vector<Vertices<D>>& poses, double tau) {
  const auto frames = key_time_frames<D>(poses, tau);
  if (!frames) return frames.failure();
  Result<ClosedFormMotion<D>> half = solve_closed_form<D>(Method::kUamMid, poses);
  if (tau == 0.5) return half;
  const KeyTimeSearch<D> search(poses, *frames, tau);
  std::ostringstream tried;
  const Reached<D> known = principal_paths<D>(search, poses, half, false, tried);
  if (known.any) return checked<D>(first_meeting<D>(known), true, tau, *frames, tried.str());
  // Where no path from a known motion reaches tau: the least measure of those from every other
  // branch (docs/math.md, "Key times").
  const double bound = newton_pose_bound<D>(std::vector<Hom<D>>(frames->begin(), frames->end()));
  const Reached<D> others = other_paths<D>(search, poses, tried, bound);
  return checked<D>(least_measure<D>(others.found, bound), others.any, tau, *frames, tried.str());
}

template <int D>
Result<BranchSet<D>> solve_all_uam_at_tau(const std::vector<Vertices<D>>& poses, double tau) {
  const auto frames = key_time_frames<D>(poses, tau);
  if (!frames) return frames.failure();
  if (tau == 0.5) return solve_all_closed_form<D>(Method::kUamMid, poses);
  const Result<ClosedFormMotion<D>> half = solve_closed_form<D>(Method::kUamMid, poses);
  const KeyTimeSearch<D> search(poses, *frames, tau);
  const double bound = newton_pose_bound<D>(std::vector<Hom<D>>(frames->begin(), frames->end()));
  std::ostringstream tried;
  // Every path once: those from known motions to the end (their first meeting motion is
  // solve_uam_at_tau's answer, as if they had stopped there), then those from every other branch.
  const Reached<D> known = principal_paths<D>(search, poses, half, true, tried);
  const Reached<D> others = other_paths<D>(search, poses, tried);
  const Result<ClosedFormMotion<D>> chosen =
      known.any ? checked<D>(first_meeting<D>(known), true, tau, *frames, tried.str())
                : checked<D>(least_measure<D>(others.found, bound), others.any, tau, *frames,
                             tried.str());
  if (!chosen && chosen.failure().reason != Reason::kNotFound &&
      chosen.failure().reason != Reason::kIllConditioned)
    return chosen.failure();
  BranchSet<D> out;
  out.miss_bound = bound;
  int rejected = 0;
  // A motion found is new unless its K is within kBranchSameK of one listed.
  const auto add = [&](const ClosedFormMotion<D>& m, bool is_default) {
    const Hom<D>& k = m.local_acceleration();
    for (BranchMotion<D>& b : out.motions) {
      const Hom<D>& other = b.motion.local_acceleration();
      if ((k - other).cwiseAbs().maxCoeff() <=
          thresholds::kBranchSameK *
              (1.0 + std::max(k.cwiseAbs().maxCoeff(), other.cwiseAbs().maxCoeff()))) {
        if (is_default) b.is_default = true, b.motion = m;
        return;
      }
    }
    BranchMotion<D> b{m, {}, {}, {}, acceleration_energy<D>(m), is_default, 0, {}};
    out.motions.push_back(std::move(b));
  };
  if (chosen) add(*chosen, true);
  for (const Reached<D>* r : {&known, &others})
    for (const auto& f : r->found) {
      if (f.admitted(bound)) {
        add(*f.motion, false);
        out.miss_bound = std::max(out.miss_bound, f.bound);
      } else {
        ++rejected;
      }
    }
  if (out.motions.empty()) {
    if (!chosen) return chosen.failure();
    return Failure{Reason::kNotFound, "no real UAM was found through the poses at tau = " +
                                          std::to_string(tau) + tried.str()};
  }
  std::stable_sort(out.motions.begin(), out.motions.end(),
                   [](const auto& a, const auto& b) { return a.measure < b.measure; });
  if (std::none_of(out.motions.begin(), out.motions.end(),
                   [](const auto& b) { return b.is_default; }))
    out.motions.front().is_default = true;
  std::ostringstream searched;
  searched << "every real K at tau = " << tau
           << " from the roots of det T (the spectrum), and Newton continuation from the "
              "principal motion at tau = 1/2 (along tau, then along the intermediate pose) and "
              "from the UAM from rest and the SAM through the first and last poses (along the "
              "intermediate pose)";
  if (!others.complete) {
    out.complete = false;
    searched << "; the spectrum's list is not complete, so also from every other real UAM at "
                "tau = 1/2, every UAM from rest through the ends or through the first two poses, "
                "and pseudo-random K";
  }
  if (rejected > 0) {
    out.complete = false;
    searched << "; " << rejected << " continuation(s) ended on a motion that misses its poses";
  }
  searched << "; " << out.motions.size() << " distinct real UAM(s) found" << tried.str();
  out.searched = searched.str();
  return out;
}

template Result<ClosedFormMotion<2>> solve_uam_at_tau<2>(const std::vector<Vertices<2>>&, double);
template Result<ClosedFormMotion<3>> solve_uam_at_tau<3>(const std::vector<Vertices<3>>&, double);
template Result<BranchSet<2>> solve_all_uam_at_tau<2>(const std::vector<Vertices<2>>&, double);
template Result<BranchSet<3>> solve_all_uam_at_tau<3>(const std::vector<Vertices<3>>&, double);

}  // namespace uam
