#include "reference/least_squares.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "reference/fit_support.hpp"
#include "reference/ode.hpp"

namespace uam::reference {

namespace {

// Terms of the series on |X| <= 1: the tail after 1/(2*12)! is below 1e-24.
constexpr int kSeriesTerms = 12;
// Two solutions are the same branch when their K differ by less than this relative amount:
// converged fits agree to ~1e-10, distinct branches differ by O(1) (an extra turn, docs/math.md).
constexpr double kSameBranch = 1e-6;

// A(t) = C(t) + V S(t) by the doubled power series (header comment).
template <int D, typename T>
Eigen::Matrix<T, D + 1, D + 1> pose_at(const Eigen::Matrix<T, D + 1, D + 1>& k,
                                       const Eigen::Matrix<T, D + 1, D + 1>& v, double t) {
  using M = Eigen::Matrix<T, D + 1, D + 1>;
  const M id = M::Identity();
  M x = (t * t) * k;
  double norm = 0.0;
  for (int c = 0; c <= D; ++c) {
    double col = 0.0;
    for (int r = 0; r <= D; ++r) col += std::abs(value_of(x(r, c)));
    norm = std::max(norm, col);
  }
  int doublings = 0;
  while (norm > 1.0 && doublings < 60) {
    norm /= 4.0;
    x /= T(4.0);
    ++doublings;
  }
  M c = id, s_over_t = id, term = id;  // C and S / t on X = t^2 K / 4^j
  double even = 1.0, odd = 1.0;        // (2n)! and (2n+1)!
  for (int n = 1; n <= kSeriesTerms; ++n) {
    term = term * x;
    even *= (2.0 * n - 1.0) * (2.0 * n);
    odd *= (2.0 * n) * (2.0 * n + 1.0);
    c += term / T(even);
    s_over_t += term / T(odd);
  }
  M sh = (t / std::ldexp(1.0, doublings)) * s_over_t;
  for (int i = 0; i < doublings; ++i) {
    sh = T(2.0) * c * sh;
    c = T(2.0) * c * c - id;
  }
  return c + v * sh;
}

template <int D>
struct PoseMisfit {
  static constexpr int kUnknowns = D * (D + 1);
  Hom<D> gm, g1;
  bool through_midpoint;
  double tau;  // the intermediate pose's time

  template <typename T>
  static Eigen::Matrix<T, D + 1, D + 1> unpack(const T* x) {
    Eigen::Matrix<T, D + 1, D + 1> m = Eigen::Matrix<T, D + 1, D + 1>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) m(r, c) = x[r * (D + 1) + c];
    return m;
  }

  template <typename T>
  bool operator()(const T* k_data, const T* v_data, T* residual) const {
    const auto k = unpack(k_data), v = unpack(v_data);
    int i = 0;
    auto add = [&](const Eigen::Matrix<T, D + 1, D + 1>& a, const Hom<D>& g) {
      for (int r = 0; r < D; ++r)
        for (int c = 0; c <= D; ++c) residual[i++] = a(r, c) - T(g(r, c));
    };
    if (through_midpoint) add(pose_at<D, T>(k, v, tau), gm);
    add(pose_at<D, T>(k, v, 1.0), g1);
    return true;
  }
};

template <int D>
double worst_misfit(const Hom<D>& k, const Hom<D>& v, const Hom<D>& gm, const Hom<D>& g1, bool mid,
                    double tau) {
  double w = (pose_at<D, double>(k, v, 1.0) - g1).cwiseAbs().maxCoeff();
  if (mid) w = std::max(w, (pose_at<D, double>(k, v, tau) - gm).cwiseAbs().maxCoeff());
  return std::isfinite(w) ? w : HUGE_VAL;
}

template <int D>
struct Relative {
  Hom<D> gm, g1;
};

template <int D>
Relative<D> relative_motions(Method method, const std::vector<Vertices<D>>& poses) {
  const Hom<D> f0_inv = frame_of<D>(poses.front()).inverse();
  Relative<D> r;
  r.g1 = f0_inv * frame_of<D>(poses.back());
  r.gm = method == Method::kUamMid ? Hom<D>(f0_inv * frame_of<D>(poses[1])) : r.g1;
  return r;
}

template <int D>
Result<Fit<D>> solve_from(Method method, const Relative<D>& rel, const Hom<D>& k0, const Hom<D>& v0,
                          double tau = 0.5) {
  constexpr int n = PoseMisfit<D>::kUnknowns;
  const bool mid = method == Method::kUamMid;
  double k[n], v[n];
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= D; ++c) {
      k[r * (D + 1) + c] = k0(r, c);
      v[r * (D + 1) + c] = mid ? v0(r, c) : 0.0;
    }
  ceres::Problem problem;
  auto* functor = new PoseMisfit<D>{rel.gm, rel.g1, mid, tau};
  ceres::CostFunction* cost =
      mid ? static_cast<ceres::CostFunction*>(
                new ceres::AutoDiffCostFunction<PoseMisfit<D>, 2 * n, n, n>(functor))
          : new ceres::AutoDiffCostFunction<PoseMisfit<D>, n, n, n>(functor);
  problem.AddResidualBlock(cost, nullptr, k, v);
  if (!mid) problem.SetParameterBlockConstant(v);
  ceres::Solver::Summary summary;
  ceres::Solve(fit_options(200), &problem, &summary);

  Fit<D> fit;
  fit.k = PoseMisfit<D>::unpack(k);
  fit.v = PoseMisfit<D>::unpack(v);
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.misfit = worst_misfit<D>(fit.k, fit.v, rel.gm, rel.g1, mid, tau);
  if (fit.misfit <= kFitConverged * (1.0 + rel.g1.cwiseAbs().maxCoeff())) return fit;
  return Failure{Reason::kIllConditioned, "misfit " + std::to_string(fit.misfit) + " after " +
                                              std::to_string(fit.iterations) +
                                              " iterations: " + summary.message};
}

}  // namespace

template <int D>
Result<Fit<D>> fit_motion(Method method, const std::vector<Vertices<D>>& poses,
                          const Hom<D>* start_k, const Hom<D>* start_v) {
  if (method == Method::kSam || static_cast<int>(poses.size()) != pose_count(method))
    return Failure{Reason::kInvalidInput,
                   "the least-squares reference fits uam-rest (2 poses) or uam-mid (3 poses)"};
  const Relative<D> rel = relative_motions<D>(method, poses);
  const bool mid = method == Method::kUamMid;
  const Hom<D> id = Hom<D>::Identity();
  Hom<D> k0 = mid ? Hom<D>(4.0 * (id - 2.0 * rel.gm + rel.g1)) : Hom<D>(2.0 * (rel.g1 - id));
  Hom<D> v0 = mid ? Hom<D>(4.0 * rel.gm - 3.0 * id - rel.g1) : Hom<D>::Zero();
  if (start_k) k0 = *start_k;
  if (start_v) v0 = *start_v;
  k0.row(D).setZero();
  v0.row(D).setZero();
  return solve_from<D>(method, rel, k0, v0);
}

template <int D>
Result<Fit<D>> fit_at_key_time(const std::vector<Vertices<D>>& poses, double tau,
                               const Hom<D>* start_k, const Hom<D>* start_v) {
  if (poses.size() != 3 || !(tau > 0.0 && tau < 1.0))
    return Failure{
        Reason::kInvalidInput,
        "the key-time fit takes 3 poses and an intermediate time strictly inside (0, 1)"};
  const Relative<D> rel = relative_motions<D>(Method::kUamMid, poses);
  // The parabola I + V s + K s^2 / 2 through Ga at s = tau and Gb at s = 1.
  const Hom<D> id = Hom<D>::Identity();
  Hom<D> k0 = 2.0 * (rel.gm - id - tau * (rel.g1 - id)) / (tau * (tau - 1.0));
  Hom<D> v0 = rel.g1 - id - 0.5 * k0;
  if (start_k) k0 = *start_k;
  if (start_v) v0 = *start_v;
  k0.row(D).setZero();
  v0.row(D).setZero();
  return solve_from<D>(Method::kUamMid, rel, k0, v0, tau);
}

template <int D>
std::vector<Branch<D>> multistart(Method method, const std::vector<Vertices<D>>& poses, int starts,
                                  unsigned seed) {
  if (method == Method::kSam || static_cast<int>(poses.size()) != pose_count(method)) return {};
  const Relative<D> rel = relative_motions<D>(method, poses);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  // log-uniform sizes from 0.1 to (4 pi)^2: an extra turn adds 4 pi to sqrt(-K) (docs/math.md).
  std::uniform_real_distribution<double> log_size(
      std::log(0.1), std::log(16.0 * std::numbers::pi * std::numbers::pi));
  std::vector<Branch<D>> found;
  for (int s = 0; s < starts; ++s) {
    const double size = std::exp(log_size(rng));
    Hom<D> k0 = Hom<D>::Zero(), v0 = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) {
        k0(r, c) = size * normal(rng) / std::sqrt(double(D));
        v0(r, c) = std::sqrt(size) * normal(rng) / std::sqrt(double(D));
      }
    const Result<Fit<D>> converged =
        solve_from<D>(method, rel, k0, method == Method::kUamMid ? v0 : Hom<D>::Zero());
    if (!converged) continue;
    const Fit<D>& fit = *converged;
    auto same = std::find_if(found.begin(), found.end(), [&](const Branch<D>& b) {
      return (b.fit.k - fit.k).cwiseAbs().maxCoeff() <=
             kSameBranch * (1.0 + fit.k.cwiseAbs().maxCoeff());
    });
    if (same != found.end()) {
      ++same->found;
      continue;
    }
    Branch<D> b;
    b.fit = fit;
    b.found = 1;
    const auto path = integrate_motion<D>(fit.k, fit.v, {0.5, 1.0}, OdeOptions{});
    b.ode_misfit = (path[1] - rel.g1).cwiseAbs().maxCoeff();
    if (method == Method::kUamMid)
      b.ode_misfit = std::max(b.ode_misfit, (path[0] - rel.gm).cwiseAbs().maxCoeff());
    found.push_back(b);
  }
  std::sort(found.begin(), found.end(),
            [](const Branch<D>& a, const Branch<D>& b) { return a.fit.k.norm() < b.fit.k.norm(); });
  return found;
}

#define UAM_INSTANTIATE(D)                                                                      \
  template Result<Fit<D>> fit_motion<D>(Method, const std::vector<Vertices<D>>&, const Hom<D>*, \
                                        const Hom<D>*);                                         \
  template std::vector<Branch<D>> multistart<D>(Method, const std::vector<Vertices<D>>&, int,   \
                                                unsigned);                                      \
  template Result<Fit<D>> fit_at_key_time<D>(const std::vector<Vertices<D>>&, double,           \
                                             const Hom<D>*, const Hom<D>*);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam::reference
