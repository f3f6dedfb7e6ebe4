#include "solver/order_n_branches.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "solver/mittag_leffler.hpp"
#include "solver/pose.hpp"
#include "solver/thresholds.hpp"

namespace uam {

namespace ml = mittag_leffler;

namespace {

using cplx = std::complex<double>;
// Real eigenvalues closer than this (relative) are one repeated eigenvalue, which keeps one root
// (two roots on different pieces of F_n^-1 would make M's eigenvector matrix as ill-conditioned
// as the eigenvalues are close); eigenvalues within it of 1 meet the corner's 1, whose root is 0.
constexpr double kDistinct = 1e-6;
// Steps per unit of y = |x|^(1/n) in the scan for sign changes of F_n(-y^n) - lambda. For large
// y, F_n(-y^n) ~ (2 / n) exp(y cos(pi / n)) cos(y sin(pi / n)), so its oscillations (and the
// roots for a given lambda) lie pi / sin(pi / n) apart in y: 3.6 at n = 3, more at higher n.
// 64 steps per unit separate them with room to spare.
constexpr int kScanSteps = 64;
// Combinations listed at most (three real eigenvalues with five roots each give 125).
constexpr std::size_t kMaxCombinations = 1000;

// The real roots of F_n(x) = lambda with |x|^(1/n) <= kOrderRootBound, by a scan in y with
// x = -y^n (the negative axis) or y^n (the positive, where F_n increases) and bisection.
std::vector<double> real_roots(int n, double lambda) {
  std::vector<double> out;
  const auto f = [&](double x) { return ml::derivatives(n, cplx(x)).value.real() - lambda; };
  for (const double side : {-1.0, 1.0}) {
    const int steps = static_cast<int>(kScanSteps * kOrderRootBound);
    double y0 = 0.0, f0 = f(0.0);
    for (int i = 1; i <= steps; ++i) {
      const double y1 = kOrderRootBound * i / steps;
      const double f1 = f(side * std::pow(y1, n));
      if ((f0 <= 0.0) != (f1 <= 0.0) || f1 == 0.0) {
        double a = y0, b = y1, fa = f0;
        for (int it = 0; it < 200 && b - a > 4e-16 * b; ++it) {
          const double m = 0.5 * (a + b), fm = f(side * std::pow(m, n));
          if ((fa <= 0.0) == (fm <= 0.0))
            a = m, fa = fm;
          else
            b = m;
        }
        const double x = side * std::pow(0.5 * (a + b), n);
        if (out.empty() || std::abs(x - out.back()) > 1e-12 * (1.0 + std::abs(x))) out.push_back(x);
      }
      y0 = y1, f0 = f1;
    }
  }
  return out;
}

}  // namespace

template <int D>
Result<OrderNList<D>> solve_all_order_n_rest(int n, const Vertices<D>& p0, const Vertices<D>& p1) {
  if (n < 3 || n > ml::kMaxOrder)
    return Failure{Reason::kInvalidInput,
                   "every real root is listed from order 3 to 6 (order 2: uam-rest with "
                   "\"branches\": \"all\")"};
  Result<OrderNMotion<D>> principal = solve_order_n_rest<D>(n, p0, p1);
  if (!principal) return principal.failure();
  const Hom<D> f0 = principal->world_from_local0();
  const Hom<D> g1 = relative_motion<D>(f0, *world_from_local<D>(p1, "pose 1"));
  const double scale = configuration_scale<D>({p0, p1});
  const Hom<D>& m0 = principal->local_derivative();

  // The homogeneous G1's eigenvalues and spectral projectors P_k = v_k w_k^T (w = V^-1 rows).
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen{Eigen::MatrixXd(g1)};
  const Eigen::VectorXcd lambda = eigen.eigenvalues();
  const Eigen::MatrixXcd v = eigen.eigenvectors();
  const Eigen::MatrixXcd w = v.inverse();
  const double kappa_v = v.norm() * w.norm();
  OrderNList<D> out;
  out.complete = v.allFinite() && w.allFinite();
  struct Choice {
    int k;                      // the eigenvalue
    std::vector<double> roots;  // its real roots; [0] its root in the default motion
  };
  std::vector<Choice> choices;
  const ml::MittagLefflerInverseKernel chosen(n, true);
  int corner_ones = 0;
  for (int k = 0; k <= D; ++k) {
    const cplx z = lambda(k);
    if (std::abs(z - 1.0) <= kDistinct) {
      ++corner_ones;
      continue;
    }
    if (z.imag() != 0.0) {
      out.complete = false;  // complex roots beyond the principal one are not searched
      continue;
    }
    bool repeated = false;
    for (int j = 0; j <= D; ++j)
      repeated = repeated || (j != k && std::abs(lambda(j) - z) <= kDistinct * (1.0 + std::abs(z)));
    if (repeated) {
      out.complete = false;
      continue;
    }
    std::vector<double> roots = real_roots(n, z.real());
    const double x0 = chosen.value(z).real();
    std::sort(roots.begin(), roots.end(),
              [&](double a, double b) { return std::abs(a - x0) < std::abs(b - x0); });
    if (roots.empty()) continue;
    choices.push_back({k, roots});
  }
  if (corner_ones > 1) out.complete = false;  // an eigenvalue of the linear part at 1

  const double kappa_f =
      std::max({1.0, frame_condition<D>(f0), frame_condition<D>(*world_from_local<D>(p1, "p1"))});
  std::vector<std::size_t> at(choices.size(), 0);
  std::size_t declined = 0, combinations = 0;
  for (bool more = true; more && combinations < kMaxCombinations; ++combinations) {
    Eigen::MatrixXcd change = Eigen::MatrixXcd::Zero(D + 1, D + 1);
    std::vector<double> roots;
    double largest = 1.0;
    for (std::size_t c = 0; c < choices.size(); ++c) {
      const double x = choices[c].roots[at[c]];
      roots.push_back(x);
      largest = std::max(largest, std::abs(x));
      if (at[c] != 0) {
        const int k = choices[c].k;
        change += (x - choices[c].roots[0]) * v.col(k) * w.row(k);
      }
    }
    const bool is_default = std::all_of(at.begin(), at.end(), [](std::size_t a) { return a == 0; });
    if (is_default) {  // checked by solve_order_n_rest
      out.motions.push_back({*principal, roots, derivative_measure<D>(*principal), true});
    } else {
      Hom<D> m = m0 + Hom<D>(change.real());
      m.row(D).setZero();
      OrderNMotion<D> motion(n, f0, Hom<D>::Identity(), m, false);
      // The bar of solve_order_n_rest's conditioned check, times the eigenvector matrix's
      // condition and the root's size, through which the projectors carry rounding into M.
      const double bar = std::min(
          thresholds::kConditionedResidual * thresholds::kEps * kappa_f * kappa_v * largest,
          thresholds::kMaxPoseResidual);
      if (pose_residual_at_ends<D>(motion, p0, p1, scale) <= bar)
        out.motions.push_back({motion, roots, derivative_measure<D>(motion), false});
      else
        ++declined;
    }
    more = false;
    for (std::size_t c = 0; c < choices.size() && !more; ++c) {
      if (++at[c] < choices[c].roots.size())
        more = true;
      else
        at[c] = 0;
    }
  }
  if (combinations >= kMaxCombinations) out.complete = false;
  std::sort(
      out.motions.begin(), out.motions.end(),
      [](const OrderNListed<D>& a, const OrderNListed<D>& b) { return a.measure < b.measure; });
  std::ostringstream s;
  s << "every real root of F_" << n << "(x) = lambda with |x|^(1/" << n << ") <= 6 pi at each "
    << "simple real eigenvalue lambda of G1, in every combination";
  if (!out.complete)
    s << "; complex, repeated and unit eigenvalues keep their principal root, so other real "
         "motions may exist";
  if (declined) s << "; " << declined << " combinations missed the poses and were left out";
  out.searched = s.str();
  return out;
}

template Result<OrderNList<2>> solve_all_order_n_rest<2>(int, const Vertices<2>&,
                                                         const Vertices<2>&);
template Result<OrderNList<3>> solve_all_order_n_rest<3>(int, const Vertices<3>&,
                                                         const Vertices<3>&);

}  // namespace uam
