#include "solver/order_n.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "solver/mittag_leffler.hpp"
#include "solver/solve.hpp"
#include "solver/spectrum.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace ml = mittag_leffler;

template <int D>
OrderNMotion<D>::OrderNMotion(int order, const Hom<D>& x, const Hom<D>& r, const Hom<D>& m_x,
                              bool principal, std::vector<Hom<D>> initial)
    : n_(order),
      x_(x),
      r_(r),
      r_inv_(r.inverse()),
      m_(with_last_row<D>(r_inv_ * m_x * r, 0.0)),
      generator_(m_x, homogeneous_spectrum<D>(m_x)),
      principal_(principal),
      initial_(std::move(initial)) {}

template <int D>
std::vector<Hom<D>> OrderNMotion<D>::initial_derivatives() const {
  std::vector<Hom<D>> out;
  for (const Hom<D>& d : initial_) out.push_back(with_last_row<D>(r_inv_ * d * r_, 0.0));
  return out;
}

template <int D>
Hom<D> OrderNMotion<D>::own(double t, int m) const {
  // d^m/dt^m c_k = c_(k-m): the kernel of index m - k (mittag_leffler.hpp).
  Hom<D> a = generator_(ml::MittagLefflerKernel(n_, t, m));
  for (std::size_t k = 1; k <= initial_.size(); ++k)
    a += initial_[k - 1] * generator_(ml::MittagLefflerKernel(n_, t, m - static_cast<int>(k)));
  return with_last_row<D>(a, m == 0 ? 1.0 : 0.0);
}

template <int D>
MotionState<D> OrderNMotion<D>::relative_state(double t) const {
  return {r_inv_ * own(t, 0) * r_, r_inv_ * own(t, 1) * r_, r_inv_ * own(t, 2) * r_};
}

template <int D>
MotionState<D> OrderNMotion<D>::state(double t) const {
  return {with_last_row<D>(x_ * own(t, 0) * r_, 1.0), with_last_row<D>(x_ * own(t, 1) * r_, 0.0),
          with_last_row<D>(x_ * own(t, 2) * r_, 0.0)};
}

template <int D>
Hom<D> OrderNMotion<D>::pose(double t) const {
  return with_last_row<D>(x_ * own(t, 0) * r_, 1.0);
}

namespace {

constexpr std::string_view kG1Name = "G1 = F0^-1 F1";

std::string order_function(int n) {
  if (n == 1) return "F_1^-1 = log";
  if (n == 2) return "F_2^-1 = arccosh^2";
  return "F_" + std::to_string(n) + "^-1";
}

std::string eigenvalue_text(cplx z) {
  std::ostringstream msg;
  msg.precision(17);
  if (z.imag() == 0.0)
    msg << z.real();
  else
    msg << z.real() << (z.imag() > 0 ? " + " : " - ") << std::abs(z.imag()) << "i";
  return msg.str();
}

// Whether z lies on the cut (-inf, lambda_c] of F_n^-1, or within rounding of it
// (thresholds::kCutRounding, as for the SAM and the UAMs: which side a rounded eigenvalue falls
// on is an accident).
bool on_cut(cplx z, double cut_end) {
  const double scale = std::max(1.0, std::abs(z));
  const double to_cut = distance_to_ray(z, cut_end);
  return to_cut <= thresholds::kCutRounding * scale;
}

// kappa_cut of the residual bound: (1 + |z - lambda_c|) / dist(z, cut) over the eigenvalues
// (the inverse's derivative grows like the inverse distance to the branch point), and for an
// eigenvalue on the continued branch the distance to the critical values that end its piece.
template <int D>
double cut_condition(int n, const Spectrum& s) {
  const double cut_end = ml::first_critical_point(n).value;
  double kappa = 1.0;
  for (int k = 0; k < D; ++k) {
    const cplx z = s.node[k];
    double reach = distance_to_ray(z, cut_end);
    if (z.imag() == 0.0 && z.real() <= cut_end)
      if (const auto root = ml::nearest_real_root(n, z.real())) reach = root->reach;
    kappa = std::max(kappa, (1.0 + std::abs(z - cut_end)) / reach);
  }
  return kappa;
}

// M_X = F_n^-1(X^-1 F1 R^-1) in the frame X (F0 = X R): the motion, unchecked.
template <int D>
Result<OrderNMotion<D>> solve_in_frame(int n, const Hom<D>& x, const Hom<D>& r,
                                       const Hom<D>& f1_right, Spectrum* spectrum) {
  const Hom<D> g = relative_motion<D>(x, f1_right);
  const auto beyond_range = [](std::string what) {
    return Failure{Reason::kInvalidInput,
                   what +
                       " overflows double precision: the poses differ in size by more than "
                       "its range"};
  };
  if (!g.allFinite()) return beyond_range(std::string(kG1Name));
  Spectrum s = homogeneous_spectrum<D>(g);
  const double cut_end = ml::first_critical_point(n).value;
  if (n >= 3 && s.has_pair && s.node[0].real() <= cut_end && on_cut(s.node[0], cut_end)) {
    // A pair within rounding of the cut is a real double eigenvalue there, rounded (G1 = -30 I
    // in any frame but its own): taken as the double eigenvalue it is, on the continued branch,
    // instead of principal values on either side of the cut, which differ by O(1) across it.
    s.node[0] = s.node[1] = s.node[0].real();
    s.has_pair = false;
  }
  bool principal = true;
  for (int k = 0; k < D; ++k) {
    const cplx z = s.node[k];
    if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
      return beyond_range("the eigenvalues of " + std::string(kG1Name));
    if (!on_cut(z, cut_end)) continue;
    if (n <= 2) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "the linear part of " << kG1Name << " has the eigenvalue " << eigenvalue_text(z)
          << (z.imag() == 0.0 && z.real() <= cut_end ? " on" : ", within rounding of,")
          << " the branch cut (-inf, " << cut_end << "] of " << order_function(n)
          << ", so no real principal M exists";
      return Failure{Reason::kNoRealSolution, msg.str()};
    }
    // n >= 3: a real eigenvalue on the cut takes its nearest real root; a pair within rounding
    // of the cut takes the principal values on either side (both real generators).
    if (z.imag() == 0.0 && z.real() <= cut_end) principal = false;
  }
  *spectrum = s;
  const Hom<D> m = with_last_row<D>(
      HomogeneousFunction<D>(g, s)(ml::MittagLefflerInverseKernel(n, !principal)), 0.0);
  if (!m.allFinite()) return beyond_range("M = " + order_function(n) + "(G1)");
  return OrderNMotion<D>(n, x, r, m, principal);
}

}  // namespace

template <int D>
double pose_residual_at_ends(const OrderNMotion<D>& motion, const Vertices<D>& p0,
                             const Vertices<D>& p1, double scale) {
  double worst = 0.0;
  for (const auto& [t, p] : {std::pair{0.0, &p0}, std::pair{1.0, &p1}}) {
    const Vertices<D> v = vertices_of<D>(motion.pose(t));
    worst = v.allFinite() ? std::max(worst, (v - *p).cwiseAbs().maxCoeff() / scale) : HUGE_VAL;
  }
  return worst;
}

template <int D>
double derivative_measure(const OrderNMotion<D>& motion) {
  constexpr int kMeasureIntervals = 32;  // Simpson's rule
  double sum = 0.0;
  for (int i = 0; i <= kMeasureIntervals; ++i) {
    const double s = static_cast<double>(i) / kMeasureIntervals;
    const double w = i == 0 || i == kMeasureIntervals ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * (motion.relative_state(s).pose * motion.local_derivative()).squaredNorm();
  }
  return sum / (3.0 * kMeasureIntervals);
}

template <int D>
Result<OrderNMotion<D>> solve_order_n_rest(int n, const Vertices<D>& p0, const Vertices<D>& p1) {
  if (n < ml::kMinOrder || n > ml::kMaxOrder)
    return Failure{Reason::kInvalidInput, "the order must lie in [1, 6], not " + std::to_string(n)};
  const auto f0 = world_from_local<D>(p0, "pose 0");
  if (!f0) return f0.failure();
  const auto f1 = world_from_local<D>(p1, "pose 1");
  if (!f1) return f1.failure();
  const double scale = configuration_scale<D>({p0, p1});
  Spectrum s;
  Result<OrderNMotion<D>> first = solve_in_frame<D>(n, *f0, Hom<D>::Identity(), *f1, &s);
  if (!first) return first;
  const double residual = pose_residual_at_ends<D>(*first, p0, p1, scale);
  if (residual <= thresholds::kPoseResidual * thresholds::kEps) return first;
  // Else again in the rigid frame of the first pose, and the closer of the two within the bound
  // of the poses' conditioning (thresholds::kConditionedResidual).
  const double kappa_f = std::max({1.0, frame_condition<D>(*f0), frame_condition<D>(*f1)});
  const double bound = std::min(
      thresholds::kConditionedResidual * thresholds::kEps * kappa_f * cut_condition<D>(n, s),
      thresholds::kMaxPoseResidual);
  const auto [x, r0] = rigid_frame<D>(*f0);
  Spectrum rigid_spectrum;
  Result<OrderNMotion<D>> again =
      solve_in_frame<D>(n, x, r0, right_divided<D>(*f1, r0), &rigid_spectrum);
  const double second = again ? pose_residual_at_ends<D>(*again, p0, p1, scale) : HUGE_VAL;
  if (second < residual && second <= bound) return again;
  if (residual <= bound) return first;
  return missed_poses_failure(std::min(residual, second), bound);
}

namespace {

// The order-3 motion through four poses at normalised times 0 < s1 < s2 < 1, as an equation in M
// alone (docs/math.md, "Through n + 1 poses"): for a given M, V and W follow linearly from P1
// and P2,
//   [V W] [[c1(s1), c1(s2)], [c2(s1), c2(s2)]] = [P1 - c0(s1), P2 - c0(s2)],
// and E(M) = c0(1) + V c1(1) + W c2(1) - P3 is what is left at the last pose (Pk = F0^-1 Fk).
// At equal steps (s1, s2 = 1/3, 2/3) Newton runs on the samples' recurrence instead,
//   E(M) = P2 3 F_3(M / 27) - P1 3 F_3(-M / 27) - (P3 - I),
// free of the linear solve: it converges from more of the seeds (264 against 226 of 300
// general four-pose sets, tests/test_order_n.cpp).
template <int D>
class FourPoseEquation {
 public:
  static constexpr int S = D + 1;
  static constexpr int kUnknowns = D * S;
  // Dynamic sizes for the Newton step, the linear system and its SVD: one instantiation of each
  // decomposition instead of one per fixed size (fixed 12 x 12 and 8 x 8 QR and SVD took this
  // file to 100 s at -O3; docs/building.md).
  using Vec = Eigen::VectorXd;
  using Block = Eigen::MatrixXd;

  FourPoseEquation(const std::array<Hom<D>, 4>& g, double s1, double s2)
      : g_(g), s_{s1, s2}, uniform_(s1 == 1.0 / 3.0 && s2 == 2.0 / 3.0) {}

  Vec residual(const Hom<D>& m) const {
    if (!uniform_) return at(m).residual;
    const HomogeneousFunction<D> f(m, homogeneous_spectrum<D>(m));
    return flat(g_[2] * f(ml::MittagLefflerKernel(3, 1.0 / 3.0, 0)) * 3.0 -
                g_[1] * f(ml::MittagLefflerKernel(3, -1.0 / 3.0, 0)) * 3.0 - g_[3] +
                Hom<D>::Identity());
  }

  struct At {
    Hom<D> v, w;
    Block b;  // the linear system's matrix
    Vec residual;
  };
  At at(const Hom<D>& m) const {
    const HomogeneousFunction<D> fm(m, homogeneous_spectrum<D>(m));
    const auto c = [&](double t, int k) { return fm(ml::MittagLefflerKernel(3, t, -k)); };
    At out;
    out.b.resize(2 * S, 2 * S);
    Eigen::MatrixXd rhs(S, 2 * S);
    for (int k = 0; k < 2; ++k) {
      out.b.template block<S, S>(0, k * S) = c(s_[k], 1);
      out.b.template block<S, S>(S, k * S) = c(s_[k], 2);
      rhs.template block<S, S>(0, k * S) = g_[k + 1] - c(s_[k], 0);
    }
    const Eigen::MatrixXd vw = out.b.transpose().colPivHouseholderQr().solve(rhs.transpose());
    out.v = with_last_row<D>(Hom<D>(vw.topRows(S).transpose()), 0.0);
    out.w = with_last_row<D>(Hom<D>(vw.bottomRows(S).transpose()), 0.0);
    out.residual = flat(c(1.0, 0) + out.v * c(1.0, 1) + out.w * c(1.0, 2) - g_[3]);
    if (!vw.allFinite()) out.residual.setConstant(HUGE_VAL);
    return out;
  }
  static Vec flat(const Hom<D>& x) {
    Vec v(kUnknowns);
    for (int i = 0; i < D; ++i)
      for (int j = 0; j <= D; ++j) v(i * S + j) = x(i, j);
    return v;
  }
  static Hom<D> unflat(const Vec& v) {
    Hom<D> x = Hom<D>::Zero();
    for (int i = 0; i < D; ++i)
      for (int j = 0; j <= D; ++j) x(i, j) = v(i * S + j);
    return x;
  }

  // Damped Newton with a forward-difference Jacobian (step kJacobianStep |M|: the columns keep
  // about half the digits, which Newton's convergence to the residual's rounding does not
  // need). Nothing where it stalls above kConverged or leaves double range.
  std::optional<Hom<D>> solve(Hom<D> m, double scale) const {
    constexpr double kJacobianStep = 1e-7;
    constexpr int kIterations = 60;
    // Converged: the residual at a few hundred eps of the relative motions' size (their own
    // rounding times the growth of F_3), or stalled within kConverged of it.
    const double done = 1e2 * thresholds::kEps * scale, kConverged = 1e4 * thresholds::kEps * scale;
    Vec e = residual(m);
    for (int it = 0; it < kIterations; ++it) {
      if (!e.allFinite()) return std::nullopt;
      if (e.norm() <= done) return m;
      const double h = kJacobianStep * std::max(1.0, m.cwiseAbs().maxCoeff());
      Eigen::MatrixXd jac(kUnknowns, kUnknowns);
      const Vec x = flat(m);
      for (int j = 0; j < kUnknowns; ++j) {
        Vec xj = x;
        xj(j) += h;
        jac.col(j) = (residual(unflat(xj)) - e) / h;
      }
      const Vec step = jac.colPivHouseholderQr().solve(-e);
      if (!step.allFinite()) return std::nullopt;
      double lambda = 1.0;
      bool moved = false;
      for (int halving = 0; halving < 12 && !moved; ++halving, lambda *= 0.5) {
        const Hom<D> trial = unflat(x + lambda * step);
        const Vec et = residual(trial);
        if (et.allFinite() && et.norm() < e.norm()) m = trial, e = et, moved = true;
      }
      if (!moved) break;
    }
    if (e.allFinite() && e.norm() <= kConverged) return m;
    return std::nullopt;
  }

 private:
  std::array<Hom<D>, 4> g_;
  std::array<double, 2> s_;
  bool uniform_;
};

// The four poses of an order-3 problem with what every candidate M is checked by: their frames,
// the relative motions, the equation, the seeds and the bar of the residual.
template <int D>
class FourPoseProblem {
 public:
  static Result<FourPoseProblem> make(const std::vector<Vertices<D>>& poses,
                                      std::array<double, 4> times) {
    if (poses.size() != 4)
      return Failure{Reason::kInvalidInput,
                     "order-3 takes 4 poses, not " + std::to_string(poses.size())};
    const double span = times[3] - times[0];
    const double s1 = (times[1] - times[0]) / span, s2 = (times[2] - times[0]) / span;
    if (!(0.0 < s1 && s1 < s2 && s2 < 1.0))
      return Failure{Reason::kInvalidInput, "order-3 takes four increasing times"};
    std::array<Hom<D>, 4> f, g;
    for (int k = 0; k < 4; ++k) {
      const auto frame = world_from_local<D>(poses[k], "pose " + std::to_string(k));
      if (!frame) return frame.failure();
      f[k] = *frame;
    }
    for (int k = 0; k < 4; ++k) g[k] = relative_motion<D>(f[0], f[k]);
    for (const Hom<D>& x : g)
      if (!x.allFinite())
        return Failure{Reason::kInvalidInput,
                       "the relative motions F0^-1 Fk overflow double precision: the poses differ "
                       "in size by more than its range"};
    return FourPoseProblem(poses, f, g, s1, s2);
  }

  // Seeds: the cubic through the poses, whose third derivative is 6 times their third divided
  // difference (27 (P3 - 3 P2 + 3 P1 - P0) at equal steps); the motion from rest through P0 and
  // P3; none.
  std::vector<Hom<D>> seeds() const {
    std::array<Hom<D>, 4> dd = g_;
    for (int level = 1; level < 4; ++level)
      for (int k = 3; k >= level; --k) dd[k] = (dd[k] - dd[k - 1]) / (s_[k] - s_[k - level]);
    std::vector<Hom<D>> out = {with_last_row<D>(6.0 * dd[3], 0.0)};
    if (auto rest = solve_order_n_rest<D>(3, poses_[0], poses_[3]))
      out.push_back(rest->local_derivative());
    out.push_back(Hom<D>::Zero());
    return out;
  }

  // Newton from `seed`, then the motion if it meets all four poses within the bar:
  // kConditionedResidual eps times the frames' condition and that of the linear system for V and
  // W (which amplifies the poses' rounding into V and W). *residual is what it missed by.
  std::optional<OrderNMotion<D>> from_seed(const Hom<D>& seed, double* residual) const {
    *residual = HUGE_VAL;
    const std::optional<Hom<D>> m = equation_.solve(seed, size_);
    if (!m) return std::nullopt;
    const auto solved = equation_.at(*m);
    OrderNMotion<D> motion(3, f_[0], Hom<D>::Identity(), *m, true, {solved.v, solved.w});
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      const Vertices<D> v = vertices_of<D>(motion.pose(s_[k]));
      worst = v.allFinite() ? std::max(worst, (v - poses_[k]).cwiseAbs().maxCoeff() / scale_)
                            : HUGE_VAL;
    }
    *residual = worst;
    const Eigen::JacobiSVD<typename FourPoseEquation<D>::Block> svd(solved.b);
    const double kappa_b =
        svd.singularValues()(0) / svd.singularValues()(svd.singularValues().size() - 1);
    const double bound = std::min(
        thresholds::kConditionedResidual * thresholds::kEps * kappa_ * std::max(1.0, kappa_b),
        thresholds::kMaxPoseResidual);
    if (worst <= bound) return motion;
    return std::nullopt;
  }

 private:
  FourPoseProblem(const std::vector<Vertices<D>>& poses, const std::array<Hom<D>, 4>& f,
                  const std::array<Hom<D>, 4>& g, double s1, double s2)
      : poses_(poses), f_(f), g_(g), s_{0.0, s1, s2, 1.0}, equation_(g, s1, s2) {
    for (const Hom<D>& x : g) size_ = std::max(size_, x.cwiseAbs().maxCoeff());
    scale_ = configuration_scale<D>(poses);
    kappa_ = std::max({frame_condition<D>(f[0]), frame_condition<D>(f[1]), frame_condition<D>(f[2]),
                       frame_condition<D>(f[3]), 1.0});
  }

  std::vector<Vertices<D>> poses_;
  std::array<Hom<D>, 4> f_, g_;
  std::array<double, 4> s_;
  FourPoseEquation<D> equation_;
  double size_ = 1.0, scale_ = 1.0, kappa_ = 1.0;
};

constexpr const char* kSeedsSearched =
    "Newton on M (V and W from the middle poses) from the cubic through the poses, the motion "
    "from rest and M = 0";

}  // namespace

template <int D>
Result<OrderNMotion<D>> solve_order_3_through_four(const std::vector<Vertices<D>>& poses,
                                                   std::array<double, 4> times) {
  Result<FourPoseProblem<D>> problem = FourPoseProblem<D>::make(poses, times);
  if (!problem) return problem.failure();
  double best = HUGE_VAL;
  for (const Hom<D>& seed : problem->seeds()) {
    double residual = HUGE_VAL;
    if (std::optional<OrderNMotion<D>> motion = problem->from_seed(seed, &residual)) return *motion;
    best = std::min(best, residual);
  }
  std::ostringstream msg;
  msg.precision(3);
  msg << "no order-3 motion found: " << kSeedsSearched;
  if (std::isfinite(best))
    msg << " converged only to motions that miss their poses (by " << best << " of their scale)";
  else
    msg << " did not converge";
  msg << "; no proof says that none exists";
  return Failure{Reason::kNotFound, msg.str()};
}

template <int D>
Result<OrderThreeList<D>> solve_all_order_3_through_four(const std::vector<Vertices<D>>& poses,
                                                         std::array<double, 4> times) {
  Result<FourPoseProblem<D>> problem = FourPoseProblem<D>::make(poses, times);
  if (!problem) return problem.failure();
  // The default's seeds first, so that the default motion is the first found; then the cubic's
  // seed moved by kExtraSeeds random generators with entries of sizes kSeedSizes (a fixed
  // random seed: the list is the same on every run).
  constexpr int kExtraSeeds = 48;
  constexpr std::array<double, 4> kSeedSizes = {1.0, 4.0, 16.0, 64.0};
  // Two Newton limits are one motion when their M agree to this relative amount: converged M
  // agree to ~1e-10, distinct motions differ by O(1).
  constexpr double kSameMotion = 1e-6;
  std::vector<Hom<D>> seeds = problem->seeds();
  const std::size_t default_seeds = seeds.size();
  const Hom<D> cubic = seeds.front();
  std::mt19937 rng(20261222);
  std::normal_distribution<double> normal;
  for (int i = 0; i < kExtraSeeds; ++i) {
    Hom<D> r = Hom<D>::Zero();
    for (int a = 0; a < D; ++a)
      for (int b = 0; b <= D; ++b) r(a, b) = normal(rng);
    seeds.push_back(cubic + kSeedSizes[i % kSeedSizes.size()] * r);
  }
  OrderThreeList<D> out;
  bool default_found = false;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    double residual = HUGE_VAL;
    std::optional<OrderNMotion<D>> motion = problem->from_seed(seeds[i], &residual);
    if (!motion) continue;
    const Hom<D>& m = motion->local_derivative();
    bool seen = false;
    for (const OrderThreeListed<D>& o : out.motions)
      seen = seen || (o.motion.local_derivative() - m).cwiseAbs().maxCoeff() <=
                         kSameMotion * (1.0 + m.cwiseAbs().maxCoeff());
    if (seen) continue;
    const bool is_default = !default_found && i < default_seeds;
    default_found = default_found || is_default;
    out.motions.push_back(OrderThreeListed<D>{*motion, derivative_measure<D>(*motion), is_default});
  }
  std::sort(out.motions.begin(), out.motions.end(),
            [](const OrderThreeListed<D>& a, const OrderThreeListed<D>& b) {
              return a.measure < b.measure;
            });
  out.searched = std::string(kSeedsSearched) + ", and from " + std::to_string(kExtraSeeds) +
                 " random moves of the cubic's seed of sizes 1 to 64: the list holds the distinct "
                 "motions these reached; no proof says that it holds every real one";
  return out;
}

template class OrderNMotion<2>;
template class OrderNMotion<3>;
template double pose_residual_at_ends<2>(const OrderNMotion<2>&, const Vertices<2>&,
                                         const Vertices<2>&, double);
template double pose_residual_at_ends<3>(const OrderNMotion<3>&, const Vertices<3>&,
                                         const Vertices<3>&, double);
template double derivative_measure<2>(const OrderNMotion<2>&);
template double derivative_measure<3>(const OrderNMotion<3>&);
template Result<OrderNMotion<2>> solve_order_n_rest<2>(int, const Vertices<2>&, const Vertices<2>&);
template Result<OrderNMotion<3>> solve_order_n_rest<3>(int, const Vertices<3>&, const Vertices<3>&);
template Result<OrderNMotion<2>> solve_order_3_through_four<2>(const std::vector<Vertices<2>>&,
                                                               std::array<double, 4>);
template Result<OrderNMotion<3>> solve_order_3_through_four<3>(const std::vector<Vertices<3>>&,
                                                               std::array<double, 4>);
template Result<OrderThreeList<2>> solve_all_order_3_through_four<2>(
    const std::vector<Vertices<2>>&, std::array<double, 4>);
template Result<OrderThreeList<3>> solve_all_order_3_through_four<3>(
    const std::vector<Vertices<3>>&, std::array<double, 4>);

}  // namespace uam
