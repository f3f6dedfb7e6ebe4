// uam::solve(Problem) and uam::solve_all(Problem) (include/uam/engine.hpp): the one dispatch
// from a method's name to the solver that builds it.
#include <array>
#include <uam/engine.hpp>

#include "comparison/catalog.hpp"
#include "engine/motion_model.hpp"
#include "solver/branches.hpp"
#include "solver/key_times.hpp"
#include "solver/order_n.hpp"
#include "solver/order_n_branches.hpp"
#include "solver/solve.hpp"
#include "solver/uam_spline.hpp"

namespace uam {
namespace {

template <int D>
std::vector<Vertices<D>> fixed_poses(const Problem& p) {
  return std::vector<Vertices<D>>(p.poses.begin(), p.poses.end());
}

// A closed-form motion in the problem's time: at key times (t0, t1, t2), uam-mid in normalised
// time s = (t - t0) / (t2 - t0), so that K and V scale by 1 / span^2 and 1 / span.
template <int D>
SolvedMotion closed_form_motion(const Problem& p, ClosedFormMotion<D> motion) {
  std::shared_ptr<const AnyMotion<D>> any;
  Eigen::MatrixXd k = motion.local_acceleration(), v = motion.initial_velocity();
  if (p.key_times.empty()) {
    any = std::make_shared<NamedClosedForm<D>>(p.method, std::move(motion));
  } else {
    const double t0 = p.key_times.front(), span = p.key_times.back() - t0;
    k /= span * span;
    v /= span;
    any = std::make_shared<detail::KeyTimedClosedForm<D>>("uam-mid", std::move(motion), t0, span);
  }
  auto model = std::make_shared<detail::FixedModel<D>>(p, std::move(any), false);
  model->k = std::move(k);
  model->v = std::move(v);
  return SolvedMotion(std::move(model));
}

// An order-n motion from rest (solver/order_n.hpp). Orders 1 and 2 are the SAM and the UAM from
// rest: where G1 has an eigenvalue on their cut, the motion is the one sam and uam-rest return
// there (a non-principal real one where it exists: docs/math.md, "Every real UAM"), or their
// failure.
// The model of an order-n motion from rest, with its M as the local derivative.
template <int D>
std::shared_ptr<detail::FixedModel<D>> from_rest_model(const Problem& p, OrderNMotion<D> motion) {
  const Eigen::MatrixXd m = motion.local_derivative();
  auto model = std::make_shared<detail::FixedModel<D>>(
      p, std::make_shared<NamedOrderN<D>>(p.method, std::move(motion)), false);
  model->m = m;
  return model;
}

template <int D>
Result<SolvedMotion> order_n_motion(const Problem& p, const std::vector<Vertices<D>>& vs, int n) {
  Result<OrderNMotion<D>> motion = solve_order_n_rest<D>(n, vs[0], vs[1]);
  std::shared_ptr<detail::FixedModel<D>> model;
  if (motion) {
    model = from_rest_model<D>(p, std::move(motion.value()));
  } else if (n <= 2 && motion.failure().reason == Reason::kNoRealSolution) {
    Result<ClosedFormMotion<D>> other =
        solve_closed_form<D>(n == 1 ? Method::kSam : Method::kUamRest, vs);
    if (!other) return other.failure();
    const Eigen::MatrixXd m = n == 1 ? other->initial_velocity() : other->local_acceleration();
    model = std::make_shared<detail::FixedModel<D>>(
        p, std::make_shared<NamedClosedForm<D>>(p.method, std::move(other.value())), false);
    model->m = m;
  } else {
    return motion.failure();
  }
  const Eigen::MatrixXd m = *model->m;
  if (n == 1) model->k = m * m, model->v = m;
  if (n == 2) model->k = m, model->v = Eigen::MatrixXd::Zero(m.rows(), m.cols());
  return SolvedMotion(std::move(model));
}

// order-3's times: the key times, or 0, 1/3, 2/3, 1.
std::array<double, 4> order_3_times(const Problem& p) {
  return p.key_times.empty() ? std::array<double, 4>{0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}
                             : std::array<double, 4>{p.key_times[0], p.key_times[1], p.key_times[2],
                                                     p.key_times[3]};
}

// An order-3 motion in the problem's time: at key times t0..t3 it runs in s = (t - t0) / span,
// so that M and V scale by span^-3 and span^-1.
template <int D>
SolvedMotion order_3_motion(const Problem& p, OrderNMotion<D> motion) {
  const std::array<double, 4> times = order_3_times(p);
  const double t0 = times[0], span = times[3] - times[0];
  const Eigen::MatrixXd m = motion.local_derivative() / (span * span * span);
  const Eigen::MatrixXd v = motion.initial_derivatives().front() / span;
  auto model = std::make_shared<detail::FixedModel<D>>(
      p, std::make_shared<NamedOrderN<D>>(p.method, std::move(motion), t0, span), false);
  model->m = m;
  model->v = v;
  return SolvedMotion(std::move(model));
}

template <int D>
Result<SolvedMotion> solve_fixed(const Problem& p) {
  const std::vector<Vertices<D>> vs = fixed_poses<D>(p);
  if (const int n = motion_order(p); n > 0) return order_n_motion<D>(p, vs, n);
  if (p.method == "order-3") {
    Result<OrderNMotion<D>> motion = solve_order_3_through_four<D>(vs, order_3_times(p));
    if (!motion) return motion.failure();
    return order_3_motion<D>(p, std::move(motion.value()));
  }
  if (p.method == "uam-spline") {
    Result<UamSpline<D>> spline = solve_uam_spline<D>(vs, p.key_times);
    if (!spline) return spline.failure();
    return SolvedMotion(std::make_shared<detail::FixedModel<D>>(
        p, std::make_shared<NamedUamSpline<D>>(std::move(spline.value())), false));
  }
  if (const std::optional<Method> method = parse_method(p.method)) {
    Result<ClosedFormMotion<D>> motion =
        p.key_times.empty()
            ? solve_closed_form<D>(*method, vs)
            : solve_uam_at_tau<D>(
                  vs, key_time_fraction({p.key_times[0], p.key_times[1], p.key_times[2]}));
    if (!motion) return motion.failure();
    return closed_form_motion<D>(p, std::move(motion.value()));
  }
  auto made = make_motion<D>(p.method, vs);
  if (!made) return made.failure();
  return SolvedMotion(std::make_shared<detail::FixedModel<D>>(p, std::move(made.value()), true));
}

// Every order-3 motion Newton reaches (solve_all_order_3_through_four): a list that may be
// incomplete, as `searched` says.
template <int D>
Result<SolvedBranches> solve_all_order_3(const Problem& p, const std::vector<Vertices<D>>& vs) {
  Result<OrderThreeList<D>> all = solve_all_order_3_through_four<D>(vs, order_3_times(p));
  if (!all) return all.failure();
  SolvedBranches out;
  out.complete = false;
  out.searched = std::move(all.value().searched);
  for (OrderThreeListed<D>& o : all.value().motions) {
    SolvedBranch b{
        order_3_motion<D>(p, std::move(o.motion)), {}, {}, {}, o.measure, o.is_default, 0, {}};
    out.motions.push_back(std::move(b));
  }
  return out;
}

// Every real order-n motion from rest within the root bound (solve_all_order_n_rest), n >= 3.
template <int D>
Result<SolvedBranches> solve_all_order_n(const Problem& p, const std::vector<Vertices<D>>& vs,
                                         int n) {
  Result<OrderNList<D>> all = solve_all_order_n_rest<D>(n, vs[0], vs[1]);
  if (!all) return all.failure();
  SolvedBranches out;
  out.complete = all->complete;
  out.searched = std::move(all.value().searched);
  for (OrderNListed<D>& o : all.value().motions)
    out.motions.push_back(SolvedBranch{SolvedMotion(from_rest_model<D>(p, std::move(o.motion))),
                                       {},
                                       {},
                                       {},
                                       o.measure,
                                       o.is_default,
                                       0,
                                       {}});
  return out;
}

template <int D>
Result<SolvedBranches> solve_all_fixed(const Problem& p) {
  const std::vector<Vertices<D>> vs = fixed_poses<D>(p);
  if (p.method == "order-3") return solve_all_order_3<D>(p, vs);
  if (const int n = motion_order(p); n > 0) return solve_all_order_n<D>(p, vs, n);
  const Method method = *parse_method(p.method);
  Result<BranchSet<D>> all =
      p.key_times.empty()
          ? solve_all_closed_form<D>(method, vs, p.bound)
          : solve_all_uam_at_tau<D>(
                vs, key_time_fraction({p.key_times[0], p.key_times[1], p.key_times[2]}));
  if (!all) return all.failure();
  SolvedBranches out;
  out.complete = all->complete;
  out.searched = std::move(all.value().searched);
  for (BranchMotion<D>& b : all.value().motions)
    out.motions.push_back(SolvedBranch{
        closed_form_motion<D>(p, std::move(b.motion)), std::move(b.eigenvalue), std::move(b.root),
        std::move(b.index), b.measure, b.is_default, b.family_parameters, std::move(b.family)});
  return out;
}

}  // namespace

Result<SolvedMotion> solve(const Problem& problem) {
  if (auto failure = check_problem(problem)) return *failure;
  if (problem.solver == Solver::kMatfun) {
    Result<reference::MatfunMotion> motion =
        reference::matfun_solve(*parse_method(problem.method), problem.poses);
    if (!motion) return motion.failure();
    return SolvedMotion(std::make_shared<detail::MatfunModel>(problem, std::move(motion.value())));
  }
  return problem.poses.front().rows() == 2 ? solve_fixed<2>(problem) : solve_fixed<3>(problem);
}

Result<SolvedBranches> solve_all(const Problem& problem) {
  if (auto failure = check_branch_problem(problem)) return *failure;
  return problem.poses.front().rows() == 2 ? solve_all_fixed<2>(problem)
                                           : solve_all_fixed<3>(problem);
}

}  // namespace uam
