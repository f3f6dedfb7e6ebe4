#include "experiments/property_suite.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <sstream>

#include "analysis/measures.hpp"
#include "comparison/catalog.hpp"
#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "reference/screw.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"

namespace uam {

MotionFactories MotionFactories::standard() {
  return {
      [](const std::string& n, const std::vector<Vertices<2>>& p) { return make_motion<2>(n, p); },
      [](const std::string& n, const std::vector<Vertices<3>>& p) { return make_motion<3>(n, p); }};
}

namespace {

using sampling::Regime;

// Bars, relative to the configuration's scale (or to max(1, |K|) for the local acceleration).
// Double-precision closed forms on well-conditioned poses reach ~1e-14; the bars leave room for
// the conditioning of the sampled regimes (kappa up to ~1e3) and for finite differences where a
// motion has no analytic derivatives (O(h^4) ~ 1e-8 relative; see measures.cpp).
constexpr double kPoseBar = 1e-9;
// Near a half turn log / arccosh^2 amplify rounding like 1 / (pi - angle) <= 1e7.
constexpr double kNearHalfTurnPoseBar = 1e-5;
constexpr double kAccelerationBar = 1e-9;
constexpr double kFiniteDifferenceBar = 1e-6;
// A property that does not hold generically violates it by O(1): any violation above this is
// a real one, not rounding.
constexpr double kViolationBar = 1e-6;
// A''' by five-point differences of the analytic A'' (constant_local_jerk): its error is ~1e-11
// of |A'''| at |J| ~ 1e3; 1e-8 leaves three digits for larger J.
constexpr double kJerkBar = 1e-8;

const std::vector<double> kTimes = {0.0, 0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9, 1.0};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

template <int D>
class Suite {
 public:
  Suite(const MotionFactory<D>& make, const PropertyOptions& o, std::ostream& progress)
      : make_(make), o_(o), progress_(progress), sampler_(o.seed * 7919u + D) {}

  std::vector<PropertyRow> run() {
    for (Regime r : sampling::all_regimes()) {
      for (int i = 0; i < o_.configurations; ++i) {
        const auto c = sampler_.sample(r);
        const std::string where = std::string(sampling::regime_name(r)) + " #" + std::to_string(i);
        for (const MotionKind& kind : motion_kinds()) configuration(kind.name, c, where);
        sam_is_uam_at_midpoint(c, where);
      }
      if (!o_.quiet)
        progress_ << "uam check " << D << "D: " << sampling::regime_name(r) << " done\n";
    }
    rigid_and_similar();
    if constexpr (D == 3) screw_motion();
    if constexpr (D == 2) flips();
    std::vector<PropertyRow> out;
    for (const auto& key : order_) out.push_back(rows_.at(key));
    return out;
  }

 private:
  using Ptr = std::shared_ptr<const AnyMotion<D>>;

  static Claim claim_of(const std::string& property, const std::string& method) {
    const bool closed = method == "sam" || method == "uam-rest" || method == "uam-mid";
    if (property == "boundary-conditions") return Claim::kHolds;
    if (property == "constant-local-acceleration") return closed ? Claim::kHolds : Claim::kMeasured;
    if (property == "zero-unsteadiness")
      return method == "sam" ? Claim::kHolds : closed ? Claim::kFails : Claim::kMeasured;
    if (property == "affine-invariance")
      return method == "polar" || method == "alexa" ? Claim::kMeasured : Claim::kHolds;
    if (property == "constant-local-jerk") return Claim::kHolds;  // jerk-rest and order-3
    // B(t) = A(1 - t) has B''' = -A'''(1 - t): the reversed motion of an order-3 motion is one
    // through the reversed poses, but Newton may reach another of them from the reversed poses'
    // seeds, so order-3's row is measured; jerk-rest is at rest at t = 0 only.
    if (property == "reversibility")
      return method == "sam" || method == "uam-mid"          ? Claim::kHolds
             : method == "uam-rest" || method == "jerk-rest" ? Claim::kFails
                                                             : Claim::kMeasured;
    if (property == "sam-is-uam-at-its-midpoint" || property == "sam-is-the-screw-motion")
      return Claim::kHolds;
    // rigid-stays-rigid, similar-stays-similar, no-flips, no-cusps: the SAM's (thesis 2.1).
    if (property == "flips-at-a-half-turn") return Claim::kHolds;
    return method == "sam" ? Claim::kHolds : Claim::kMeasured;
  }

  // One case: `violation` against that case's `bar` (bars differ by regime). The row keeps the
  // case with the largest violation / bar, and that case's bar.
  void record(const std::string& property, const std::string& method, double bar, double violation,
              const std::string& where) {
    const auto key = std::make_pair(property, method);
    auto it = rows_.find(key);
    if (it == rows_.end()) {
      PropertyRow row;
      row.property = property;
      row.method = method;
      row.dimension = D;
      row.claim = claim_of(property, method);
      row.bar = bar;
      row.smallest = HUGE_VAL;
      row.smallest_ratio = HUGE_VAL;
      it = rows_.emplace(key, row).first;
      order_.push_back(key);
    }
    PropertyRow& row = it->second;
    if (!std::isfinite(violation)) violation = HUGE_VAL;  // NaN or Inf breaks any property
    ++row.cases;
    if (violation > bar) ++row.violations;
    const double ratio = violation / bar;
    if (ratio >= row.worst_ratio) {
      row.worst_ratio = ratio;
      row.worst = violation;
      row.bar = bar;
      row.worst_case = where;
    }
    if (ratio < row.smallest_ratio) row.smallest_ratio = ratio, row.smallest = violation;
  }

  std::vector<Vertices<D>> poses_for(const std::string& name,
                                     const sampling::Configuration<D>& c) const {
    const MotionKind* k = find_motion_kind(name);
    if (k->min_poses == 2 && k->max_poses == 2) return {c.p0, c.p1};
    if (k->max_poses == 3 && k->min_poses == 3) return {c.p0, c.pm, c.p1};
    // Four poses: the step from Pm to P1 once more.
    const auto fm = world_from_local<D>(c.pm, "Pm"), f1 = world_from_local<D>(c.p1, "P1");
    if (!fm || !f1) return {c.p0, c.pm, c.p1, c.p1};
    return {c.p0, c.pm, c.p1, sampling::moved<D>(c.p1, relative_motion<D>(*fm, *f1))};
  }

  static double max_vertex_error(const Hom<D>& a, const Hom<D>& b) {
    return (vertices_of<D>(a) - vertices_of<D>(b)).cwiseAbs().maxCoeff();
  }

  void configuration(const std::string& name, const sampling::Configuration<D>& c,
                     const std::string& where) {
    const auto poses = poses_for(name, c);
    const auto m = make_(name, poses);
    if (!m) return;  // non-existence is the map's and the stress driver's business
    const double scale = sampling::scale_of<D>(poses);
    const bool half_turn = c.regime == Regime::kNearHalfTurn;
    const double pose_bar = half_turn ? kNearHalfTurnPoseBar : kPoseBar;

    double boundary = 0.0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(poses.size() - 1);
      boundary =
          std::max(boundary, (vertices_of<D>((*m)->pose(t)) - poses[i]).cwiseAbs().maxCoeff());
    }
    record("boundary-conditions", name, pose_bar, boundary / scale, where);
    if (half_turn) return;  // the other properties on well-conditioned regimes only

    // Affine invariance: the motion of W P is W times the motion of P.
    const Hom<D> w = sampling::affine<D>(
        sampler_.rotation(sampler_.uniform(-3.0, 3.0)) * sampler_.perturbed_identity(0.3),
        Eigen::Matrix<double, D, 1>::Constant(sampler_.uniform(-1.0, 1.0) * scale));
    std::vector<Vertices<D>> moved_poses;
    for (const auto& p : poses) moved_poses.push_back(sampling::transformed<D>(w, p));
    if (const auto mw = make_(name, moved_poses)) {
      double err = 0.0;
      for (double t : kTimes)
        err = std::max(err, max_vertex_error((*mw)->pose(t), w * (*m)->pose(t)));
      record("affine-invariance", name, kPoseBar, err / sampling::scale_of<D>(moved_poses), where);
    }
    // Reversibility: the motion through the poses in reverse order, run backwards.
    std::vector<Vertices<D>> reversed(poses.rbegin(), poses.rend());
    if (const auto mr = make_(name, reversed)) {
      double err = 0.0;
      for (double t : kTimes)
        err = std::max(err, max_vertex_error((*mr)->pose(1.0 - t), (*m)->pose(t)));
      // A "fails" claim is judged on generic configurations only (near the identity or for
      // translations a UAM from rest is reversible by accident).
      if (claim_of("reversibility", name) != Claim::kFails || c.regime == Regime::kGeneric)
        record("reversibility", name, c.regime == Regime::kGeneric ? kViolationBar : kPoseBar,
               err / scale, where);
    }
    if (c.regime != Regime::kGeneric) return;

    const MotionMeasures mm = measure_motion<D>(**m);
    const double fd_bar = mm.analytic ? kAccelerationBar : kFiniteDifferenceBar;
    record("constant-local-acceleration", name, fd_bar,
           mm.accel_deviation_max / std::max(1.0, mm.accel_mean_norm), where);
    record("zero-unsteadiness", name, kViolationBar,
           mm.unsteadiness_max / std::max(1.0, mm.accel_mean_norm), where);
    int sign_changes = mm.volume_sign_changes, cusps = 0;
    for (const auto& v : mm.vertices) cusps += v.cusps;
    const bool orientation_kept =
        (poses.front().template rightCols<D>().colwise() - poses.front().col(0)).determinant() *
            (poses.back().template rightCols<D>().colwise() - poses.back().col(0)).determinant() >
        0;
    if (orientation_kept) record("no-flips", name, 0.5, sign_changes, where);
    record("no-cusps", name, 0.5, cusps, where);
    if (name == "jerk-rest" || name == "order-3") constant_local_jerk(name, **m, where);
  }

  // The order-3 motions' defining property (docs/math.md, "Order-n motions from rest"):
  // A''' = A J with J constant. J is read at t = 1/2 as A^-1 A''', and elsewhere the check is
  // |F'''(t) - F(t) J| / (|F(t)| max(1, |J|)) in the world frame F = F0 A, free of A^-1 (which
  // amplifies the differences' error where a pose is thin). F''' is the central difference of
  // the analytic F'' by the five-point stencil with step kJerkStep (error ~ h^4 |A^(7)| / 30,
  // ~1e-11 relative for |J| ~ 1e3, rounding ~ eps / h ~ 1e-13), under kJerkBar.
  // The stencil stays inside [0, 1], where the motion is one piece.
  void constant_local_jerk(const std::string& name, const AnyMotion<D>& motion,
                           const std::string& where) {
    constexpr double kJerkStep = 1e-3;
    struct Jerk {
      Hom<D> pose, third;
    };
    const auto jerk = [&](double t) -> std::optional<Jerk> {
      t = std::clamp(t, 2.0 * kJerkStep, 1.0 - 2.0 * kJerkStep);
      const auto at = motion.analytic_state(t), ahead = motion.analytic_state(t + kJerkStep),
                 behind = motion.analytic_state(t - kJerkStep),
                 far_ahead = motion.analytic_state(t + 2.0 * kJerkStep),
                 far_behind = motion.analytic_state(t - 2.0 * kJerkStep);
      if (!at || !ahead || !behind || !far_ahead || !far_behind) return std::nullopt;
      return Jerk{at->pose, (8.0 * (ahead->acceleration - behind->acceleration) -
                             (far_ahead->acceleration - far_behind->acceleration)) /
                                (12.0 * kJerkStep)};
    };
    const std::optional<Jerk> middle = jerk(0.5);
    if (!middle) return;
    const Hom<D> j = middle->pose.inverse() * middle->third;
    const double j_size = std::max(1.0, j.cwiseAbs().maxCoeff());
    double deviation = 0.0;
    for (double t : kTimes)
      if (const auto at = jerk(t))
        deviation = std::max(deviation, (at->third - at->pose * j).cwiseAbs().maxCoeff() /
                                            (at->pose.cwiseAbs().maxCoeff() * j_size));
    record("constant-local-jerk", name, kJerkBar, deviation, where);
  }

  // Thesis fig. 3.7: the UAM through the SAM's own midpoint is that SAM.
  void sam_is_uam_at_midpoint(const sampling::Configuration<D>& c, const std::string& where) {
    if (c.regime == Regime::kNearHalfTurn) return;
    const auto sam = make_("sam", {c.p0, c.p1});
    if (!sam) return;
    const Vertices<D> mid = vertices_of<D>((*sam)->pose(0.5));
    const auto uam = make_("uam-mid", {c.p0, mid, c.p1});
    if (!uam) return;
    double err = 0.0;
    for (double t : kTimes) err = std::max(err, max_vertex_error((*uam)->pose(t), (*sam)->pose(t)));
    record("sam-is-uam-at-its-midpoint", "uam-mid", kPoseBar,
           err / sampling::scale_of<D>({c.p0, c.p1}), where);
  }

  // Rigid (and similar) inputs: P1 is P0 moved by a rigid (similarity) world motion; the
  // measured deviation from rigidity (similarity) along every method.
  void rigid_and_similar() {
    for (int i = 0; i < o_.configurations; ++i) {
      const Vertices<D> p0 = sampler_.random_pose();
      const Lin<D> r = sampler_.rotation(sampler_.uniform(-2.8, 2.8));
      const Eigen::Matrix<double, D, 1> t =
          Eigen::Matrix<double, D, 1>::Constant(sampler_.normal());
      const double s = std::exp(sampler_.uniform(-1.0, 1.0));
      for (const bool similar : {false, true}) {
        const Hom<D> w = sampling::affine<D>(similar ? Lin<D>(s * r) : r, t);
        const Vertices<D> p1 = sampling::transformed<D>(w, p0);
        const Hom<D> half = sampling::affine<D>(sampler_.rotation(sampler_.uniform(-1.0, 1.0)),
                                                Eigen::Matrix<double, D, 1>::Constant(0.3));
        const Vertices<D> pm = sampling::transformed<D>(half, p0);
        const std::string where =
            std::string(similar ? "similar" : "rigid") + " #" + std::to_string(i);
        for (const MotionKind& kind : motion_kinds()) {
          std::vector<Vertices<D>> poses = kind.min_poses == 2 && kind.max_poses == 2
                                               ? std::vector<Vertices<D>>{p0, p1}
                                               : std::vector<Vertices<D>>{p0, pm, p1};
          if (kind.min_poses == 4) poses.push_back(p0);
          const auto m = make_(kind.name, poses);
          if (!m) continue;
          const MotionMeasures mm = measure_motion<D>(**m, 50);
          if (similar)
            record("similar-stays-similar", kind.name, kPoseBar, mm.similarity_deviation, where);
          else
            record("rigid-stays-rigid", kind.name, kPoseBar, mm.rigidity_deviation, where);
        }
      }
    }
  }

  // Thesis sec. 2.1: between congruent 3D poses the SAM is the screw motion (reference/screw).
  void screw_motion() {
    for (int i = 0; i < o_.configurations; ++i) {
      const Vertices<D> p0 = sampler_.random_pose();
      const Hom<D> w = sampling::affine<D>(
          sampler_.rotation(sampler_.uniform(-3.0, 3.0)),
          Eigen::Matrix<double, D, 1>(sampler_.normal(), sampler_.normal(), sampler_.normal()));
      const Vertices<D> p1 = sampling::transformed<D>(w, p0);
      const auto sam = make_("sam", {p0, p1});
      const auto f0 = world_from_local<D>(p0, "P0"), f1 = world_from_local<D>(p1, "P1");
      if (!sam || !f0 || !f1) continue;
      const auto screw = reference::ScrewMotion::between(*f0, *f1);
      if (!screw) continue;
      double err = 0.0;
      for (double t : kTimes)
        err = std::max(err, max_vertex_error((*sam)->pose(t), screw->pose(t)));
      record("sam-is-the-screw-motion", "sam", kPoseBar, err / sampling::scale_of<D>({p0, p1}),
             "rigid #" + std::to_string(i));
    }
  }

  // Thesis fig. 3.16 and docs/math.md: poses each a half turn of the previous put c at the branch
  // point -1, and the UAM depends on the side of approach. With the intermediate pose a half
  // turn grown by (1 + delta), c = -I / (1 + delta) and A(t) is a multiple of I that passes
  // through 0: the pose flips through zero area twice (the thesis's figure). With the turns
  // short of pi by epsilon, c = -cos(epsilon) I and A(t) is close to the full turn by 2 pi t:
  // no zero area. Violation: |near-zero area minima - expected|.
  void flips() {
    Vertices<D> p0;
    p0 << -0.5, 0.5, 0.0, -0.3, -0.3, 0.6;  // centroid at the origin
    auto turned = [](const Vertices<D>& p, double a, double grow) {
      Lin<D> r;
      r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
      return Vertices<D>(grow * r * p);
    };
    for (double gap : {1e-1, 1e-2, 1e-3}) {
      const double pi = std::numbers::pi;
      const Vertices<D> grown = turned(p0, pi, 1 + gap), short_of = turned(p0, pi - gap, 1);
      const auto flip = make_("uam-mid", {p0, grown, turned(grown, pi, 1 / (1 + gap))});
      const auto turn = make_("uam-mid", {p0, short_of, turned(short_of, pi - gap, 1)});
      const std::string g = num(gap);
      if (flip)
        record("flips-at-a-half-turn", "uam-mid", 0.5,
               std::abs(measure_motion<D>(**flip, 400).volume_zero_touches - 2),
               "half turns grown by 1 + " + g + ": zero area twice");
      if (turn)
        record("flips-at-a-half-turn", "uam-mid", 0.5,
               measure_motion<D>(**turn, 400).volume_zero_touches,
               "turns of pi - " + g + ": no zero area");
    }
  }

  const MotionFactory<D>& make_;
  const PropertyOptions& o_;
  std::ostream& progress_;
  sampling::ConfigurationSampler<D> sampler_;
  std::map<std::pair<std::string, std::string>, PropertyRow> rows_;
  std::vector<std::pair<std::string, std::string>> order_;
};

const char* claim_name(Claim c) {
  return c == Claim::kHolds ? "holds" : c == Claim::kFails ? "fails" : "measured";
}

// One dot per claimed row at log10(worst / bar): a "holds" row passes left of 0, a "fails" row
// right of it (its smallest violation is shown for those).
bool draw_check(const std::vector<PropertyRow>& rows, const std::string& stem, std::string* error) {
  std::vector<const PropertyRow*> claimed;
  for (const auto& r : rows)
    if (r.claim != Claim::kMeasured) claimed.push_back(&r);
  const double row_h = 15, left = 330, width = 420, top = 60;
  Canvas c(left + width + 40, top + row_h * static_cast<double>(claimed.size()) + 70);
  c.text({14, 24}, "uam check: each claimed property, log10(worst value / bar)", 14);
  c.text({14, 42},
         "holds: must lie left of 0 (blue); fails (the thesis says it does not hold): "
         "the smallest violation, right of 0 (orange); red: the claim is broken",
         10.5, 0.0, colours::kGrey);
  const Axes ax(left, top, width, row_h * static_cast<double>(claimed.size()), -17, 8, 0,
                static_cast<double>(claimed.size()));
  c.fill_rect(ax(0, 0).x, top, ax(8, 0).x - ax(0, 0).x, row_h * static_cast<double>(claimed.size()),
              {0.98, 0.92, 0.9});
  for (std::size_t i = 0; i < claimed.size(); ++i) {
    const PropertyRow& r = *claimed[i];
    const double y = static_cast<double>(claimed.size() - i) - 0.5;
    const double ratio = r.claim == Claim::kHolds ? r.worst_ratio : r.smallest_ratio;
    const double x = std::clamp(ratio > 0 ? std::log10(ratio) : -17.0, -17.0, 8.0);
    const Colour col = !r.pass                    ? colours::kRed
                       : r.claim == Claim::kHolds ? colours::kBlue
                                                  : colours::kOrange;
    c.line(ax(-17, y), ax(8, y), colours::kLightGrey, 0.5);
    c.circle(ax(x, y), 4, col);
    c.text({left - 8, ax(0, y).y + 4},
           r.property + "  " + r.method + "  " + std::to_string(r.dimension) + "D", 10.5, 1.0);
  }
  c.line(ax(0, 0), ax(0, static_cast<double>(claimed.size())), colours::kBlack, 1.2);
  ax.draw_frame(c, "log10(worst / bar)", "", 5, false);
  return c.save(stem, error);
}

}  // namespace

std::vector<PropertyRow> run_properties(const PropertyOptions& options,
                                        const MotionFactories& factories, std::ostream& progress) {
  std::vector<PropertyRow> rows = Suite<2>(factories.two, options, progress).run();
  const std::vector<PropertyRow> three = Suite<3>(factories.three, options, progress).run();
  rows.insert(rows.end(), three.begin(), three.end());
  for (PropertyRow& r : rows) {
    if (r.claim == Claim::kHolds) r.pass = r.violations == 0;
    if (r.claim == Claim::kFails)
      r.pass = static_cast<double>(r.violations) >= kFailsFraction * static_cast<double>(r.cases);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const PropertyRow& a, const PropertyRow& b) {
    return a.property < b.property;
  });
  return rows;
}

int report_properties(const std::vector<PropertyRow>& rows, const PropertyOptions& options,
                      std::ostream& out, std::ostream& err) {
  char line[320];
  std::snprintf(line, sizeof line, "%-28s %-19s %2s %-8s %6s %6s %10s %10s %8s  %s\n", "property",
                "method", "D", "claim", "cases", "above", "worst", "bar", "verdict", "worst case");
  out << line;
  int failures = 0;
  nlohmann::json j = nlohmann::json::array();
  for (const PropertyRow& r : rows) {
    const char* verdict = r.claim == Claim::kMeasured ? "-" : r.pass ? "pass" : "FAIL";
    std::snprintf(line, sizeof line, "%-28s %-19s %2d %-8s %6ld %6ld %10.3g %10.3g %8s  %s\n",
                  r.property.c_str(), r.method.c_str(), r.dimension, claim_name(r.claim), r.cases,
                  r.violations, r.worst, r.bar, verdict, r.worst_case.c_str());
    out << line;
    failures += !r.pass;
    j.push_back(
        {{"property", r.property},
         {"method", r.method},
         {"dimension", r.dimension},
         {"claim", claim_name(r.claim)},
         {"cases", r.cases},
         {"above_bar", r.violations},
         {"worst", std::isfinite(r.worst) ? nlohmann::json(r.worst) : nlohmann::json("inf")},
         {"smallest",
          std::isfinite(r.smallest) ? nlohmann::json(r.smallest) : nlohmann::json("inf")},
         {"bar", r.bar},
         {"worst_case", r.worst_case},
         {"pass", r.pass}});
  }
  if (failures) {
    out << failures << " propert" << (failures == 1 ? "y" : "ies") << " FAILED:";
    for (const PropertyRow& r : rows)
      if (!r.pass) out << ' ' << r.property << " (" << r.method << ", " << r.dimension << "D)";
    out << "\n";
  } else {
    out << "every claimed property holds (" << rows.size() << " rows, " << options.configurations
        << " configurations per regime, seed " << options.seed << ")\n";
  }
  const nlohmann::json doc = {{"configurations_per_regime", options.configurations},
                              {"seed", options.seed},
                              {"fails_fraction", kFailsFraction},
                              {"rows", j}};
  std::string error;
  if (!options.json_path.empty() &&
      !write_file_atomically(options.json_path, doc.dump(2) + "\n", &error)) {
    err << "uam check: " << error << "\n";
    return exit_code::kIoError;
  }
  if (!options.out_dir.empty()) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "property,method,dimension,claim,cases,above_bar,worst,smallest,bar,pass,worst_case\n";
    for (const PropertyRow& r : rows)
      csv << r.property << ',' << r.method << ',' << r.dimension << ',' << claim_name(r.claim)
          << ',' << r.cases << ',' << r.violations << ',' << r.worst << ',' << r.smallest << ','
          << r.bar << ',' << (r.pass ? "true" : "false") << ",\"" << r.worst_case << "\"\n";
    if (!write_file_atomically(options.out_dir + "/check.csv", csv.str(), &error) ||
        !write_file_atomically(options.out_dir + "/check.json", doc.dump(2) + "\n", &error) ||
        !draw_check(rows, options.out_dir + "/check", &error)) {
      err << "uam check: " << error << "\n";
      return exit_code::kIoError;
    }
    out << "wrote " << options.out_dir << "/check.csv, check.json, check.png, check.svg\n";
  }
  return failures ? 1 : 0;
}

int run_check(const PropertyOptions& options, std::ostream& out, std::ostream& err) {
  const auto rows = run_properties(options, MotionFactories::standard(), err);
  return report_properties(rows, options, out, err);
}

}  // namespace uam
