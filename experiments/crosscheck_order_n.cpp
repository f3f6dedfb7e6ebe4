#include "experiments/crosscheck_order_n.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "analysis/conditioning.hpp"
#include "reference/high_precision.hpp"
#include "reference/least_squares.hpp"
#include "reference/ode.hpp"
#include "solver/order_n.hpp"
#include "testing/sampling.hpp"

namespace uam {

namespace {

enum Row { kJerkOde, kJerkCeres, kJerkMpfr, kOrder3Ode, kOrder3Ceres, kOrder3Mpfr };
constexpr std::size_t kListed = 5;
// The times at which the solver's motion and the reference are compared.
const std::vector<double> kTimes = {0.25, 0.5, 0.75, 1.0};
// Two M are one motion when they agree to this relative amount: converged fits agree to ~1e-10,
// distinct motions differ by O(1).
constexpr double kSameMotion = 1e-6;

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void list(OrderNPair* p, const std::string& what) {
  if (p->listed.size() < kListed) p->listed.push_back(what);
}

// The pose difference between the solver's motion and a reference's vertices along kTimes,
// per unit of scale and of frames_condition, recorded against the row's tolerance.
void compare(OrderNPair* p, double difference, const std::string& label) {
  ++p->both;
  if (!(difference <= p->worst)) {
    p->worst = std::isfinite(difference) ? difference : HUGE_VAL;
    p->worst_case = label;
  }
  if (!(difference <= p->tolerance)) {
    ++p->failures;
    char what[96];
    std::snprintf(what, sizeof what, ": pose difference %.3e per unit of conditioning", difference);
    list(p, label + what);
  }
}

template <int D>
struct Checked {
  const std::vector<Vertices<D>>& poses;
  std::vector<double> s;  // the poses' normalised times
  Hom<D> f0;
  double scale, kappa;

  // The motion from M and initial derivatives by the ODE, at normalised times `at`.
  std::vector<Vertices<D>> ode(const Hom<D>& m, const std::vector<Hom<D>>& initial,
                               const std::vector<double>& at) const {
    const auto path = reference::integrate_order_n<D>(m, 3, at, {}, initial);
    std::vector<Vertices<D>> out;
    for (const Hom<D>& a : path) out.push_back(vertices_of<D>(Hom<D>(f0 * a)));
    return out;
  }
  double difference(const std::vector<Vertices<D>>& a, const auto& solver) const {
    double w = 0.0;
    for (std::size_t i = 0; i < kTimes.size(); ++i) {
      const double e = (a[i] - vertices_of<D>(solver.pose(kTimes[i]))).cwiseAbs().maxCoeff();
      w = std::max(w, std::isfinite(e) ? e : HUGE_VAL);
    }
    return w / (scale * kappa);
  }
  // Whether the ODE from (m, initial) meets every pose within the fit's own convergence bar.
  bool meets_poses(const Hom<D>& m, const std::vector<Hom<D>>& initial) const {
    const std::vector<double> later(s.begin() + 1, s.end());
    const auto at = ode(m, initial, later);
    for (std::size_t i = 0; i < at.size(); ++i)
      if (!((at[i] - poses[i + 1]).cwiseAbs().maxCoeff() <= 1e-8 * scale * kappa)) return false;
    return true;
  }
};

template <int D>
void check_method(bool four, const std::vector<Vertices<D>>& poses, const std::string& label,
                  bool high_precision, OrderNPairs* pairs) {
  OrderNPair& ode_row = (*pairs)[four ? kOrder3Ode : kJerkOde];
  OrderNPair& ceres_row = (*pairs)[four ? kOrder3Ceres : kJerkCeres];
  OrderNPair& mpfr_row = (*pairs)[four ? kOrder3Mpfr : kJerkMpfr];
  const auto f0 = world_from_local<D>(poses[0], "pose 0");
  if (!f0) return;
  const Checked<D> c{
      poses,
      four ? std::vector<double>{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0} : std::vector<double>{0.0, 1.0},
      *f0, configuration_scale<D>(poses), std::max(1.0, frames_condition<D>(poses))};
  const Result<OrderNMotion<D>> solved =
      four ? solve_order_3_through_four<D>(poses) : solve_order_n_rest<D>(3, poses[0], poses[1]);
  const std::string name = label + (four ? " order-3" : " jerk-rest");

  // Ceres from the polynomial through the poses, told nothing of the solver's answer.
  {
    ++ceres_row.cases;
    const auto start = Clock::now();
    const auto fit = reference::fit_order_n<D>(3, poses, c.s);
    ceres_row.seconds += since(start);
    if (!fit && !solved) {
      ++ceres_row.neither;
    } else if (!fit) {
      ++ceres_row.solver_only;
      list(&ceres_row, name + ": no fit (" + fit.failure().message + ")");
    } else if (!c.meets_poses(fit->m, fit->initial)) {
      ++ceres_row.failures;  // a converged fit that the ODE says misses its poses
      list(&ceres_row, name + ": the fit misses its poses by the ODE");
    } else if (!solved) {
      ++ceres_row.reference_only;
      // A not-found is no claim (no proof is given); no-real-solution would be a false one.
      if (solved.failure().reason == Reason::kNoRealSolution) ++ceres_row.failures;
      list(&ceres_row,
           name + ": a real motion the solver did not find (" + solved.failure().message + ")");
    } else if ((fit->m - solved->local_derivative()).cwiseAbs().maxCoeff() >
               kSameMotion * (1.0 + solved->local_derivative().cwiseAbs().maxCoeff())) {
      ++ceres_row.other_motion;
    } else {
      compare(&ceres_row, c.difference(c.ode(fit->m, fit->initial, kTimes), *solved), name);
    }
  }
  if (!solved) return;
  // The ODE from the solver's own M and initial derivatives.
  {
    ++ode_row.cases;
    const auto start = Clock::now();
    const auto along = c.ode(solved->local_derivative(), solved->initial_derivatives(), kTimes);
    ode_row.seconds += since(start);
    compare(&ode_row, c.difference(along, *solved), name);
  }
  // MPFR Newton from the solver's answer: a root of the motion's own equations near it.
  if (high_precision) {
    ++mpfr_row.cases;
    std::vector<reference::DynamicMatrix> initial;
    if (four)
      for (const Hom<D>& d : solved->initial_derivatives()) initial.emplace_back(d);
    const auto start = Clock::now();
    const auto ref = reference::high_precision_order_n(
        3, std::vector<reference::DynamicMatrix>(poses.begin(), poses.end()), c.s,
        solved->local_derivative(), initial);
    if (!ref) {
      mpfr_row.seconds += since(start);
      ++mpfr_row.solver_only;
      list(&mpfr_row, name + ": " + ref.failure().message);
      return;
    }
    std::vector<Vertices<D>> along;
    for (double t : kTimes) along.emplace_back(ref->vertices(t));
    mpfr_row.seconds += since(start);
    compare(&mpfr_row, c.difference(along, *solved), name);
  }
}

}  // namespace

OrderNPairs order_n_pairs() {
  // Tolerances per unit of frames_condition: odeint at 1e-13 over t <= 1, its error grown by
  // F_3's growth and the cancellation in c0 + V c1 + W c2; a converged fit misfits by up to
  // kFitConverged (1e-12) amplified from M to the poses; against MPFR (the truth to 2^-104)
  // the solver's own bar: jerk-rest's poses to 1e3 eps, order-3's to 1e4 eps (2.2e-12) times
  // the condition of its linear system for V and W as well, which frames_condition omits (the
  // default set measures 3.3e-11 per unit of frames_condition at worst, on near-half-turn 3D
  // poses, hence 1e-10 for order-3).
  OrderNPairs p;
  const char* methods[2] = {"jerk-rest", "order-3"};
  const char* references[3] = {"odeint (RKF78, 1e-13)", "ceres (polynomial start)",
                               "mpfr (128 bits)"};
  const double tolerances[2][3] = {{1e-10, 1e-9, 1e-12}, {1e-10, 1e-9, 1e-10}};
  for (int m = 0; m < 2; ++m)
    for (int r = 0; r < 3; ++r) {
      p[3 * m + r].method = methods[m];
      p[3 * m + r].reference = references[r];
      p[3 * m + r].tolerance = tolerances[m][r];
    }
  return p;
}

template <int D>
void crosscheck_order_n(const Vertices<D>& p0, const Vertices<D>& pm, const Vertices<D>& p1,
                        const std::string& label, bool high_precision, OrderNPairs* pairs) {
  check_method<D>(false, {p0, p1}, label, high_precision, pairs);
  const auto fm = world_from_local<D>(pm, "Pm"), f1 = world_from_local<D>(p1, "P1");
  if (!fm || !f1) return;
  check_method<D>(true, {p0, pm, p1, sampling::moved<D>(p1, relative_motion<D>(*fm, *f1))}, label,
                  high_precision, pairs);
}

nlohmann::json report_order_n(const OrderNPairs& pairs, bool high_precision, std::ostream& out,
                              std::int64_t* failures) {
  char head[300];
  std::snprintf(head, sizeof head, "%-10s %-26s %6s %6s %7s %7s %7s %6s %12s %10s %12s %5s\n",
                "method", "vs", "cases", "both", "neither", "solver", "ref", "other", "worst error",
                "tolerance", "cost/case", "pass");
  out << "\norder-n motions (docs/reliability.md, \"Order-n motions\"):\n" << head;
  nlohmann::json rows = nlohmann::json::array();
  for (const OrderNPair& p : pairs) {
    if (!high_precision && p.reference.rfind("mpfr", 0) == 0) continue;
    char line[300];
    std::snprintf(line, sizeof line,
                  "%-10s %-26s %6lld %6lld %7lld %7lld %7lld %6lld %12.3e %10.0e %9.1f us %5s\n",
                  p.method.c_str(), p.reference.c_str(), static_cast<long long>(p.cases),
                  static_cast<long long>(p.both), static_cast<long long>(p.neither),
                  static_cast<long long>(p.solver_only), static_cast<long long>(p.reference_only),
                  static_cast<long long>(p.other_motion), p.worst, p.tolerance,
                  1e6 * p.seconds / static_cast<double>(std::max<std::int64_t>(1, p.cases)),
                  p.failures == 0 ? "yes" : "NO");
    out << line;
    for (const std::string& l : p.listed) out << "      " << l << "\n";
    *failures += p.failures;
    rows.push_back({{"method", p.method},
                    {"reference", p.reference},
                    {"cases", p.cases},
                    {"both", p.both},
                    {"neither", p.neither},
                    {"solver_only", p.solver_only},
                    {"reference_only", p.reference_only},
                    {"other_motion", p.other_motion},
                    {"worst_pose_error", p.worst},
                    {"worst_case", p.worst_case},
                    {"tolerance", p.tolerance},
                    {"failures", p.failures},
                    {"listed", p.listed}});
  }
  out << "(solver: the reference gave no answer where the solver has one; ref: the fit found a "
         "real motion (ODE-confirmed) where the solver answered not-found, a failure only "
         "against no-real-solution; other: the fit met the poses with another M; worst error "
         "per unit of the poses' frames_condition)\n";
  return rows;
}

template void crosscheck_order_n<2>(const Vertices<2>&, const Vertices<2>&, const Vertices<2>&,
                                    const std::string&, bool, OrderNPairs*);
template void crosscheck_order_n<3>(const Vertices<3>&, const Vertices<3>&, const Vertices<3>&,
                                    const std::string&, bool, OrderNPairs*);

}  // namespace uam
