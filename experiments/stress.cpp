// Families of the stress test. Each configuration is drawn from its own generator, seeded by
// (seed, index), so a run is reproducible whatever the number of threads.
//
// Tolerances, for the boundary error max |P(t_i) - P_i| / scale (scale: the largest coordinate
// or bounding-box diagonal of the poses, as in golden/README.md), per configuration:
//   kWellConditioned = 1e-11 for every regime at every scale (condition <= ~10, with the
//     cancellation between C and V S of strongly shrinking motions: ~1e2 eps observed),
//   plus 45 eps times the condition where a family is built ill-conditioned: 1 / sqrt(|eps|)
//     at a real eigenvalue -1 + eps, 1 / off at a turn by pi + off, and 1e4 / h for a pose of
//     normalised volume h (F^-1 amplifies rounding by 1 / h; the measured loss is steeper).
// Each tolerance is at least the bound the configuration's own conditioning states
// (analysis/conditioning.hpp: 1e4 eps cond_F kappa_cut, at most 1e-6), which a generic draw
// with a conjugate pair next to the cut in a poorly shaped pose can exceed 1e-11 with.
// The report gives, per family, the worst error and the worst ratio error / tolerance.
#include "experiments/stress.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "analysis/conditioning.hpp"
#include "comparison/catalog.hpp"
#include "io/output.hpp"
#include "parallel/parallel_for.hpp"
#include "solver/branches.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"
#include "testing/sampling.hpp"
#include "testing/structured_sampling.hpp"

namespace uam {

namespace {

constexpr double kWellConditioned = 1e-11;

enum class Family {
  kRegimeAtAnyScale,  // every sampling regime, poses scaled by 10^U(-300, 300) and offset
  kNearBranchPoint,   // a real eigenvalue -1 +- 10^U(-12, -3) in G1 (uam-rest) and c (uam-mid)
  kNearHalfTurn,      // turns by pi +- 10^U(-12, -4)
  kNearDegenerate,    // a pose with normalised volume 10^U(-9.9, -6)
  kDegenerate,        // coincident or collinear / coplanar vertices: must be reported
  kStructured,        // structured maps in general position (structured_sampling.hpp)
  kScaleRatio,        // P0 at 10^a, P1 at 10^b, |a - b| up to 300; comparison motions too
};
constexpr int kFamilies = 7;
// At most this fraction of a family's solves may be declined as ill-conditioned.
constexpr double kMaxDeclined = 0.01;
const char* family_name(Family f) {
  switch (f) {
    case Family::kRegimeAtAnyScale:
      return "regime-at-any-scale";
    case Family::kNearBranchPoint:
      return "near-branch-point";
    case Family::kNearHalfTurn:
      return "near-half-turn";
    case Family::kNearDegenerate:
      return "near-degenerate";
    case Family::kDegenerate:
      return "degenerate";
    case Family::kStructured:
      return "structured";
    case Family::kScaleRatio:
      return "scale-ratio";
  }
  return "?";
}

struct Tally {
  std::int64_t cases = 0, motions = 0, failures = 0, declined = 0;
  std::int64_t out_of_range = 0;  // invalid-input where the poses' sizes differ beyond range
  std::int64_t comparison_motions = 0, comparison_declined = 0;  // scale-ratio family
  std::int64_t branch_sets = 0, branch_motions = 0;  // every-branch checks (check_branches)
  double worst = 0.0, worst_ratio = 0.0;
  std::string first_failure;

  void merge(const Tally& o) {
    cases += o.cases, motions += o.motions, failures += o.failures, declined += o.declined;
    out_of_range += o.out_of_range;
    comparison_motions += o.comparison_motions, comparison_declined += o.comparison_declined;
    branch_sets += o.branch_sets, branch_motions += o.branch_motions;
    worst = std::max(worst, o.worst);
    worst_ratio = std::max(worst_ratio, o.worst_ratio);
    if (first_failure.empty()) first_failure = o.first_failure;
  }
};

// Every this many configurations the stress run also lists every branch of uam-rest and uam-mid
// (check_branches): each listing costs 5 to 125 closed-form solves, so 1 in 8 keeps the run
// within ~4x of its cost without it.
constexpr std::int64_t kBranchCheckEvery = 8;

std::uint64_t mix(std::uint64_t x) {  // splitmix64
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

template <int D>
struct Drawn {
  Family family;
  std::vector<Vertices<D>> poses;  // P0, Pm, P1
  double tolerance;
  int degenerate_pose = -1;  // index of the (nearly) degenerate pose, if any
  std::optional<sampling::StructuredCase<D>> structured;  // kStructured: the case drawn
};

template <int D>
Drawn<D> draw(std::uint64_t seed, std::int64_t index) {
  using sampling::affine;
  using sampling::moved;
  sampling::ConfigurationSampler<D> s(static_cast<unsigned>(mix(seed ^ mix(index))));
  const auto family = static_cast<Family>(index % kFamilies);
  const double pi = std::numbers::pi;
  using Vec = Eigen::Matrix<double, D, 1>;
  const Vec zero = Vec::Zero();
  Drawn<D> d{family, {}, kWellConditioned, -1, std::nullopt};
  switch (family) {
    case Family::kRegimeAtAnyScale: {
      // Near half turns have their own family (and tolerance).
      std::vector<sampling::Regime> regimes;
      for (auto r : sampling::all_regimes())
        if (r != sampling::Regime::kNearHalfTurn) regimes.push_back(r);
      const auto c = s.sample(regimes[index / kFamilies % regimes.size()]);
      const double scale = std::pow(10.0, s.uniform(-300.0, 300.0));
      Vec offset;
      for (int k = 0; k < D; ++k) offset(k) = scale * s.uniform(-10.0, 10.0);
      for (const auto* p : {&c.p0, &c.pm, &c.p1})
        d.poses.push_back(Vertices<D>((scale * *p).colwise() + offset));
      break;
    }
    case Family::kNearBranchPoint: {
      const double eps = std::pow(10.0, s.uniform(-12.0, -3.0)) * (s.uniform(0, 1) < 0.5 ? -1 : 1);
      Lin<D> l = Lin<D>::Identity() * s.uniform(0.5, 2.0);
      l(0, 0) = -1.0 + eps;
      const Vertices<D> p0 = s.random_pose();
      // G1 = l for uam-rest; for uam-mid, Gm = I gives c = (I + G1) / 2, put its eigenvalue there
      // too: G1 = 2 l - I.
      d.poses = {p0, moved<D>(p0, Hom<D>::Identity()), moved<D>(p0, affine<D>(l, zero))};
      if (s.uniform(0, 1) < 0.5)
        d.poses[2] = moved<D>(p0, affine<D>(2.0 * l - Lin<D>::Identity(), zero));
      // arccosh^2 at -1 + eps has condition ~ 1 / sqrt(|eps|); allowed: 45 eps times that.
      d.tolerance = kWellConditioned + 1e-14 / std::sqrt(std::abs(eps));
      break;
    }
    case Family::kNearHalfTurn: {
      const double off = std::pow(10.0, s.uniform(-12.0, -4.0)) * (s.uniform(0, 1) < 0.5 ? -1 : 1);
      const Vertices<D> p0 = s.random_pose();
      d.poses = {p0, moved<D>(p0, affine<D>(s.rotation(pi / 2 + s.uniform(-0.3, 0.3)), zero)),
                 moved<D>(p0, affine<D>(s.rotation(pi + off), zero))};
      // log and arccosh^2 at e^(i (pi - off)) have condition ~ 1 / off (golden case p0010:
      // kappa = 2.9e6 at off = 1.7e-6); allowed: 45 eps times that.
      d.tolerance = kWellConditioned + 1e-14 / std::abs(off);
      break;
    }
    case Family::kNearDegenerate: {
      const auto c = s.sample(sampling::Regime::kGeneric);
      d.poses = {c.p0, c.pm, c.p1};
      // Flatten one pose: move its last vertex to within h of the plane of the others.
      const int which = static_cast<int>(index / kFamilies % 3);
      Vertices<D>& p = d.poses[which];
      const double h = std::pow(10.0, s.uniform(-9.9, -6.0));
      // Replace the last edge by a combination of the others plus h times a unit normal to them.
      Eigen::Matrix<double, D, D - 1> others;
      for (int k = 0; k < D - 1; ++k) others.col(k) = p.col(k + 1) - p.col(0);
      const Eigen::JacobiSVD<Eigen::Matrix<double, D, D - 1>> svd(others, Eigen::ComputeFullU);
      const Vec n = svd.matrixU().col(D - 1);
      Vec in_plane = others * Eigen::Matrix<double, D - 1, 1>::Constant(0.5);
      p.col(D) = p.col(0) + in_plane + h * in_plane.norm() * n;
      // F^-1 of a pose of normalised volume h amplifies rounding by 1 / h.
      d.tolerance = kWellConditioned + 1e-12 / h;
      d.degenerate_pose = which;
      break;
    }
    case Family::kStructured: {
      const auto& maps = sampling::all_structured_maps();
      const auto map = maps[static_cast<std::size_t>(index / kFamilies) % maps.size()];
      sampling::StructuredSampler<D> structured(static_cast<unsigned>(s.rng()()));
      const bool dyadic = s.uniform(0, 1) < 0.5, perturb = s.uniform(0, 1) < 0.5;
      d.structured = structured.sample(map, dyadic, perturb);
      d.poses = {d.structured->p0, d.structured->pm, d.structured->p1};
      break;  // tolerance: per method (structured_tolerance)
    }
    case Family::kScaleRatio: {
      // The poses' sizes differ by up to 1e300: P0 at 10^a, P1 at 10^b, Pm between, each moved
      // by an offset of its own size. The relative motion G1 = F0^-1 F1 is then of size 10^(b-a).
      const auto c = s.sample(sampling::Regime::kGeneric);
      const double a = s.uniform(-150.0, 150.0);
      const double b = std::clamp(a + s.uniform(-300.0, 300.0), -300.0, 300.0);
      const double exponents[] = {a, 0.5 * (a + b), b};
      const Vertices<D>* poses[] = {&c.p0, &c.pm, &c.p1};
      for (int i = 0; i < 3; ++i) {
        const double size = std::pow(10.0, exponents[i]);
        Vec offset;
        for (int k = 0; k < D; ++k) offset(k) = size * s.uniform(-2.0, 2.0);
        d.poses.push_back(Vertices<D>((size * *poses[i]).colwise() + offset));
      }
      break;
    }
    case Family::kDegenerate: {
      const auto c = s.sample(sampling::Regime::kGeneric);
      d.poses = {c.p0, c.pm, c.p1};
      d.degenerate_pose = static_cast<int>(index / kFamilies % 3);
      Vertices<D>& p = d.poses[d.degenerate_pose];
      if (s.uniform(0, 1) < 0.5)
        p.col(1) = p.col(0);  // coincident
      else
        p.col(D) = p.col(0) + s.uniform(-2, 2) * (p.col(1) - p.col(0));  // collinear / coplanar
      break;
    }
  }
  return d;
}

// The tolerance a configuration's own conditioning states: the bound solve() states, restated
// independently (conditioning.hpp), at least the well-conditioned bar.
template <int D>
double structured_tolerance(Method m, const std::vector<Vertices<D>>& poses) {
  return std::max(kWellConditioned, stated_pose_bound<D>(m, poses));
}

// Oracle-free checks of a structured motion beyond its poses: A'' = A K by second differences
// of the world frames, and for a shear (W = [[I + N, tau], [0, 1]], N^2 = 0) the exact
// polynomial SAM and UAM from rest along t in [-0.5, 1.5] (docs/math.md). Returns what failed.
template <int D>
std::string structured_checks(const sampling::StructuredCase<D>& c, Method m,
                              const ClosedFormMotion<D>& motion, double scale) {
  const Hom<D>& k = motion.local_acceleration();
  const double h = 1e-3, t = 0.3;
  const Hom<D> fd = (motion.pose(t + h) - 2.0 * motion.pose(t) + motion.pose(t - h)) / (h * h);
  const Hom<D> fk = motion.pose(t) * k;
  const double size = std::max(fk.cwiseAbs().maxCoeff(), scale);
  // Second differences at step h err by h^2 / 12 |F^(4)| ~ h^2 |K|^2 |F| / 12.
  const double knorm = 1.0 + k.norm();
  if (!((fd - fk).cwiseAbs().maxCoeff() <= 1e-5 * size * knorm * knorm))
    return "A'' = A K fails by finite differences at t = 0.3";
  if (!c.unipotent || m == Method::kUamMid) return "";
  const Lin<D> n = c.w1.template topLeftCorner<D, D>() - Lin<D>::Identity();
  const Eigen::Matrix<double, D, 1> drift = n * c.w1.template topRightCorner<D, 1>();
  for (double u : {-0.5, 0.25, 0.75, 1.5}) {
    const double a = m == Method::kSam ? u : u * u;
    const double b = m == Method::kSam ? 0.5 * (u * u - u) : (u * u * u * u - u * u) / 6.0;
    const Vertices<D> exact = ((c.p0 + a * (c.p1 - c.p0)).colwise() + b * drift).eval();
    const double err = (motion.vertices(u) - exact).cwiseAbs().maxCoeff() / scale;
    if (!(err <= 1e-12)) {
      std::ostringstream msg;
      msg << "the exact motion of a shear is missed by " << err << " at t = " << u;
      return msg.str();
    }
  }
  return "";
}

// The size of the relative motions the poses make, bounded independently of the solver: the
// largest ratio of two poses' sizes (their largest |edge entry|) times their frames' condition.
// Beyond thresholds::kRangeSizeRatio their products may overflow, and invalid-input is the
// contract's answer (solver/thresholds.hpp).
template <int D>
double pose_size_ratio(const std::vector<Vertices<D>>& poses) {
  double lo = HUGE_VAL, hi = 0.0;
  for (const auto& p : poses) {
    const double size = (p.template rightCols<D>().colwise() - p.col(0)).cwiseAbs().maxCoeff();
    lo = std::min(lo, size), hi = std::max(hi, size);
  }
  return hi / lo * frames_condition<D>(poses);
}

// The comparison motions (comparison/catalog.hpp) on the scale-ratio family: each answers with
// a reason and a message, or meets its poses (at equal time steps) within the bar every motion
// of the project is returned under, with finite poses in between.
template <int D>
void check_comparison_motions(const Drawn<D>& d, Tally* t, const auto& fail) {
  std::vector<Vertices<D>> four = d.poses;
  four.push_back(Vertices<D>(d.poses[0] * 0.5 + d.poses[2] * 0.5));
  for (const MotionKind& kind : motion_kinds()) {
    if (kind.closed_form) continue;
    const std::size_t n = kind.max_poses < 0 ? 4 : static_cast<std::size_t>(kind.max_poses);
    std::vector<Vertices<D>> poses =
        n == 2 ? std::vector<Vertices<D>>{d.poses[0], d.poses[2]}
               : std::vector<Vertices<D>>(four.begin(), four.begin() + static_cast<long>(n));
    if (n == 3) poses = d.poses;
    const auto motion = make_motion<D>(kind.name, poses);
    if (!motion) {
      if (motion.failure().message.empty()) fail(kind.name + ": no message");
      t->comparison_declined += motion.failure().reason == Reason::kIllConditioned;
      if (motion.failure().reason == Reason::kDegeneratePose)
        fail(kind.name + ": unexpected degenerate-pose: " + motion.failure().message);
      if (motion.failure().reason == Reason::kInvalidInput) {
        // alexa takes the logs of the world frames: the standard simplex is one of its poses.
        std::vector<Vertices<D>> measured = poses;
        if (kind.name == "alexa") measured.push_back(vertices_of<D>(Hom<D>::Identity()));
        if (pose_size_ratio<D>(measured) > thresholds::kRangeSizeRatio)
          ++t->out_of_range;
        else
          fail(kind.name + ": invalid-input on valid poses: " + motion.failure().message);
      }
      continue;
    }
    ++t->comparison_motions;
    const double scale = configuration_scale<D>(poses);
    for (std::size_t i = 0; i < n; ++i) {
      const double time = static_cast<double>(i) / static_cast<double>(n - 1);
      const double err =
          (vertices_of<D>((*motion)->pose(time)) - poses[i]).cwiseAbs().maxCoeff() / scale;
      t->worst = std::max(t->worst, err);
      if (!(err <= thresholds::kMaxPoseResidual)) {
        std::ostringstream msg;
        msg << kind.name << ": pose " << i << " missed by " << err;
        fail(msg.str());
      }
    }
    for (double time : {0.25, 0.5, 0.75})
      if (!(*motion)->pose(time).allFinite())
        fail(kind.name + ": non-finite pose at t = " + std::to_string(time));
  }
}

// Every real UAM (solver/branches.hpp) of one configuration of uam-rest or uam-mid, against the
// answer `motion` of solve_closed_form: where that exists, exactly one listed motion is the
// default and it is that motion (the same vertices); where it is no-real-solution, the
// enumeration proves it too (the same reason); every listed motion meets its poses within the
// bound the set states, and no reason is not-found (closed forms never search).
template <int D>
void check_branches(Method m, const std::vector<Vertices<D>>& poses,
                    const std::vector<double>& times, const Result<ClosedFormMotion<D>>& motion,
                    Tally* t, const auto& fail) {
  const auto all = solve_all_closed_form<D>(m, poses);
  ++t->branch_sets;
  const std::string name = std::string(method_name(m)) + " (every branch)";
  if (!all) {
    if (all.failure().reason == Reason::kNotFound) fail(name + ": not-found for a closed form");
    if (motion) fail(name + ": " + reason_name(all.failure().reason) + " where solve answers");
    return;
  }
  if (!motion && motion.failure().reason == Reason::kNoRealSolution && !all->motions.empty())
    fail(name + ": motions listed where solve says no-real-solution");
  int defaults = 0;
  for (const BranchMotion<D>& b : all->motions) {
    ++t->branch_motions;
    if (!(pose_miss<D>(b.motion, poses, times) <= all->miss_bound))
      fail(name + ": a listed motion misses its poses");
    if (!b.is_default) continue;
    ++defaults;
    if (motion && !(b.motion.vertices(0.3) == motion->vertices(0.3)))
      fail(name + ": the default is not solve's motion");
  }
  if (!all->motions.empty() && defaults != 1) fail(name + ": not exactly one default");
}

template <int D>
void check_one(std::uint64_t seed, std::int64_t index, std::int64_t comparison_every,
               Tally* tallies) {
  const Drawn<D> d = draw<D>(seed, index);
  Tally& t = tallies[static_cast<int>(d.family)];
  ++t.cases;
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  auto fail = [&](const std::string& what) {
    ++t.failures;
    if (t.first_failure.empty()) {
      std::ostringstream s;
      s << "configuration " << index << " (" << D << "D, " << family_name(d.family)
        << "): " << what;
      t.first_failure = s.str();
    }
  };
  const double scale = sampling::scale_of<D>(d.poses);
  for (Method m : methods) {
    std::vector<Vertices<D>> poses = {d.poses[0], d.poses[2]};
    std::vector<double> times = {0.0, 1.0};
    if (m == Method::kUamMid) poses = d.poses, times = {0.0, 0.5, 1.0};
    const Result<ClosedFormMotion<D>> motion = solve_closed_form<D>(m, poses);
    // Every kBranchCheckEvery-th configuration also lists every branch (up to 125 branches).
    if (m != Method::kSam && index % kBranchCheckEvery == 0)
      check_branches<D>(m, poses, times, motion, &t, fail);
    const bool uses_degenerate =
        d.degenerate_pose >= 0 && (d.degenerate_pose != 1 || m == Method::kUamMid);
    if (!motion) {
      if (motion.failure().message.empty()) fail(std::string(method_name(m)) + ": no message");
      t.declined += motion.failure().reason == Reason::kIllConditioned;
      if (!uses_degenerate && motion.failure().reason == Reason::kDegeneratePose)
        fail(std::string(method_name(m)) +
             ": unexpected degenerate-pose: " + motion.failure().message);
      if (motion.failure().reason == Reason::kInvalidInput) {
        // The contract's one invalid-input on finite poses: sizes differing by more than
        // thresholds::kRangeSizeRatio, where G1's entries may overflow (solver/solve.hpp).
        if (pose_size_ratio<D>(poses) > thresholds::kRangeSizeRatio)
          ++t.out_of_range;
        else
          fail(std::string(method_name(m)) +
               ": invalid-input on valid poses: " + motion.failure().message);
      }
      continue;
    }
    if (d.family == Family::kDegenerate && uses_degenerate)
      fail(std::string(method_name(m)) + ": degenerate pose accepted");
    ++t.motions;
    // The family's bar, or the bound this configuration's own conditioning states where that is
    // larger: a generic draw can put a conjugate pair next to the cut in a poorly shaped pose.
    const double tolerance = std::max(d.tolerance, structured_tolerance<D>(m, poses));
    if (d.structured)
      if (const std::string what = structured_checks<D>(*d.structured, m, *motion, scale);
          !what.empty())
        fail(std::string(method_name(m)) + " (" + sampling::structured_map_name(d.structured->map) +
             "): " + what);
    for (std::size_t i = 0; i < times.size(); ++i) {
      const Vertices<D> v = motion->vertices(times[i]);
      const double err = (v - poses[i]).cwiseAbs().maxCoeff() / scale;
      if (!v.allFinite()) {
        fail(std::string(method_name(m)) + ": non-finite pose at a boundary time");
        continue;
      }
      t.worst = std::max(t.worst, err);
      t.worst_ratio = std::max(t.worst_ratio, err / tolerance);
      if (!(err <= tolerance)) {
        std::ostringstream s;
        s << method_name(m) << ": boundary error " << err << " at t = " << times[i] << " > "
          << tolerance;
        fail(s.str());
      }
      // Sizes that differ by up to 1e300: each smaller pose is also met in its own scale (the
      // motion evaluates from the nearer pose: docs/math.md, "Evaluating from the nearer
      // pose"). The largest is held to the scale of the method's poses, which solve() states
      // its bound in: the two differ only by the box the smaller poses add to it (up to ~2x).
      if (d.family == Family::kScaleRatio) {
        double largest = 0.0;
        for (const auto& p : poses) largest = std::max(largest, sampling::scale_of<D>({p}));
        const double own_scale = sampling::scale_of<D>({poses[i]});
        const double own = (v - poses[i]).cwiseAbs().maxCoeff() /
                           (own_scale == largest ? sampling::scale_of<D>(poses) : own_scale);
        if (!(own <= tolerance)) {
          std::ostringstream s;
          s << method_name(m) << ": pose " << i << " missed by " << own << " of its own scale > "
            << tolerance;
          fail(s.str());
        }
      }
    }
    for (double tt : {-1.0, 0.25, 0.75, 2.0})
      if (!motion->vertices(tt).allFinite()) {
        // Finite unless the true pose itself is beyond double range (huge scales, large |t|).
        const double reach =
            scale * std::exp(std::abs(tt) * std::sqrt(motion->local_acceleration().norm()) + 1.0);
        if (reach < 1e300)
          fail(std::string(method_name(m)) + ": non-finite pose at t = " + std::to_string(tt));
      }
  }
  // The scale-ratio configurations whose pair of family indices (a 2D one and the 3D one after
  // it) is 0, K, 2K, ... (K = comparison_every): a function of the index alone, so that shards
  // check the same ones as one run.
  if (d.family == Family::kScaleRatio && (index / (2 * kFamilies)) % comparison_every == 0)
    check_comparison_motions<D>(d, &t, fail);
}

}  // namespace

namespace {

// Configuration `index` as one `uam eval` line per method, to rerun a failure by hand.
template <int D>
void replay(std::uint64_t seed, std::int64_t index, std::ostream& out) {
  const Drawn<D> d = draw<D>(seed, index);
  auto pose_json = [](const Vertices<D>& p) {
    std::ostringstream s;
    s.precision(17);
    s << '[';
    for (int i = 0; i <= D; ++i) {
      s << (i ? ",[" : "[");
      for (int k = 0; k < D; ++k) s << (k ? "," : "") << p(k, i);
      s << ']';
    }
    s << ']';
    return s.str();
  };
  for (Method m : {Method::kSam, Method::kUamRest, Method::kUamMid}) {
    out << "{\"id\": \"stress-" << seed << "-" << index << "-" << method_name(m)
        << "\", \"family\": \"" << family_name(d.family) << "\", \"tolerance\": " << d.tolerance
        << ", \"method\": \"" << method_name(m) << "\", \"poses\": [" << pose_json(d.poses[0]);
    if (m == Method::kUamMid) out << "," << pose_json(d.poses[1]);
    out << "," << pose_json(d.poses[2]) << "], \"times\": [0, 0.5, 1]}\n";
  }
}

}  // namespace

namespace {

// The table on `out`, PASS or FAIL, and the JSON report (if asked for) of a run's tallies.
// A shard's report also holds what merging needs: its shard, each family's failures before the
// decline budget (judged on the whole run) and its first failure.
int report(std::array<Tally, kFamilies> total, std::int64_t n, std::uint64_t seed,
           std::int64_t comparison_every, int threads, double secs, const Shard& shard,
           const std::string& json_path, std::ostream& out, std::ostream& err) {
  std::int64_t failures = 0;
  out << "stress test: " << n << " configurations x 3 methods, seed " << seed << ", " << threads
      << " threads, " << secs << " s" << (shard.sharded() ? ", shard " + shard.name() : "")
      << "; comparison motions on 1 scale-ratio configuration in " << comparison_every << "\n";
  out << "family                    cases     motions   declined  out-of-range   failures  worst "
         "boundary error  worst error/tolerance\n";
  std::ostringstream json;
  json << "{\"configurations\":" << n << ",\"seed\":" << seed
       << ",\"comparison_every\":" << comparison_every << ",\"seconds\":" << secs;
  if (shard.sharded())
    json << ",\"shard\":{\"index\":" << shard.index << ",\"count\":" << shard.count << "}";
  json << ",\"families\":[";
  for (int f = 0; f < kFamilies; ++f) {
    Tally& t = total[f];
    const std::int64_t check_failures = t.failures;
    const std::string first_check_failure = t.first_failure;
    // Declines (ill-conditioned) are answers, within a budget.
    if (!shard.sharded() && static_cast<double>(t.declined) >
                                kMaxDeclined * static_cast<double>(t.motions + t.declined)) {
      ++t.failures;
      if (t.first_failure.empty())
        t.first_failure = std::to_string(t.declined) + " solves declined as ill-conditioned, " +
                          "over 1% of the family";
    }
    char line[220];
    std::snprintf(line, sizeof line, "%-20s %10lld %11lld %10lld %13lld %10lld  %20.3e  %21.3g\n",
                  family_name(static_cast<Family>(f)), static_cast<long long>(t.cases),
                  static_cast<long long>(t.motions), static_cast<long long>(t.declined),
                  static_cast<long long>(t.out_of_range), static_cast<long long>(t.failures),
                  t.worst, t.worst_ratio);
    out << line;
    if (t.branch_sets > 0)
      out << "    every branch: " << t.branch_sets << " configurations of uam-rest and uam-mid, "
          << t.branch_motions << " real UAMs listed and checked\n";
    if (t.comparison_motions + t.comparison_declined > 0)
      out << "    comparison motions: " << t.comparison_motions << " met their poses within "
          << thresholds::kMaxPoseResidual << ", " << t.comparison_declined
          << " declined as ill-conditioned (constructions from frames of very different "
             "sizes)\n";
    if (!t.first_failure.empty()) out << "    first failure: " << t.first_failure << "\n";
    failures += t.failures;
    json << (f ? "," : "") << "{\"family\":\"" << family_name(static_cast<Family>(f))
         << "\",\"cases\":" << t.cases << ",\"motions\":" << t.motions
         << ",\"declined\":" << t.declined << ",\"out_of_range\":" << t.out_of_range
         << ",\"comparison_motions\":" << t.comparison_motions
         << ",\"comparison_declined\":" << t.comparison_declined
         << ",\"branch_sets\":" << t.branch_sets << ",\"branch_motions\":" << t.branch_motions
         << ",\"failures\":" << t.failures << ",\"worst_boundary_error\":" << t.worst
         << ",\"worst_error_over_tolerance\":" << t.worst_ratio;
    if (shard.sharded())
      json << ",\"check_failures\":" << check_failures
           << ",\"first_failure\":" << nlohmann::json(first_check_failure).dump();
    json << "}";
  }
  json << "],\"failures\":" << failures << "}\n";
  out << (failures == 0 ? "PASS" : "FAIL") << ": " << failures << " failed checks"
      << (shard.sharded() ? " in this shard (the decline budget is judged by uam merge)" : "")
      << "\n";
  if (!json_path.empty()) {
    std::string error;
    if (!write_file_atomically(json_path, json.str(), &error)) {
      err << "uam check: " << error << "\n";
      return exit_code::kIoError;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int run_stress(const StressOptions& options, std::ostream& out, std::ostream& err) {
  if (options.replay >= 0) {
    if ((options.replay / kFamilies) % 2 == 0)
      replay<2>(options.seed, options.replay, out);
    else
      replay<3>(options.seed, options.replay, out);
    return 0;
  }
  if (options.comparison_every < 1) {
    err << "uam check: --comparison-every must be at least 1\n";
    return exit_code::kBadInput;
  }
  if (options.shard.sharded() && options.json_path.empty()) {
    err << "uam check: --shard needs --json FILE, the shard's output for uam merge\n";
    return exit_code::kBadInput;
  }
  const int threads = worker_count(options.threads);
  // Configuration i is drawn from (seed, i) alone: a shard runs its contiguous block of indices,
  // in items of kChunk configurations.
  constexpr std::int64_t kChunk = 1000;
  const std::int64_t first = options.shard.begin(options.configurations),
                     last = options.shard.end(options.configurations), n = last - first;
  std::vector<std::array<Tally, kFamilies>> per_thread(threads);
  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto progress = [&](std::int64_t chunks) {
    err << "\r[stress] " << std::min(n, chunks * kChunk) << " / " << n << " configurations, "
        << static_cast<long>(seconds()) << " s" << std::flush;
  };
  parallel_for(
      (n + kChunk - 1) / kChunk, threads,
      [&](std::int64_t chunk, int worker) {
        const std::int64_t begin = first + chunk * kChunk, end = std::min(last, begin + kChunk);
        for (std::int64_t i = begin; i < end; ++i) {
          // Alternate dimensions: even indices of a family in 2D, odd in 3D.
          if ((i / kFamilies) % 2 == 0)
            check_one<2>(options.seed, i, options.comparison_every, per_thread[worker].data());
          else
            check_one<3>(options.seed, i, options.comparison_every, per_thread[worker].data());
        }
      },
      options.quiet ? std::function<void(std::int64_t)>() : progress);
  const double secs = seconds();
  if (!options.quiet)
    err << "\r[stress] " << n << " / " << n << " configurations, " << secs << " s\n";

  std::array<Tally, kFamilies> total{};
  for (const auto& pt : per_thread)
    for (int f = 0; f < kFamilies; ++f) total[f].merge(pt[f]);
  return report(total, n, options.seed, options.comparison_every, threads, secs, options.shard,
                options.json_path, out, err);
}

int merge_stress(const std::vector<std::string>& shard_jsons, const std::string& json_path,
                 std::ostream& out, std::ostream& err) {
  std::array<Tally, kFamilies> total{};
  std::int64_t n = 0;
  std::uint64_t seed = 0;
  std::int64_t comparison_every = StressOptions::kDefaultComparisonEvery;
  double secs = 0.0;
  const std::int64_t shards = read_every_shard(
      shard_jsons,
      [&](const nlohmann::json& doc, std::size_t k) {
        const auto every = doc.value("comparison_every", StressOptions::kDefaultComparisonEvery);
        if (k == 0) seed = doc["seed"].get<std::uint64_t>(), comparison_every = every;
        if (doc["seed"].get<std::uint64_t>() != seed)
          throw std::runtime_error("comes from a run with another seed");
        if (every != comparison_every)
          throw std::runtime_error("comes from a run with another --comparison-every");
        const auto& families = doc["families"];
        if (families.size() != kFamilies) throw std::runtime_error("lists other families");
        n += doc["configurations"].get<std::int64_t>();
        secs += doc["seconds"].get<double>();
        for (int f = 0; f < kFamilies; ++f) {
          const auto& j = families[static_cast<std::size_t>(f)];
          if (j["family"] != family_name(static_cast<Family>(f)))
            throw std::runtime_error("lists other families");
          Tally t;
          t.cases = j["cases"].get<std::int64_t>();
          t.motions = j["motions"].get<std::int64_t>();
          t.declined = j["declined"].get<std::int64_t>();
          t.out_of_range = j["out_of_range"].get<std::int64_t>();
          t.comparison_motions = j["comparison_motions"].get<std::int64_t>();
          t.comparison_declined = j["comparison_declined"].get<std::int64_t>();
          t.branch_sets = j.value("branch_sets", std::int64_t{0});
          t.branch_motions = j.value("branch_motions", std::int64_t{0});
          t.failures = j["check_failures"].get<std::int64_t>();
          t.worst = j["worst_boundary_error"].get<double>();
          t.worst_ratio = j["worst_error_over_tolerance"].get<double>();
          t.first_failure = j["first_failure"].get<std::string>();
          total[f].merge(t);
        }
      },
      err);
  if (shards == 0) return exit_code::kBadInput;
  // threads: one per shard is all the merged report can say; seconds: summed over shards.
  return report(total, n, seed, comparison_every, static_cast<int>(shards), secs, Shard{},
                json_path, out, err);
}

}  // namespace uam
