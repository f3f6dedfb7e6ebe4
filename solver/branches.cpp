// Every real UAM through the poses (branches.hpp; docs/math.md, "Every real UAM").
#include "solver/branches.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <utility>

#include "solver/eigen_basis.hpp"
#include "solver/hyperbolic.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "solver/spectrum.hpp"

namespace uam {

namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre nodes and weights on [0, 1], by Newton's method on P_n from the Chebyshev
// guesses cos(pi (i + 3/4) / (n + 1/2)).
struct Quadrature {
  std::array<double, thresholds::kMeasureNodes> node{}, weight{};
  Quadrature() {
    constexpr int n = thresholds::kMeasureNodes;
    for (int i = 0; i < n; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
      for (int step = 0; step < 100; ++step) {
        double p0 = 1.0, p1 = x;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (x * p1 - p0) / (x * x - 1.0);
        const double dx = p1 / dp;
        x -= dx;
        if (std::abs(dx) <= 1e-16) break;
      }
      const auto u = static_cast<std::size_t>(i);
      node[u] = 0.5 * (1.0 - x);
      weight[u] = 1.0 / ((1.0 - x * x) * dp * dp);  // (2 / ((1 - x^2) P_n'^2)) / 2
    }
  }
};

const Quadrature& quadrature() {
  static const Quadrature q;
  return q;
}

// One eigenpair's column of a linear block's motion (branches.hpp, linear_acceleration_energy):
// A_l(t) p = x(t) = p cosh(t mu) + w sinh(t mu) / mu with mu^2 = lambda (either root: x is even
// in mu) and w = (Gb_l p - p cosh(mu)) (sinh(mu) / mu)^-1, so that x(0) = p and x(1) = Gb_l p.
template <int D>
struct EigenpairPath {
  Eigen::Matrix<cplx, D, 1> p, w;
  cplx mu;
  Eigen::Matrix<cplx, D, 1> at(double t) const {
    return p * std::cosh(t * mu) + w * (t * hyperbolic::sinhc(t * mu));
  }
};

// The path of (lambda, p), or nothing where sinh(mu) / mu vanishes (no block has it).
template <int D>
std::optional<EigenpairPath<D>> eigenpair_path(const Eigen::Matrix<cplx, D, 1>& p, cplx lambda,
                                               const Eigen::Matrix<double, D, D>& gb) {
  const cplx mu = std::sqrt(lambda);
  const cplx s1 = hyperbolic::sinhc(mu);
  if (s1 == 0.0) return std::nullopt;
  return EigenpairPath<D>{p, (gb.template cast<cplx>() * p - p * std::cosh(mu)) / s1, mu};
}

// A choice of arccosh values for a group of slots of the basis (one simple eigenvalue, a
// conjugate pair, or the eigenspace of a derogatory eigenvalue).
struct Option {
  std::vector<cplx> roots;  // theta per slot
  std::vector<int> index;   // per slot
  bool pair = false;        // slots 0 and 1 are a conjugate pair (roots[1] = conj roots[0])
  int family_parameters = 0;
  std::string family;
};

Option single(cplx root, int index) {
  Option o;
  o.roots = {root};
  o.index = {index};
  return o;
}

Option conjugate_pair(cplx root, int k) {
  Option o;
  o.roots = {root, std::conj(root)};
  o.index = {k, k};
  o.pair = true;
  return o;
}

// The real-K values of arccosh at a simple real eigenvalue lambda (branches.hpp), |Im| <= reach.
// Below -1 there are none, except within rounding of the branch point (kCutRounding, as
// branch_cut_failure decides it): a half turn given in any frame lands at -1 - 1e-16 as often
// as at -1 + 1e-16, and is taken at -1, arccosh = i pi (n + n % 2).
std::vector<Option> simple_real_options(double lambda, double reach) {
  if (lambda > 1.0) return {single(hyperbolic::principal_acosh(lambda), 0)};
  if (lambda < -1.0) {
    if (-1.0 - lambda > thresholds::kCutRounding * std::abs(lambda)) return {};
    lambda = -1.0;
  }
  const double phi = std::acos(lambda);
  std::vector<Option> out;
  double previous = -1.0;
  for (int n = 0;; ++n) {
    const double phi_n = kPi * (n + n % 2) + (n % 2 == 1 ? -phi : phi);
    if (!(phi_n <= reach)) break;
    if (phi_n != previous) out.push_back(single(cplx(0.0, phi_n), n));
    previous = phi_n;
  }
  return out;
}

// theta + 2 pi i k at the first member of a conjugate pair, its conjugate at the second,
// |Im| <= reach; k in the order 0, 1, -1, 2, -2, ...
std::vector<Option> pair_options(cplx lambda, double reach) {
  const cplx theta = hyperbolic::principal_acosh(lambda);
  const int turns = static_cast<int>(std::ceil((reach + std::abs(theta.imag())) / (2.0 * kPi)));
  std::vector<Option> out;
  for (int j = 0; j <= 2 * turns; ++j) {
    const int k = j % 2 == 1 ? (j + 1) / 2 : -(j / 2);
    const cplx r = theta + cplx(0.0, 2.0 * kPi * k);
    if (std::abs(r.imag()) <= reach) out.push_back(conjugate_pair(r, k));
  }
  return out;
}

// The options on an m-dimensional eigenspace of a derogatory real eigenvalue lambda: every
// multiset of the simple real values, and (m >= 2) a conjugate pair on a plane of it with a
// multiset of real values on the rest. The family's dimension is m^2 minus that of the
// centraliser of K there (sum of squared multiplicities; 2 for a pair).
std::vector<Option> eigenspace_options(double lambda, int m, double reach) {
  const std::vector<Option> reals = simple_real_options(lambda, reach);
  std::vector<Option> pairs;  // the non-real pairs: lambda > 1 (k >= 1) or lambda < -1 (k >= 0)
  if (lambda > 1.0 || lambda < -1.0) {
    const cplx theta = hyperbolic::principal_acosh(cplx(lambda, 0.0));
    for (int k = lambda > 1.0 ? 1 : 0;; ++k) {
      const cplx r = theta + cplx(0.0, 2.0 * kPi * k);
      if (!(std::abs(r.imag()) <= reach)) break;
      pairs.push_back(conjugate_pair(r, k));
    }
  }
  std::vector<Option> out;
  // Multisets of `count` reals from index `from` on, appended to `base`.
  auto multisets = [&](auto&& self, Option base, int count, std::size_t from) -> void {
    if (count == 0) {
      std::vector<std::pair<cplx, int>> mult;
      for (std::size_t i = base.pair ? 2 : 0; i < base.roots.size(); ++i) {
        auto it = std::find_if(mult.begin(), mult.end(),
                               [&](const auto& p) { return p.first == base.roots[i]; });
        if (it == mult.end())
          mult.push_back({base.roots[i], 1});
        else
          ++it->second;
      }
      int centraliser = base.pair ? 2 : 0;
      for (const auto& p : mult) centraliser += p.second * p.second;
      base.family_parameters = m * m - centraliser;
      base.family.clear();
      if (base.family_parameters > 0) {
        std::ostringstream f;
        f << "K = P K0 P^-1 for every invertible P that commutes with the linear block of X "
             "on the "
          << m << "-dimensional eigenspace of lambda = " << lambda
          << " (the eigen-directions of K within it are free): " << base.family_parameters
          << " parameters; shown for eigen-directions along a basis of that eigenspace";
        base.family = f.str();
      }
      out.push_back(std::move(base));
      return;
    }
    for (std::size_t j = from; j < reals.size(); ++j) {
      Option next = base;
      next.roots.push_back(reals[j].roots[0]);
      next.index.push_back(reals[j].index[0]);
      self(self, std::move(next), count - 1, j);
    }
  };
  multisets(multisets, Option{}, m, 0);
  for (const Option& p : pairs) multisets(multisets, p, m - 2, 0);
  return out;
}

// What every branch shares: the frames' relative motions, X = G1 or c and the scale s of
// sqrt K = s theta.
template <int D>
struct Setup {
  Method method;
  Hom<D> f0, x, gm, g1;
  double root_scale = 1.0;
};

// The UAM whose K has, on the columns of q (eigenvectors of X's linear block, eigenvalues
// lambda), the eigenvalues (s theta_i)^2, and on the corner 0; `pair`: slots 0 and 1 are a
// conjugate pair. Its translation column makes C(K / s^2) = X (branches.hpp): Q y with
// y_i = kappa_i / (lambda_i - 1) (Q^-1 u)_i. Nothing where kappa_i != 0 at lambda_i = 1 (the
// eigenvalue meets the corner's: no K of that branch moves the translation u there), nor for
// uam-mid where S(K / 4) = sinh(theta_i) / theta_i nearly vanishes (thresholds::kBranchMinSinh).
template <int D>
std::optional<ClosedFormMotion<D>> motion_on(const Setup<D>& s, const EigenBasis<D>& q,
                                             const std::array<cplx, D>& lambda,
                                             const std::array<cplx, D>& theta) {
  EigenBasis<D> b = q;
  typename EigenBasis<D>::CVec y =
      b.q_inv * s.x.template topRightCorner<D, 1>().template cast<cplx>();
  std::array<cplx, D> root;
  for (int i = 0; i < D; ++i) {
    const auto u = static_cast<std::size_t>(i);
    root[u] = s.root_scale * theta[u];
    const cplx kappa = root[u] * root[u];
    b.value[u] = kappa;
    if (s.method == Method::kUamMid &&
        std::abs(hyperbolic::sinhc(theta[u])) < thresholds::kBranchMinSinh)
      return std::nullopt;
    if (lambda[u] == cplx(1.0)) {
      if (kappa != cplx(0.0)) return std::nullopt;
      // d(s^2 arccosh^2)/dlambda at lambda = 1: 2 s^2 (as solve.cpp's principal branch).
      y(i) *= 2.0 * s.root_scale * s.root_scale;
    } else {
      y(i) *= kappa * hyperbolic::reciprocal(lambda[u] - 1.0);
    }
  }
  ClosedFormMotion<D> m =
      s.method == Method::kUamRest
          ? ClosedFormMotion<D>::from_rest_on(s.f0, b, y, root)
          : ClosedFormMotion<D>::through_midpoint_on(s.f0, b, y, root, s.gm, s.g1);
  if (!m.local_acceleration().allFinite() || !m.initial_velocity().allFinite()) return std::nullopt;
  return m;
}

// A derogatory eigenvalue of M: lambda with an eigenspace of dimension m >= 2, and a basis whose
// first m columns span it (orthonormal), the rest eigenvectors of the other eigenvalue.
template <int D>
struct Derogatory {
  double lambda = 0.0;
  int m = 0;
  Lin<D> basis;
  double other = 0.0;  // the remaining eigenvalue (3D, m = 2)
};

template <int D>
std::optional<Derogatory<D>> derogatory(const Lin<D>& m_lin, const Spectrum& s) {
  const double size = std::max(1.0, m_lin.cwiseAbs().maxCoeff());
  const double tol = thresholds::kDerogatoryRounding * size;
  const double mean = m_lin.trace() / D;
  if ((m_lin - mean * Lin<D>::Identity()).cwiseAbs().maxCoeff() <= tol)
    return Derogatory<D>{mean, D, Lin<D>::Identity(), 0.0};
  if constexpr (D == 3) {
    // The closest two eigenvalues, real, and M - lambda I of rank 1.
    int a = 0, b = 1;
    double best = HUGE_VAL;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const double d =
            std::abs(s.node[static_cast<std::size_t>(i)] - s.node[static_cast<std::size_t>(j)]);
        if (d < best) best = d, a = i, b = j;
      }
    const double lambda =
        0.5 * (s.node[static_cast<std::size_t>(a)] + s.node[static_cast<std::size_t>(b)]).real();
    const Lin<D> shifted = m_lin - lambda * Lin<D>::Identity();
    const Eigen::JacobiSVD<Lin<D>> svd(shifted, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto sigma = svd.singularValues();
    if (sigma(1) > tol || sigma(0) <= tol) return std::nullopt;
    // M - lambda I = sigma_0 u v^T: the eigenspace is v's orthogonal complement, u the other
    // eigenvector. Its eigenvalue is the spectrum's third node, real with the other two: the
    // value the principal solve decides existence on (lambda + sigma_0 v.u, from the SVD, rounds
    // at ~tol, which put a half turn's -1 + 3.5e-13 at -1 - 8.5e-13, past the branch point).
    Derogatory<D> d{lambda, 2, Lin<D>::Zero(), 0.0};
    d.basis.col(0) = svd.matrixV().col(1);
    d.basis.col(1) = svd.matrixV().col(2);
    d.basis.col(2) = svd.matrixU().col(0);
    d.other = s.node[static_cast<std::size_t>(3 - a - b)].real();
    if (std::abs(d.other - lambda) <= std::sqrt(tol)) return std::nullopt;  // also defective
    return d;
  }
  return std::nullopt;
}

// Real columns q, with slots 0 and 1 turned into the conjugate pair q0 - i q1, q0 + i q1 when
// `pair` (the eigenvectors of [[a, -b], [b, a]] on that plane, eigenvalues a +- i b).
template <int D>
EigenBasis<D> basis_of(const Lin<D>& q, bool pair) {
  EigenBasis<D> b;
  b.q = q.template cast<cplx>();
  if (pair) {
    b.q.col(0) = q.col(0).template cast<cplx>() - cplx(0.0, 1.0) * q.col(1).template cast<cplx>();
    b.q.col(1) = b.q.col(0).conjugate();
  }
  b.q_inv = b.q.inverse();
  b.pair = pair;
  return b;
}

}  // namespace

template <int D>
double acceleration_energy(const ClosedFormMotion<D>& m) {
  const Quadrature& q = quadrature();
  double sum = 0.0;
  for (std::size_t i = 0; i < q.node.size(); ++i)
    sum += q.weight[i] * m.relative_state(q.node[i]).acceleration.squaredNorm();
  return sum;
}

template <int D>
double linear_acceleration_energy(const Eigen::Matrix<cplx, D, D>& basis,
                                  const Eigen::Matrix<cplx, D, D>& basis_inverse,
                                  const Eigen::Matrix<cplx, D, 1>& eigenvalues,
                                  const Eigen::Matrix<double, D, D>& gb, int every) {
  using CMatrix = Eigen::Matrix<cplx, D, D>;
  std::array<EigenpairPath<D>, D> path;
  for (int j = 0; j < D; ++j) {
    const auto column = eigenpair_path<D>(basis.col(j), eigenvalues(j), gb);
    if (!column) return 0.0;
    path[static_cast<std::size_t>(j)] = *column;
  }
  const Quadrature& q = quadrature();
  const auto stride = static_cast<std::size_t>(std::max(every, 1));
  double sum = 0.0;
  for (std::size_t i = stride / 2; i < q.node.size(); i += stride) {
    CMatrix m;
    for (int j = 0; j < D; ++j)
      m.col(j) = path[static_cast<std::size_t>(j)].at(q.node[i]) * eigenvalues(j);
    // A_l K_l is real: the imaginary part is rounding.
    sum += q.weight[i] * (m * basis_inverse).real().squaredNorm();
  }
  return std::isfinite(sum) ? sum : 0.0;
}

template <int D>
double eigenpair_acceleration_energy(const Eigen::Matrix<cplx, D, 1>& p, cplx lambda,
                                     const Eigen::Matrix<double, D, D>& gb) {
  const double p_norm = p.squaredNorm();
  const auto path = eigenpair_path<D>(p, lambda, gb);
  if (!path || p_norm == 0.0) return 0.0;
  const Quadrature& q = quadrature();
  double sum = 0.0;
  for (std::size_t i = 0; i < q.node.size(); ++i)
    sum += q.weight[i] * path->at(q.node[i]).squaredNorm();
  sum *= std::norm(lambda) / p_norm;
  return std::isfinite(sum) ? sum : 0.0;
}

template <int D>
double pose_miss(const ClosedFormMotion<D>& m, const std::vector<Vertices<D>>& poses,
                 const std::vector<double>& times) {
  const double scale = configuration_scale<D>(poses);
  double worst = 0.0;
  for (std::size_t i = 0; i < poses.size() && i < times.size(); ++i) {
    const Vertices<D> v = m.vertices(times[i]);
    if (!v.allFinite()) return HUGE_VAL;
    worst = std::max(worst, (v - poses[i]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

// solve_all_closed_form with the principal solve's result already in hand (solve_closed_form
// and classify have it).
template <int D>
Result<BranchSet<D>> enumerate_branches(Method method, const std::vector<Vertices<D>>& poses,
                                        double bound,
                                        const Result<ClosedFormMotion<D>>& principal) {
  if (method == Method::kSam)
    return Failure{Reason::kInvalidInput,
                   "every branch is listed for uam-rest and uam-mid only, not for sam"};
  if (!(bound >= 0.0 && bound <= thresholds::kMaxBranchBound))
    return Failure{Reason::kInvalidInput, "the branch bound must lie in [0, 16 pi]"};
  const auto argument = closed_form_argument<D>(method, poses);
  if (!argument) return argument.failure();
  if (!principal && (principal.failure().reason == Reason::kInvalidInput ||
                     principal.failure().reason == Reason::kDegeneratePose))
    return principal.failure();

  // X and what the branches share, in the first pose's frame.
  const bool mid = method == Method::kUamMid;
  const Hom<D> f0 = *world_from_local<D>(poses[0], "pose 0");
  Setup<D> s{method, f0, *argument, Hom<D>::Zero(), Hom<D>::Zero()};
  if (mid) {
    const FrameInverse<D> inv0 = inverse_of<D>(f0);
    s.gm = relative_motion<D>(inv0, *world_from_local<D>(poses[1], "pose 1"));
    s.g1 = relative_motion<D>(inv0, *world_from_local<D>(poses[2], "pose 2"));
    s.root_scale = 2.0;
  }
  const std::vector<double> times =
      mid ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.0, 1.0};
  double miss_bound = closed_form_residual_bound<D>(method, poses);
  const double reach = kPi + bound;
  const Lin<D> m_lin = s.x.template topLeftCorner<D, D>();
  const Spectrum spectrum = homogeneous_spectrum<D>(s.x);

  BranchSet<D> out;
  std::ostringstream searched;
  searched.precision(6);
  searched << "branches with |Im arccosh| <= pi + " << bound << " at the eigenvalues of "
           << (mid ? "c = Fm^-1 (F0 + F1) / 2" : "G1 = F0^-1 F1") << " (";
  for (int i = 0; i < D; ++i)
    searched << (i ? ", " : "") << spectrum.node[static_cast<std::size_t>(i)];
  searched << ")";

  // The groups of slots and their options, on a basis of eigenvectors.
  std::vector<std::vector<Option>> groups;
  EigenBasis<D> basis;
  std::array<cplx, D> lambda{};
  // Eigenvalues lost to overflow (extreme poses) admit no arccosh: the principal answer only.
  bool finite = true;
  for (int i = 0; i < D; ++i) {
    const cplx node = spectrum.node[static_cast<std::size_t>(i)];
    finite = finite && std::isfinite(node.real()) && std::isfinite(node.imag());
  }
  const std::optional<Derogatory<D>> dero = finite ? derogatory<D>(m_lin, spectrum) : std::nullopt;
  std::optional<EigenBasis<D>> built;  // the eigenbasis, where no eigenvalue is repeated
  if (dero) {
    groups.push_back(eigenspace_options(dero->lambda, dero->m, reach));
    for (int i = 0; i < dero->m; ++i) lambda[static_cast<std::size_t>(i)] = dero->lambda;
    if (dero->m < D) {
      groups.push_back(simple_real_options(dero->other, reach));
      lambda[D - 1] = dero->other;
    }
    searched << "; the eigenvalue " << dero->lambda << " has " << dero->m
             << " independent eigenvectors: non-primary branches form families";
  } else if (finite &&
             (built = eigen_basis<D>(m_lin, spectrum, thresholds::kMaxBranchBasisCondition))) {
    const EigenBasis<D>* b = &*built;
    basis = *b;
    const double kappa = basis_condition<D>(basis);
    miss_bound = std::max(miss_bound, basis_pose_bound(kappa));
    for (int i = 0; i < D; ++i) {
      const auto u = static_cast<std::size_t>(i);
      lambda[u] = b->value[u];
      if (i == 1 && b->pair) continue;
      groups.push_back(i == 0 && b->pair ? pair_options(b->value[0], reach)
                                         : simple_real_options(b->value[u].real(), reach));
    }
  } else {
    // A nearly repeated eigenvalue with an ill-conditioned eigenbasis: only the principal
    // branch (solve_closed_form's divided differences) is available.
    out.complete = false;
    searched << (finite ? "; the eigenbasis is ill-conditioned (a nearly repeated eigenvalue), so "
                          "only the principal branch was tried"
                        : "; the eigenvalues are not finite, so only the principal branch was "
                          "tried");
    if (!principal) return principal.failure();
    BranchMotion<D> p{*principal, {}, {}, {}, acceleration_energy<D>(*principal), true, 0, {}};
    out.motions.push_back(std::move(p));
    out.miss_bound = miss_bound;
    out.searched = searched.str();
    return out;
  }
  for (const auto& g : groups)
    if (g.empty()) {
      // A simple real eigenvalue below -1: no real K on any branch (branches.hpp).
      const std::string why =
          "; nor does any other branch: a real eigenvalue below -1 with a single eigenvector "
          "has no real arccosh on any branch (docs/math.md, \"Every real UAM\")";
      if (!principal) return Failure{principal.failure().reason, principal.failure().message + why};
      return Failure{Reason::kNoRealSolution, "no real UAM: " + searched.str() + why};
    }

  // Every combination of the groups' options.
  int rejected = 0, unbuilt = 0;
  std::vector<std::size_t> pick(groups.size(), 0);
  for (bool more = true; more;) {
    std::array<cplx, D> theta{};
    std::vector<int> index;
    int family = 0;
    std::string family_text;
    std::size_t slot = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const Option& o = groups[g][pick[g]];
      for (std::size_t j = 0; j < o.roots.size(); ++j) {
        theta[slot + j] = o.roots[j];
        index.push_back(o.index[j]);
      }
      slot += o.roots.size();
      family += o.family_parameters;
      if (!o.family.empty()) family_text = o.family;
    }
    const bool pair_basis = dero && groups[0][pick[0]].pair;
    // The principal branch (every index 0, one value on a derogatory eigenspace) is the motion
    // solve_closed_form returns, where it exists; every other branch is built on the basis.
    const bool is_principal = principal && family == 0 &&
                              std::all_of(index.begin(), index.end(), [](int k) { return k == 0; });
    std::optional<ClosedFormMotion<D>> motion;
    if (is_principal) {
      motion = *principal;
    } else {
      const EigenBasis<D> q = dero ? basis_of<D>(dero->basis, pair_basis) : basis;
      motion = motion_on<D>(s, q, lambda, theta);
      if (!motion) ++unbuilt;
      if (motion && !(pose_miss<D>(*motion, poses, times) <= miss_bound)) {
        motion.reset();
        ++rejected;
      }
    }
    if (motion) {
      BranchMotion<D> bm{*motion,      {},     {},         index, acceleration_energy<D>(*motion),
                         is_principal, family, family_text};
      bm.eigenvalue.assign(lambda.begin(), lambda.end());
      bm.root.assign(theta.begin(), theta.end());
      out.motions.push_back(std::move(bm));
    }
    more = false;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (++pick[g] < groups[g].size()) {
        more = true;
        break;
      }
      pick[g] = 0;
    }
  }
  std::stable_sort(out.motions.begin(), out.motions.end(),
                   [](const auto& a, const auto& b) { return a.measure < b.measure; });
  // The default: the principal motion (marked above) where it exists, else the least measure
  // (an isolated motion before a family's representative).
  if (!principal && !out.motions.empty()) {
    auto chosen = std::find_if(out.motions.begin(), out.motions.end(),
                               [](const auto& bm) { return bm.family_parameters == 0; });
    (chosen == out.motions.end() ? out.motions.front() : *chosen).is_default = true;
  }
  if (rejected + unbuilt > 0) {
    out.complete = false;
    searched << "; " << rejected << " branch(es) missed their poses beyond the bound their "
             << "conditioning allows, " << unbuilt
             << " could not be built (an eigenvalue at 1 off the principal branch, or for uam-mid "
                "at +-1, where the poses do not determine V)";
  }
  searched << "; " << out.motions.size() << " real UAM(s) found";
  out.miss_bound = miss_bound;
  out.searched = searched.str();
  return out;
}

template <int D>
Result<BranchSet<D>> solve_all_closed_form(Method method, const std::vector<Vertices<D>>& poses,
                                           double bound) {
  return enumerate_branches<D>(method, poses, bound, solve_principal<D>(method, poses));
}

template <int D>
Result<ClosedFormMotion<D>> solve_closed_form(Method m, const std::vector<Vertices<D>>& poses) {
  Result<ClosedFormMotion<D>> principal = solve_principal<D>(m, poses);
  if (principal || principal.failure().reason != Reason::kNoRealSolution) return principal;
  const auto all = enumerate_branches<D>(m, poses, thresholds::kBranchBound, principal);
  if (all)
    for (const BranchMotion<D>& b : all->motions)
      if (b.is_default) return b.motion;
  return principal;
}

template <int D>
std::optional<Failure> classify(Method m, const std::vector<Vertices<D>>& poses) {
  std::optional<Failure> fail = classify_principal<D>(m, poses);
  if (!fail || fail->reason != Reason::kNoRealSolution || m == Method::kSam) return fail;
  const auto all = solve_all_closed_form<D>(m, poses);
  if (all && !all->motions.empty()) return std::nullopt;
  return fail;
}

#define UAM_INSTANTIATE(D)                                                                        \
  template double acceleration_energy<D>(const ClosedFormMotion<D>&);                             \
  template double linear_acceleration_energy<D>(                                                  \
      const Eigen::Matrix<cplx, D, D>&, const Eigen::Matrix<cplx, D, D>&,                         \
      const Eigen::Matrix<cplx, D, 1>&, const Eigen::Matrix<double, D, D>&, int);                 \
  template double eigenpair_acceleration_energy<D>(const Eigen::Matrix<cplx, D, 1>&, cplx,        \
                                                   const Eigen::Matrix<double, D, D>&);           \
  template double pose_miss<D>(const ClosedFormMotion<D>&, const std::vector<Vertices<D>>&,       \
                               const std::vector<double>&);                                       \
  template Result<BranchSet<D>> solve_all_closed_form<D>(Method, const std::vector<Vertices<D>>&, \
                                                         double);                                 \
  template Result<ClosedFormMotion<D>> solve_closed_form<D>(Method,                               \
                                                            const std::vector<Vertices<D>>&);     \
  template std::optional<Failure> classify<D>(Method, const std::vector<Vertices<D>>&);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam
