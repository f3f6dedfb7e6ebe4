// The method catalog and the checks of a Problem (include/uam/engine.hpp), worded as `uam eval`
// words its invalid-input answers (docs/eval.md).
#include <cmath>
#include <sstream>
#include <uam/engine.hpp>

#include "comparison/catalog.hpp"
#include "solver/key_times.hpp"
#include "solver/thresholds.hpp"

namespace uam {

static_assert(kDefaultBranchBound == thresholds::kBranchBound);
static_assert(kLargestBranchBound == thresholds::kMaxBranchBound);

const char* solver_name(Solver s) { return s == Solver::kMatfun ? "matfun" : "closed-form"; }

std::optional<Solver> parse_solver(std::string_view name) {
  if (name == "closed-form") return Solver::kClosedForm;
  if (name == "matfun") return Solver::kMatfun;
  return std::nullopt;
}

const std::vector<MethodInfo>& methods() {
  static const std::vector<MethodInfo> all = [] {
    std::vector<MethodInfo> out;
    for (const MotionKind& k : motion_kinds()) {
      // listed below, with what they take beyond the catalog's poses
      if (k.name == "jerk-rest" || k.name == "order-3") continue;
      const bool spline = k.name == "uam-spline";
      const bool branches = k.name == "uam-rest" || k.name == "uam-mid";
      out.push_back(MethodInfo{k.name, k.min_poses, k.max_poses, k.closed_form,
                               k.name == "uam-mid" || spline, branches, false,
                               !k.closed_form && !spline, k.summary});
    }
    out.push_back(
        MethodInfo{"order-n-rest", 2, 2, false, false, true, true, false,
                   "constant n-th local derivative from rest, F_n(t^n M), \"order\" 1..6"});
    out.push_back(MethodInfo{"jerk-rest", 2, 2, false, false, true, true, false,
                             "constant local jerk from rest, F_3(t^3 M) (order-n-rest, order 3)"});
    out.push_back(MethodInfo{"order-3", 4, 4, false, true, true, false, false,
                             "constant local jerk through four poses at t = 0, 1/3, 2/3, 1"});
    return out;
  }();
  return all;
}

const MethodInfo* find_method(std::string_view name) {
  for (const MethodInfo& m : methods())
    if (m.name == name) return &m;
  return nullptr;
}

std::optional<Failure> check_method(std::string_view method, Solver solver) {
  const MethodInfo* info = find_method(method);
  if (!info) {
    std::string known;
    for (const MethodInfo& m : methods()) known += (known.empty() ? "" : ", ") + m.name;
    return Failure{Reason::kInvalidInput, "unknown method \"" + std::string(method) +
                                              "\" (expected one of " + known + ")"};
  }
  if (solver == Solver::kMatfun && !info->closed_form)
    return Failure{Reason::kInvalidInput, "the matfun solver takes sam, uam-rest and uam-mid only"};
  return std::nullopt;
}

std::optional<Failure> check_pose_count(const MethodInfo& method, std::size_t count) {
  if (const MotionKind* kind = find_motion_kind(method.name)) return wrong_pose_count(*kind, count);
  // order-n-rest, jerk-rest (two poses) and order-3 (four)
  if (count == static_cast<std::size_t>(method.min_poses)) return std::nullopt;
  return Failure{Reason::kInvalidInput, "method " + method.name + " takes " +
                                            std::to_string(method.min_poses) + " poses, not " +
                                            std::to_string(count)};
}

std::optional<Failure> check_order(const MethodInfo& method, int order) {
  const auto invalid = [](std::string m) { return Failure{Reason::kInvalidInput, std::move(m)}; };
  if (method.name == "order-n-rest") {
    if (order == 0) return invalid("method order-n-rest takes the field \"order\" (1 to 6)");
    if (order < kMinMotionOrder || order > kMaxMotionOrder)
      return invalid("field \"order\" must be an integer from 1 to 6, not " +
                     std::to_string(order));
    return std::nullopt;
  }
  if (order == 0) return std::nullopt;
  if (method.name == "jerk-rest") {
    if (order == 3) return std::nullopt;
    return invalid("jerk-rest is order 3; field \"order\" " + std::to_string(order) +
                   " is taken by order-n-rest");
  }
  return invalid("field \"order\" is taken by order-n-rest and jerk-rest only");
}

int motion_order(const Problem& problem) {
  if (problem.method == "jerk-rest") return 3;
  return problem.method == "order-n-rest" ? problem.order : 0;
}

std::optional<Failure> check_key_times(const MethodInfo& method, Solver solver,
                                       std::span<const double> key_times, std::size_t poses) {
  const auto invalid = [](std::string m) { return Failure{Reason::kInvalidInput, std::move(m)}; };
  if (!method.takes_key_times)
    return invalid("field \"key_times\" is taken by uam-mid, uam-spline and order-3 only");
  if (solver == Solver::kMatfun) return invalid("the matfun solver takes no \"key_times\"");
  if (key_times.size() != poses)
    return invalid("field \"key_times\" has " + std::to_string(key_times.size()) +
                   " times; it takes one per pose (" + std::to_string(poses) + ")");
  for (std::size_t i = 0; i < key_times.size(); ++i) {
    if (!std::isfinite(key_times[i]))
      return invalid("key_times[" + std::to_string(i) + "] is not finite");
    if (i > 0 && !(key_times[i] > key_times[i - 1])) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "field \"key_times\" must increase: key_times[" << i << "] = " << key_times[i]
          << " is not above key_times[" << i - 1 << "] = " << key_times[i - 1];
      return invalid(msg.str());
    }
  }
  if (!std::isfinite(key_times.back() - key_times.front()))
    return invalid("field \"key_times\" spans more than double range");
  for (std::size_t i = 1; i + 1 < key_times.size(); ++i) {
    // Each inner time must stay apart from its neighbours in the times each piece runs on.
    const double before = key_times[i] - key_times[i - 1], after = key_times[i + 1] - key_times[i];
    const double fraction = before / (before + after);
    if (!(fraction > 0.0 && fraction < 1.0))
      return invalid("field \"key_times\": key_times[" + std::to_string(i) +
                     "] rounds onto a neighbour");
  }
  if (method.name == "uam-mid") {
    const double tau = key_time_fraction({key_times[0], key_times[1], key_times[2]});
    if (!(tau > 0.0 && tau < 1.0))
      return invalid("field \"key_times\": its middle time rounds onto an end");
  }
  return std::nullopt;
}

std::optional<Failure> check_branch_options(const MethodInfo& method, Solver solver, bool key_times,
                                            double bound) {
  const auto invalid = [](std::string m) { return Failure{Reason::kInvalidInput, std::move(m)}; };
  if (!method.takes_branches)
    return invalid(
        "\"branches\": \"all\" is taken by uam-rest, uam-mid, order-3, order-n-rest and jerk-rest "
        "only");
  if (solver == Solver::kMatfun) return invalid("the matfun solver takes no \"branches\"");
  if (method.name == "order-3" && bound != kDefaultBranchBound)
    return invalid("field \"bound\" is not taken by order-3 (its list comes from Newton's seeds)");
  if (method.takes_order && bound != kDefaultBranchBound)
    return invalid("field \"bound\" is not taken by " + method.name +
                   " (its roots are searched to |x|^(1/n) <= 6 pi)");
  if (bound != kDefaultBranchBound && key_times)
    return invalid("field \"bound\" is not taken with \"key_times\" (the default bound is used)");
  if (!(bound >= 0.0 && bound <= kLargestBranchBound))
    return invalid(
        "field \"bound\" must lie in [0, 16 pi] (radians beyond the principal strip "
        "|Im arccosh| <= pi)");
  return std::nullopt;
}

std::optional<Failure> check_problem(const Problem& p) {
  const auto invalid = [](std::string m) { return Failure{Reason::kInvalidInput, std::move(m)}; };
  if (auto f = check_method(p.method, p.solver)) return f;
  const MethodInfo& method = *find_method(p.method);
  if (auto f = check_pose_count(method, p.poses.size())) return f;
  const Eigen::Index d = p.poses.front().rows();
  for (std::size_t i = 0; i < p.poses.size(); ++i) {
    const Eigen::MatrixXd& pose = p.poses[i];
    if (pose.rows() != d || pose.cols() != d + 1)
      return invalid("pose " + std::to_string(i) + " is " + std::to_string(pose.rows()) + " x " +
                     std::to_string(pose.cols()) +
                     "; every pose is D x (D+1) like pose 0 (D = " + std::to_string(d) + ")");
  }
  if (p.solver == Solver::kClosedForm && d != 2 && d != 3)
    return invalid("the closed-form solver takes 2D or 3D poses; the matfun solver takes 1 to " +
                   std::to_string(kMaxMatfunDimension) + " dimensions");
  if (d < 1 || d > kMaxMatfunDimension)
    return invalid("the matfun solver takes 1 to " + std::to_string(kMaxMatfunDimension) +
                   " dimensions, not " + std::to_string(d));
  for (std::size_t i = 0; i < p.poses.size(); ++i)
    for (Eigen::Index c = 0; c <= d; ++c)
      for (Eigen::Index k = 0; k < d; ++k)
        if (!std::isfinite(p.poses[i](k, c)))
          return invalid("pose " + std::to_string(i) + " point " + std::to_string(c) +
                         " coordinate " + std::to_string(k) + " is not finite");
  if (auto f = check_order(method, p.order)) return f;
  if (p.key_times.empty()) return std::nullopt;
  return check_key_times(method, p.solver, p.key_times, p.poses.size());
}

std::optional<Failure> check_branch_problem(const Problem& p) {
  if (auto f = check_problem(p)) return f;
  if (auto f =
          check_branch_options(*find_method(p.method), p.solver, !p.key_times.empty(), p.bound))
    return f;
  if (const int n = motion_order(p); n > 0 && n < 3)
    return Failure{
        Reason::kInvalidInput,
        "\"branches\": \"all\" lists order-n-rest from order 3 (order 2 is uam-rest, which "
        "lists its own)"};
  return std::nullopt;
}

}  // namespace uam
