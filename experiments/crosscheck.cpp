#include "experiments/crosscheck.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/conditioning.hpp"
#include "analysis/iterative_eigenvalues.hpp"
#include "experiments/crosscheck_order_n.hpp"
#include "io/output.hpp"
#include "reference/high_precision.hpp"
#include "reference/least_squares.hpp"
#include "reference/matfun.hpp"
#include "reference/ode.hpp"
#include "reference/thesis.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"
#include "testing/sampling.hpp"
#include "testing/structured_sampling.hpp"

namespace uam {

namespace {

enum Reference { kThesis, kThesisMid, kOde, kCeres, kMatfun, kMatfunConfluent, kMpfr, kReferences };
const char* const kReferenceNames[] = {"thesis case 1 (2D uam-rest)",
                                       "thesis case 2 (2D uam-mid)**",
                                       "odeint (RKF78, 1e-13)",
                                       "ceres (parabola start)",
                                       "eigen matrixfunctions",
                                       "  (confluent spectra)*",
                                       "mpfr (128 bits)"};
// Worst pose disagreement a pair may show, relative to the configuration's scale, on these
// regimes (near-half-turn and scale extremes included). The closed form is within 1e-13 of
// the MPFR truth (tests/test_reference_high_precision.cpp); each bar is the reference's own
// accuracy, per unit of the case's conditioning (below): the printed formulas lose eps /
// lambda^2 near an eigenvalue 1 (docs/thesis-errata.md: 4e-12 at lambda^2 = 2e-4), so their
// bar is scaled by 1e-4 / lambda^2 as well; odeint at tolerance 1e-13 over t <= 1; a converged
// fit misfits its poses by up to 1e-12 (kFitConverged), amplified from K to the poses;
// Schur-Parlett loses digits on clusters and near the identity (1e-11 seen on uniform
// scalings) and has no answer on Jordan blocks (sqrt of a nilpotent matrix: counted as
// "ref failed", not as a disagreement).
constexpr double kTolerance[kReferences] = {1e-11, 1e-11, 1e-10, 1e-9, 1e-9, 1e-9, 1e-12};
constexpr double kTimes[] = {0.25, 0.5, 0.75, 1.0};

// One configuration of a family: a sampled regime (sampling.hpp) or a structured map in general
// position (structured_sampling.hpp).
template <int D>
struct Draw {
  std::string family;  // the regime's name, or "structured <map>"
  Vertices<D> p0, pm, p1;
  bool structured = false;
};

struct Pair {
  std::int64_t cases = 0, both_exist = 0, neither = 0, disagree = 0, failures = 0;
  std::int64_t reference_failed = 0;  // the reference gave no usable answer (listed, not a fail)
  std::int64_t at_cut = 0;            // existence differs where an eigenvalue is within rounding of
                                      // the cut: undecidable from double input (at_branch_cut)
  std::int64_t other_branch = 0;      // the fit met the poses on a non-principal branch
  double worst = 0.0, seconds = 0.0;
  std::string worst_case;
  std::vector<std::string> failed;      // the first kListedFailures failing cases, with what failed
  std::vector<std::string> unanswered;  // the first kListedFailures cases it gave no answer on
};

constexpr std::size_t kListedFailures = 5;

void list_failure(Pair* p, const std::string& what) {
  if (p->failed.size() < kListedFailures) p->failed.push_back(what);
}

void no_answer(Pair* p, const std::string& what) {
  ++p->cases;
  ++p->reference_failed;
  if (p->unanswered.size() < kListedFailures) p->unanswered.push_back(what);
}

double per_case(const Pair& p) { return static_cast<double>(std::max<std::int64_t>(1, p.cases)); }

template <int D>
double pose_error(const std::vector<Vertices<D>>& poses, const ClosedFormMotion<D>& closed,
                  const auto& vertices_at) {
  const double scale = sampling::scale_of<D>(poses);
  double w = 0.0;
  for (double t : kTimes) {
    const Vertices<D> v = vertices_at(t);
    const double e = (v - closed.vertices(t)).cwiseAbs().maxCoeff() / scale;
    w = std::max(w, std::isfinite(e) ? e : HUGE_VAL);
  }
  return w;
}

// The conditioning of the method's matrix function at this configuration: 1 / the distance of
// the eigenvalues of G1 (sam, uam-rest) or c (uam-mid) to the cut (-inf, 0] or (-inf, -1]. The
// Frechet derivative of log or arccosh grows like it (the divided difference across a
// conjugate pair straddling the cut), so rounding the poses alone moves any answer by
// eps times it; every pair's tolerance is scaled by it.
//
// Also whether the spectrum is confluent for Eigen's general path: an eigenvalue of the linear
// part within kConfluent of 1 (it meets the homogeneous 1) or of another eigenvalue. There its
// arccosh takes sqrt(X - I), ill-conditioned or nonexistent (a Jordan block at 1; every 3D
// rotation has the eigenvalue 1), and Schur-Parlett loses digits on clusters
// (tests/test_reference_matfun.cpp), so it is not a valid reference: such cases get their
// own row, shown but not counted as failures of the closed form.
constexpr double kConfluent = 1e-2;

struct Conditioning {
  double kappa = 1.0;
  bool confluent = false;
};

template <int D>
Conditioning conditioning(Method m, const std::vector<Vertices<D>>& poses) {
  const auto f0 = world_from_local<D>(poses.front(), "P0");
  const auto f1 = world_from_local<D>(poses.back(), "P1");
  if (!f0 || !f1) return {};
  Hom<D> x = relative_motion<D>(*f0, *f1);
  if (m == Method::kUamMid) {
    const auto fm = world_from_local<D>(poses[1], "Pm");
    if (!fm) return {};
    x = 0.5 * relative_motion<D>(*f0, *fm).inverse() * (Hom<D>::Identity() + x);
  }
  const double cut = m == Method::kSam ? 0.0 : -1.0;
  const Eigen::Matrix<double, D, D> lin = x.template topLeftCorner<D, D>();
  const auto eig = iterative_eigenvalues<D>(lin);
  double dist = HUGE_VAL;
  Conditioning c;
  for (int i = 0; i < D; ++i) {
    const std::complex<double> mu = eig(i);
    dist = std::min(dist, mu.real() <= cut ? std::abs(mu.imag()) : std::abs(mu - cut));
    c.confluent = c.confluent || std::abs(mu - 1.0) < kConfluent;
    for (int j = 0; j < i; ++j) c.confluent = c.confluent || std::abs(mu - eig(j)) < kConfluent;
  }
  c.kappa = std::max(1.0, 1.0 / std::max(dist, 1e-300));
  return c;
}

// Whether a configuration's existence is undecidable from its double input: an eigenvalue of
// G1 or c within rounding of the cut, where the closed form reports "within rounding of" the
// cut (thresholds::kCutRounding) while a reference reading the rounded input may see it on
// either side. Rounding the poses moves the eigenvalues by about eps times the frames'
// condition; 1e2 times the closed form's own margin covers Eigen's eigenvalues differing from
// the solver's.
template <int D>
bool at_branch_cut(Method m, const std::vector<Vertices<D>>& poses) {
  return cut_condition<D>(m, poses) * frames_condition<D>(poses) * thresholds::kCutRounding >= 1e-2;
}

// Whether a fitted K is on the principal branch (docs/math.md "Existence"): the closed form
// takes theta = arccosh with Im theta in [0, pi] on each eigenvalue, so the eigenvalues kappa of
// K = theta^2 (uam-rest) or 4 theta^2 (uam-mid) have |Im sqrt kappa| <= pi or 2 pi. A fit with
// extra turns meets the same poses on another branch, a different motion that is not an error.
template <int D>
bool principal_branch(Method m, const Hom<D>& k) {
  const double limit = (m == Method::kUamMid ? 2.0 : 1.0) * std::numbers::pi * (1.0 + 1e-8);
  const Lin<D> lin = k.template topLeftCorner<D, D>();
  const auto eig = iterative_eigenvalues<D>(lin);
  for (int i = 0; i < D; ++i)
    if (std::abs(std::sqrt(std::complex<double>(eig(i))).imag()) > limit) return false;
  return true;
}

template <int D>
void check_config(const Draw<D>& c, int index, bool high_precision,
                  std::array<Pair, kReferences>* pairs, Pair* closed_cost,
                  std::map<std::string, int>* matfun_declines,
                  std::map<std::string, int>* closed_declines) {
  using clock = std::chrono::steady_clock;
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  for (int m = 0; m < 3; ++m) {
    std::vector<Vertices<D>> poses = {c.p0, c.p1};
    if (m == 2) poses = {c.p0, c.pm, c.p1};
    const auto t0 = clock::now();
    const auto closed = solve_closed_form<D>(methods[m], poses);
    closed_cost->seconds += std::chrono::duration<double>(clock::now() - t0).count();
    ++closed_cost->cases;
    const std::string label = c.family + " " + std::to_string(D) + "D #" + std::to_string(index) +
                              " " + method_name(methods[m]);
    if (!closed.ok() && closed.failure().reason == Reason::kIllConditioned) {
      // The closed form declined: no path met the poses within their conditioning. Not a
      // disagreement (it returned no wrong motion), but counted and shown.
      ++(*closed_declines)[c.family];
      continue;
    }
    const Conditioning cond = conditioning<D>(methods[m], poses);
    // A structured map seen from a poorly shaped first pose is as ill-conditioned as that
    // pose's frame (docs/math.md "Solving in the rigid frame"): its bars scale with it too.
    const double kappa = cond.kappa * (c.structured ? frames_condition<D>(poses) : 1.0);
    const bool undecidable = at_branch_cut<D>(methods[m], poses);
    auto record = [&](Reference r, bool exists, double seconds, auto vertices_at,
                      double extra_conditioning = 1.0) {
      Pair& p = (*pairs)[r];
      ++p.cases;
      p.seconds += seconds;
      if (exists != closed.ok() && undecidable) {
        ++p.at_cut;
        return;
      }
      if (exists != closed.ok()) {
        ++p.disagree;
        ++p.failures;
        list_failure(&p,
                     label + ": exists " +
                         (exists ? "here, not in the closed form (" + closed.failure().message + ")"
                                 : "in the closed form, not here"));
        return;
      }
      if (!exists) {
        ++p.neither;
        return;
      }
      ++p.both_exist;
      const double e = pose_error<D>(poses, *closed, vertices_at);
      if (!std::isfinite(e)) {
        --p.cases;
        no_answer(&p, label + ": not finite");
        return;
      }
      // Worst error per unit of the case's tolerance scaling, so that rows compare.
      const double scaled = e / (kappa * extra_conditioning);
      if (scaled > p.worst) {
        p.worst = scaled;
        p.worst_case = label;
      }
      if (!(scaled <= kTolerance[r])) {
        ++p.failures;
        char what[80];
        std::snprintf(what, sizeof what, ": pose error %.3e per unit of conditioning", scaled);
        list_failure(&p, label + what);
      }
    };
    const std::vector<reference::DynamicMatrix> dyn(poses.begin(), poses.end());

    if constexpr (D == 2) {
      if (m == 1) {
        const auto s = clock::now();
        const reference::ThesisCase1 thesis(c.p0, c.p1);
        const double secs = std::chrono::duration<double>(clock::now() - s).count();
        // The printed formulas answer only where they are defined and real; elsewhere they
        // are counted as not existing (docs/thesis-errata.md lists why).
        const bool real = thesis.ok() && thesis.imaginary_part() <= 1e-8;
        if (!thesis.ok() && closed.ok()) {
          ++(*pairs)[kThesis].cases;
          ++(*pairs)[kThesis].reference_failed;
        } else {
          record(
              kThesis, real, secs, [&](double t) { return thesis.vertices(t); },
              std::max({1.0, 1e-4 / thesis.smallest_lambda_squared(),
                        1e-3 / thesis.discriminant_root()}));
        }
      }
    }
    if constexpr (D == 2) {
      if (m == 2) {
        const auto s = clock::now();
        const reference::ThesisCase2 thesis(c.p0, c.pm, c.p1, reference::Printing::kCorrected);
        const double secs = std::chrono::duration<double>(clock::now() - s).count();
        const bool real = thesis.ok() && thesis.imaginary_part() <= 1e-8;
        if (!thesis.ok() && closed.ok()) {
          ++(*pairs)[kThesisMid].cases;
          ++(*pairs)[kThesisMid].reference_failed;
        } else {
          record(kThesisMid, real, secs, [&](double t) { return thesis.vertices(t); });
        }
      }
    }
    if (closed.ok()) {
      const auto s = clock::now();
      const auto path = reference::integrate_motion<D>(
          closed->local_acceleration(), closed->initial_velocity(),
          {kTimes[0], kTimes[1], kTimes[2], kTimes[3]}, reference::OdeOptions{});
      const double secs = std::chrono::duration<double>(clock::now() - s).count();
      record(kOde, true, secs, [&](double t) {
        const int i = static_cast<int>(std::lround(t * 4.0)) - 1;
        return vertices_of<D>(Hom<D>(closed->world_from_local0() * path[i]));
      });
    }
    if (m > 0) {
      const auto s = clock::now();
      const auto fit = reference::fit_motion<D>(methods[m], poses);
      std::vector<Hom<D>> path;
      if (fit)
        path = reference::integrate_motion<D>(fit->k, fit->v,
                                              {kTimes[0], kTimes[1], kTimes[2], kTimes[3]}, {});
      const double secs = std::chrono::duration<double>(clock::now() - s).count();
      const Hom<D> f0 = closed.ok() ? closed->world_from_local0() : Hom<D>::Identity();
      const auto along_fit = [&](double t) {
        const int i = static_cast<int>(std::lround(t * 4.0)) - 1;
        return vertices_of<D>(Hom<D>(f0 * path[i]));
      };
      Pair& p = (*pairs)[kCeres];
      if (!fit && closed.ok()) {
        // A local fit from the parabola start need not reach a far solution (|K| in the
        // hundreds on Jordan blocks): no answer, not evidence against existence.
        no_answer(&p, label + ": " + fit.failure().message);
      } else if (fit && !principal_branch<D>(methods[m], fit->k)) {
        ++p.cases;
        ++p.other_branch;
      } else {
        record(kCeres, fit.ok(), secs, along_fit);
      }
    }
    {
      const auto s = clock::now();
      const auto ref = reference::matfun_solve(methods[m], dyn);
      const double secs = std::chrono::duration<double>(clock::now() - s).count();
      const Reference r = cond.confluent ? kMatfunConfluent : kMatfun;
      if (!ref && ref.failure().reason == Reason::kIllConditioned) {
        // It declined: its answer missed its own poses (reference/matfun.hpp).
        no_answer(&(*pairs)[r], label + ": declined");
        ++(*matfun_declines)[c.family];
      } else {
        record(r, ref.ok(), secs, [&](double t) { return Vertices<D>(ref->vertices(t)); });
      }
    }
    if (high_precision) {
      const auto s = clock::now();
      const auto ref = reference::high_precision_solve(methods[m], dyn);
      const double secs = std::chrono::duration<double>(clock::now() - s).count();
      if (!ref && ref.failure().reason == Reason::kIllConditioned)
        no_answer(&(*pairs)[kMpfr], label + ": did not converge");
      else
        record(kMpfr, ref.ok(), secs, [&](double t) { return Vertices<D>(ref->vertices(t)); });
    }
  }
}

}  // namespace

int run_crosscheck(const CrosscheckOptions& options, std::ostream& out, std::ostream& err) {
  std::array<Pair, kReferences> pairs{};
  Pair closed_cost;
  std::map<std::string, int> matfun_declines, closed_declines;  // per family
  OrderNPairs order_n = order_n_pairs();
  const auto& regimes = sampling::all_regimes();
  const auto& maps = sampling::all_structured_maps();
  const std::size_t families = regimes.size() + maps.size();
  const int total = static_cast<int>(families) * 2 * options.per_regime;
  const auto start = std::chrono::steady_clock::now();
  int done = 0;
  double next_report = 0.0;  // seconds: progress at most once a second
  auto run = [&]<int D>(std::size_t f) {
    const unsigned seed = static_cast<unsigned>(options.seed * 1000 + 10 * f + D);
    sampling::ConfigurationSampler<D> sampler(seed);
    sampling::StructuredSampler<D> structured(seed);
    for (int i = 0; i < options.per_regime; ++i) {
      Draw<D> draw;
      if (f < regimes.size()) {
        const auto c = sampler.sample(regimes[f]);
        draw = {sampling::regime_name(regimes[f]), c.p0, c.pm, c.p1, false};
      } else {
        // Alternate dyadic / arbitrary vertices, exact / nearly defective maps.
        const auto map = maps[f - regimes.size()];
        const auto c = structured.sample(map, i % 2 == 0, (i / 2) % 2 == 1);
        draw = {std::string("structured ") + sampling::structured_map_name(map), c.p0, c.pm, c.p1,
                true};
      }
      check_config<D>(draw, i, options.high_precision, &pairs, &closed_cost, &matfun_declines,
                      &closed_declines);
      if (done % options.order_n_every == 0)
        crosscheck_order_n<D>(draw.p0, draw.pm, draw.p1,
                              draw.family + " " + std::to_string(D) + "D #" + std::to_string(i),
                              options.high_precision, &order_n);
      ++done;
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (secs >= next_report || done == total) {
        next_report = secs + 1.0;
        err << "\r[crosscheck] " << done << " / " << total << " configurations, "
            << static_cast<int>(secs) << " s" << std::flush;
      }
    }
  };
  for (std::size_t f = 0; f < families; ++f) run.template operator()<2>(f);
  for (std::size_t f = 0; f < families; ++f) run.template operator()<3>(f);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  err << "\n";

  out << "crosscheck: " << total << " configurations (" << options.per_regime
      << " per family and dimension: " << regimes.size() << " sampled regimes, " << maps.size()
      << " structured maps in general position; seed " << options.seed
      << ") x sam, uam-rest, uam-mid, jerk-rest, order-3, " << secs << " s\n";
  char head[300];
  std::snprintf(head, sizeof head, "%-32s %6s %6s %7s %8s %10s %6s %6s %12s %10s %12s %5s\n",
                "closed form vs", "cases", "both", "neither", "disagree", "ref-failed", "at-cut",
                "branch", "worst error", "tolerance", "cost/case", "pass");
  out << head;
  nlohmann::json json = {
      {"configurations", total},
      {"per_regime", options.per_regime},
      {"seed", options.seed},
      {"seconds", secs},
      {"closed_form_seconds_per_case", closed_cost.seconds / per_case(closed_cost)},
      {"pairs", nlohmann::json::array()}};
  std::int64_t failures = 0;
  for (int r = 0; r < kReferences; ++r) {
    const Pair& p = pairs[r];
    if (r == kMpfr && !options.high_precision) continue;
    const double cost = p.seconds / per_case(p);
    const bool study = r == kMatfunConfluent || r == kThesis || r == kThesisMid;
    char line[300];
    std::snprintf(line, sizeof line,
                  "%-32s %6lld %6lld %7lld %8lld %10lld %6lld %6lld %12.3e %10.0e %9.1f us %5s\n",
                  kReferenceNames[r], static_cast<long long>(p.cases),
                  static_cast<long long>(p.both_exist), static_cast<long long>(p.neither),
                  static_cast<long long>(p.disagree), static_cast<long long>(p.reference_failed),
                  static_cast<long long>(p.at_cut), static_cast<long long>(p.other_branch), p.worst,
                  kTolerance[r], cost * 1e6,
                  study             ? "n/a"
                  : p.failures == 0 ? "yes"
                                    : "NO");
    out << line;
    if (p.failures) {
      out << "    " << p.failures << " failed; worst error: " << p.worst_case << "\n";
      for (const auto& f : p.failed) out << "      " << f << "\n";
    }
    if (!study && !p.unanswered.empty()) {
      out << "    no answer on " << p.reference_failed << ", first:\n";
      for (const auto& f : p.unanswered) out << "      " << f << "\n";
    }
    if (!study) failures += p.failures;
    json["pairs"].push_back({{"reference", kReferenceNames[r]},
                             {"cases", p.cases},
                             {"both_exist", p.both_exist},
                             {"neither_exists", p.neither},
                             {"existence_disagreements", p.disagree},
                             {"reference_failed", p.reference_failed},
                             {"existence_undecidable_at_cut", p.at_cut},
                             {"other_branch", p.other_branch},
                             {"worst_pose_error", p.worst},
                             {"worst_case", p.worst_case},
                             {"tolerance", kTolerance[r]},
                             {"seconds_per_case", cost},
                             {"failures", p.failures},
                             {"first_failures", p.failed},
                             {"pass_criterion", !study}});
  }
  out << "(worst error: relative to the configuration's scale, per unit of the case's "
         "conditioning 1 / distance of the eigenvalues to the cut; ref-failed: the reference "
         "gave no finite answer where the closed form has one (or the local fit did not converge); "
         "at-cut: existence differs where an eigenvalue is within rounding of the cut, "
         "undecidable from double input; branch: the fit met the poses on a non-principal "
         "branch, another motion; *: an eigenvalue within 1e-2 of "
         "1 or of another, where the general path is not a valid reference and its errors are "
         "shown but not counted; the thesis rows are a study of the printed formulas "
         "(docs/thesis-errata.md), not a pass criterion; **: with its errata corrected, since as "
         "printed it misses the poses)\n";
  out << "eigen matrixfunctions declined (its answer missed its own poses by more than "
      << reference::kMatfunResidual << "), per family:";
  if (matfun_declines.empty()) out << " none";
  for (const auto& [regime, count] : matfun_declines) out << " " << regime << " " << count;
  out << "\n";
  json["matfun_declined_per_family"] = matfun_declines;
  out << "closed form declined (ill-conditioned: no path met the poses within their "
         "conditioning), per family:";
  if (closed_declines.empty()) out << " none";
  for (const auto& [family, count] : closed_declines) out << " " << family << " " << count;
  out << "\n";
  json["closed_form_declined_per_family"] = closed_declines;
  json["order_n_pairs"] = report_order_n(order_n, options.high_precision, out, &failures);
  json["order_n_every"] = options.order_n_every;
  if (options.order_n_every > 1)
    out << "(order-n rows on one configuration in " << options.order_n_every
        << ", counted over every family and dimension: --order-n-every)\n";
  char line[200];
  std::snprintf(line, sizeof line, "closed form itself: %.1f us per case\n",
                1e6 * closed_cost.seconds / per_case(closed_cost));
  out << line;
  if (!options.json_path.empty()) {
    std::string error;
    if (!write_file_atomically(options.json_path, json.dump(2) + "\n", &error)) {
      err << "uam crosscheck: " << error << "\n";
      return exit_code::kIoError;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace uam
