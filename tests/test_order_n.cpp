// Order-n motions from rest (solver/order_n.hpp, solver/mittag_leffler.hpp; docs/math.md,
// "Order-n motions from rest"), checked without the closed form's help: critical points against
// a 30-digit computation, the cut against the argument principle, orders 1 and 2 against the
// golden cases and the SAM and UAM solvers, orders 3 and 4 against their poses and the ODE
// reference (Boost.Odeint), on poses in general position in world coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <sstream>

#include "reference/high_precision.hpp"
#include "reference/least_squares.hpp"
#include "reference/ode.hpp"
#include "solver/mittag_leffler.hpp"
#include "solver/order_n.hpp"
#include "solver/order_n_branches.hpp"
#include "solver/solve.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

namespace ml = mittag_leffler;

// x_c and lambda_c = F_n(x_c), n = 2 .. 6, from scripts/mittag-leffler-critical.py (mpmath at 30
// digits: the series summed exactly, F_n' bracketed and refined by findroot).
struct Critical {
  int n;
  double x, value;
};
constexpr Critical kCritical[] = {
    {2, -9.8696044010893586188, -1.0},
    {3, -75.859255484160057209, -4.7864208078238961183},
    {4, -950.88427012446658636, -17.951224408141452875},
    {5, -16199.729189264426669, -64.901546672478655526},
    {6, -346012.09345888103598, -236.07403795238199622},
};

TEST(MittagLeffler, FirstCriticalPointsMatchA30DigitComputation) {
  for (const Critical& c : kCritical) {
    const ml::CriticalPoint got = ml::first_critical_point(c.n);
    EXPECT_NEAR(got.x, c.x, 1e-13 * std::abs(c.x)) << "n = " << c.n;
    EXPECT_NEAR(got.value, c.value, 1e-13 * std::abs(c.value)) << "n = " << c.n;
  }
  EXPECT_EQ(ml::first_critical_point(1).value, 0.0);  // exp's asymptotic value ends log's cut
}

// The number of zeros of F_n' in |x| < radius by the argument principle, (1 / 2 pi i) times the
// contour integral of F_n'' / F_n' (trapezoidal rule, spectrally accurate on a circle).
double zeros_of_derivative_within(int n, double radius) {
  constexpr int kPoints = 4000;
  std::complex<double> sum = 0.0;
  for (int k = 0; k < kPoints; ++k) {
    const std::complex<double> x = std::polar(radius, 2.0 * std::numbers::pi * (k + 0.5) / kPoints);
    const ml::Derivatives d = ml::derivatives(n, x);
    sum += d.second / d.first * x;  // dx = i x dtheta
  }
  return (sum / double(kPoints)).real();
}

// The sign changes of F_n' on (-radius, 0).
int real_critical_points_within(int n, double radius) {
  int count = 0;
  double previous = ml::derivatives(n, 0.0).first.real();
  for (int k = 1; k <= 200000; ++k) {
    const double d = ml::derivatives(n, -radius * k / 200000.0).first.real();
    if ((d > 0.0) != (previous > 0.0)) ++count;
    previous = d;
  }
  return count;
}

// The principal inverse's cut is (-inf, lambda_c] only if F_n' has no zeros off the real axis.
TEST(MittagLeffler, EveryCriticalPointWithinReachIsRealAndNegative) {
  for (const auto& [n, radius] : {std::pair{2, 300.0}, {3, 3000.0}, {4, 3e4}, {5, 5e5}, {6, 1e7}}) {
    const double zeros = zeros_of_derivative_within(n, radius);
    EXPECT_NEAR(zeros, std::round(zeros), 1e-6) << "n = " << n;
    EXPECT_EQ(std::lround(zeros), real_critical_points_within(n, radius)) << "n = " << n;
    EXPECT_GE(std::lround(zeros), 1) << "n = " << n;
  }
}

TEST(MittagLeffler, PrincipalInverseIsLogAndArccoshSquaredAtOrdersOneAndTwo) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  for (int i = 0; i < 2000; ++i) {
    const std::complex<double> z(u(rng), u(rng));
    const auto log = ml::principal_inverse(1, z);
    const auto acosh2 = ml::principal_inverse(2, z);
    ASSERT_TRUE(log && acosh2) << z;
    EXPECT_LT(std::abs(*log - std::log(z)), 1e-14 * std::abs(std::log(z))) << z;
    const std::complex<double> expected = std::acosh(z) * std::acosh(z);
    EXPECT_LT(std::abs(*acosh2 - expected), 1e-12 * std::abs(expected)) << z;
  }
  EXPECT_FALSE(ml::principal_inverse(1, -0.5));
  EXPECT_FALSE(ml::principal_inverse(2, -1.5));
  EXPECT_TRUE(ml::principal_inverse(2, -0.5));
}

TEST(MittagLeffler, PrincipalInverseInvertsIsSymmetricAndContinuousOffTheCut) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-60.0, 60.0);
  for (int n = 3; n <= ml::kMaxOrder; ++n) {
    for (int i = 0; i < 500; ++i) {
      const std::complex<double> z(u(rng), u(rng));
      const auto x = ml::principal_inverse(n, z);
      ASSERT_TRUE(x) << "n = " << n << ", z = " << z;
      EXPECT_LT(std::abs(ml::derivatives(n, *x).value - z), 1e-13 * std::abs(z));
      EXPECT_EQ(*ml::principal_inverse(n, std::conj(z)), std::conj(*x));
      // Continuity: a step of 1e-6 |z| moves x by about |dz / F_n'(x)|, not to another root.
      const std::complex<double> dz = 1e-6 * std::abs(z) * std::polar(1.0, u(rng));
      const auto near = ml::principal_inverse(n, z + dz);
      ASSERT_TRUE(near);
      EXPECT_LT(std::abs(*near - *x), 10.0 * std::abs(dz / ml::derivatives(n, *x).first));
    }
    // The real axis: F_n increases from lambda_c to infinity along (x_c, inf).
    for (double z : {-0.999 * -kCritical[n - 2].value, 0.3, 1.0, 7.0, 1e8}) {
      const auto x = ml::principal_inverse(n, z);
      ASSERT_TRUE(x);
      EXPECT_EQ(x->imag(), 0.0);
      EXPECT_GT(x->real(), kCritical[n - 2].x);
      EXPECT_NEAR(ml::derivatives(n, *x).value.real(), z, 1e-14 * std::max(1.0, std::abs(z)));
    }
    EXPECT_FALSE(ml::principal_inverse(n, 1.001 * kCritical[n - 2].value));
  }
}

TEST(MittagLeffler, EveryRealValueBelowTheCutHasARealRootFromOrderThree) {
  for (int n = 3; n <= ml::kMaxOrder; ++n)
    for (double z : {1.0001 * kCritical[n - 2].value, -300.0, -1e6, -1e40, -1e200}) {
      if (z > kCritical[n - 2].value) continue;
      const auto root = ml::nearest_real_root(n, z);
      ASSERT_TRUE(root) << "n = " << n << ", z = " << z;
      // To the root's rounding: a relative change of 1e-13 in x moves F_n by 1e-13 |x F_n'(x)|
      // (1e3 |z| at n = 6, x ~ -1.5e7, where F_n is a sum of exponentials of size 1e6).
      const ml::Derivatives d = ml::derivatives(n, root->x);
      EXPECT_NEAR(d.value.real(), z, 1e-12 * std::abs(z) + 1e-13 * std::abs(root->x * d.first))
          << "n = " << n;
      EXPECT_LT(root->x, kCritical[n - 2].x);
      EXPECT_GT(root->reach, 0.0);
    }
  EXPECT_FALSE(ml::nearest_real_root(2, -3.0));  // cos(sqrt(-x)) >= -1
}

// ---- motions -----------------------------------------------------------------------------

template <int D>
Vertices<D> random_pose(std::mt19937& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    Vertices<D> p;
    for (int i = 0; i < D; ++i)
      for (int j = 0; j <= D; ++j) p(i, j) = g(rng);
    if (world_from_local<D>(p, "pose")) return p;
  }
}

// A world-coordinate affine map in general position: a rotation, a shear along a random
// direction, a stretch on random axes and a translation, composed in a random order.
template <int D>
Vertices<D> moved(const Vertices<D>& p, std::mt19937& rng) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  using Mat = Eigen::Matrix<double, D, D>;
  using Vec = Eigen::Matrix<double, D, 1>;
  Mat rotation = Eigen::HouseholderQR<Mat>(Mat::NullaryExpr([&] { return g(rng); })).householderQ();
  if (rotation.determinant() < 0) rotation.col(0) *= -1.0;
  Vec a = Vec::NullaryExpr([&] { return g(rng); }).normalized();
  Vec b = Vec::NullaryExpr([&] { return g(rng); });
  b -= b.dot(a) * a;
  const Mat shear = Mat::Identity() + 2.0 * u(rng) * a * b.normalized().transpose();
  const Mat axes =
      Eigen::HouseholderQR<Mat>(Mat::NullaryExpr([&] { return g(rng); })).householderQ();
  const Mat stretch = axes * Vec::NullaryExpr([&] { return std::exp(1.5 * g(rng)); }).asDiagonal() *
                      axes.transpose();
  Mat w = Mat::Identity();
  const int order = static_cast<int>(u(rng) * 6.0);
  const Mat parts[3] = {rotation, shear, stretch};
  for (int k = 0; k < 3; ++k) w = parts[(order + k) % 3] * w;
  if (u(rng) < 0.2) w = -w;  // a half turn and more: eigenvalues on or near the cuts
  const Vec t = Vec::NullaryExpr([&] { return g(rng); });
  Vertices<D> q;
  for (int j = 0; j <= D; ++j) q.col(j) = w * p.col(j) + t;
  return q;
}

template <int D>
double max_error(const Hom<D>& a, const Hom<D>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// The bar of the acceptance: 1e-12 x scale x conditioning, with the conditioning formed here
// from the frames and the eigenvalues of G1 (their distance to the cut or, on the continued
// branch, to the critical values that end their piece), independently of the solver's bound.
template <int D>
double conditioning(int n, const Vertices<D>& p0, const Vertices<D>& p1) {
  const Hom<D> f0 = *world_from_local<D>(p0, "p0"), f1 = *world_from_local<D>(p1, "p1");
  const auto cond = [](const Hom<D>& f) {
    const Eigen::Matrix<double, D, D> e = f.template topLeftCorner<D, D>();
    return e.norm() * e.inverse().norm();
  };
  const Hom<D> g = f0.inverse() * f1;
  const Eigen::Matrix<double, D, D> lin = g.template topLeftCorner<D, D>();
  const double cut = kCritical[std::max(n, 2) - 2].value * (n == 1 ? 0.0 : 1.0);
  double kappa_cut = 1.0;
  const Eigen::EigenSolver<Eigen::Matrix<double, D, D>> eigen(lin);
  const Eigen::Matrix<std::complex<double>, D, 1> values = eigen.eigenvalues();
  for (int k = 0; k < D; ++k) {
    const std::complex<double> z = values(k);
    double reach = z.real() > cut ? std::abs(z - cut) : std::abs(z.imag());
    if (std::abs(z.imag()) < 1e-12 && z.real() <= cut)
      if (auto r = ml::nearest_real_root(n, z.real())) reach = r->reach;
    kappa_cut = std::max(kappa_cut, (1.0 + std::abs(z - cut)) / reach);
  }
  return std::max(cond(f0), cond(f1)) * kappa_cut;
}

template <int D>
void meets_poses_and_the_ode(int n, int count, int ode_every, unsigned seed) {
  std::mt19937 rng(seed);
  int solved = 0, off_principal = 0;
  double worst_pose = 0.0, worst_ode = 0.0;
  for (int i = 0; i < count; ++i) {
    const Vertices<D> p0 = random_pose<D>(rng), p1 = moved<D>(p0, rng);
    const auto motion = solve_order_n_rest<D>(n, p0, p1);
    ASSERT_TRUE(motion) << "case " << i << ": " << motion.failure().message;
    ++solved;
    off_principal += motion->principal() ? 0 : 1;
    const double scale = configuration_scale<D>({p0, p1});
    const double pose_error =
        std::max((vertices_of<D>(motion->pose(0.0)) - p0).cwiseAbs().maxCoeff(),
                 (vertices_of<D>(motion->pose(1.0)) - p1).cwiseAbs().maxCoeff()) /
        scale;
    const double bar = 1e-12 * conditioning<D>(n, p0, p1);
    EXPECT_LE(pose_error, bar) << "case " << i;
    worst_pose = std::max(worst_pose, pose_error / bar);
    if (i % ode_every != 0) continue;
    const std::vector<double> times = {0.3, 0.7, 1.0, -0.4};
    const auto ode = reference::integrate_order_n<D>(motion->local_derivative(), n, times, {});
    for (std::size_t k = 0; k < times.size(); ++k) {
      const Hom<D> a = motion->relative_state(times[k]).pose;
      const double e = max_error<D>(a, ode[k]) / std::max(1.0, ode[k].cwiseAbs().maxCoeff());
      EXPECT_LE(e, 1e-10) << "case " << i << ", t = " << times[k];
      worst_ode = std::max(worst_ode, e);
    }
  }
  std::printf(
      "order %d, %dD: %d/%d solved (%d off the principal branch), worst pose error %.3g "
      "of its bar, worst ODE difference %.3g\n",
      n, D, solved, count, off_principal, worst_pose, worst_ode);
}

TEST(OrderN, OrdersThreeAndFourMeetTheirPosesAndTheOdeReference2D) {
  meets_poses_and_the_ode<2>(3, 10000, 50, 31);
  meets_poses_and_the_ode<2>(4, 10000, 50, 32);
}

TEST(OrderN, OrdersThreeAndFourMeetTheirPosesAndTheOdeReference3D) {
  meets_poses_and_the_ode<3>(3, 10000, 50, 33);
  meets_poses_and_the_ode<3>(4, 10000, 50, 34);
}

TEST(OrderN, OrdersFiveAndSixMeetTheirPoses) {
  meets_poses_and_the_ode<2>(5, 1000, 20, 35);
  meets_poses_and_the_ode<3>(6, 1000, 20, 36);
}

// A true order-3 motion: M sampled, the second pose made by the ODE reference (never F_3), then
// solved back; small M lie on the principal branch, so the motion must be the sampled one.
TEST(OrderN, TrueJerkMotionsAreGivenBack) {
  std::mt19937 rng(41);
  std::normal_distribution<double> g;
  for (int i = 0; i < 300; ++i) {
    const Vertices<3> p0 = random_pose<3>(rng);
    const Hom<3> f0 = *world_from_local<3>(p0, "p0");
    Hom<3> m = Hom<3>::Zero();
    const double size = 0.5 + 2.5 * (i % 10) / 10.0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = size * g(rng);
    const auto ode = reference::integrate_order_n<3>(m, 3, {0.5, 1.0}, {});
    const Vertices<3> p1 = vertices_of<3>(f0 * ode[1]);
    const auto motion = solve_order_n_rest<3>(3, p0, p1);
    ASSERT_TRUE(motion) << motion.failure().message;
    const double scale = configuration_scale<3>({p0, p1});
    EXPECT_LE(
        (vertices_of<3>(motion->pose(0.5)) - vertices_of<3>(f0 * ode[0])).cwiseAbs().maxCoeff(),
        1e-9 * scale)
        << "case " << i << ", |M| ~ " << size;
  }
}

TEST(OrderN, ConstantLocalJerkByFiniteDifferences) {
  std::mt19937 rng(42);
  for (int i = 0; i < 50; ++i) {
    const Vertices<2> p0 = random_pose<2>(rng), p1 = moved<2>(p0, rng);
    const auto motion = solve_order_n_rest<2>(3, p0, p1);
    ASSERT_TRUE(motion);
    const Hom<2>& m = motion->local_derivative();
    for (double t : {0.2, 0.6, 1.3}) {
      // A''' = A M from central differences of the closed-form A'', Richardson-extrapolated
      // (error ~h^4 |A^(7)| with h = 1e-3, rounding ~eps |A''| / h).
      const auto difference = [&](double h) {
        return Hom<2>((motion->relative_state(t + h).acceleration -
                       motion->relative_state(t - h).acceleration) /
                      (2.0 * h));
      };
      const Hom<2> third = (4.0 * difference(5e-4) - difference(1e-3)) / 3.0;
      const Hom<2> am = motion->relative_state(t).pose * m;
      EXPECT_LE(max_error<2>(third, am), 1e-8 * std::max(1.0, am.cwiseAbs().maxCoeff()))
          << "case " << i << ", t = " << t;
    }
  }
}

TEST(OrderN, BeyondTheCutOrdersOneAndTwoSaySoAndHigherOrdersTakeTheRealRoot) {
  Vertices<2> p0, p1;
  p0 << 0.2, 1.1, 0.3, -0.4, 0.1, 1.2;
  const Eigen::Matrix2d w = (Eigen::Matrix2d() << -30.0, 0.0, 0.0, 2.0).finished();
  Eigen::Matrix2d r;
  r << std::cos(0.4), -std::sin(0.4), std::sin(0.4), std::cos(0.4);
  for (int j = 0; j < 3; ++j) p1.col(j) = r * w * r.transpose() * p0.col(j);
  for (int n : {1, 2}) {
    const auto motion = solve_order_n_rest<2>(n, p0, p1);
    ASSERT_FALSE(motion);
    EXPECT_EQ(motion.failure().reason, Reason::kNoRealSolution);
    EXPECT_NE(motion.failure().message.find("eigenvalue -29.99"), std::string::npos)
        << motion.failure().message;
  }
  for (int n = 3; n <= 6; ++n) {
    const auto motion = solve_order_n_rest<2>(n, p0, p1);
    ASSERT_TRUE(motion) << motion.failure().message;
    EXPECT_EQ(motion->principal(), n >= 5) << "n = " << n;  // lambda_c(5) = -64.9 < -30
    const auto ode = reference::integrate_order_n<2>(motion->local_derivative(), n, {1.0}, {});
    const Hom<2> f0 = *world_from_local<2>(p0, "p0");
    EXPECT_LE((vertices_of<2>(f0 * ode[0]) - p1).cwiseAbs().maxCoeff(), 1e-9 * 30.0) << n;
  }
}

// Every real root from rest: a sampled M with real eigenvalues far down the negative axis (past
// the cut, on other pieces of F_3^-1 than the nearest), in general position in world
// coordinates, makes G1 by the ODE; the list must hold it, every listed motion must meet the
// poses by the ODE from its own M, and exactly one is the default.
template <int D>
void real_roots_are_listed(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> root(-2500.0, 20.0);  // |x|^(1/3) up to 13.6
  int listed = 0, complete = 0;
  std::size_t most = 0;
  for (int i = 0; i < count; ++i) {
    const Vertices<D> p0 = random_pose<D>(rng);
    const Hom<D> f0 = *world_from_local<D>(p0, "p0");
    Eigen::Matrix<double, D, D> basis;
    for (;;) {
      basis = Eigen::Matrix<double, D, D>::NullaryExpr([&] { return g(rng); });
      const Eigen::JacobiSVD<Eigen::Matrix<double, D, D>> svd(basis);
      if (svd.singularValues()(0) < 5.0 * svd.singularValues()(D - 1)) break;
    }
    Eigen::Matrix<double, D, 1> x;
    for (int k = 0; k < D; ++k) x(k) = root(rng);
    Hom<D> m = Hom<D>::Zero();
    m.template topLeftCorner<D, D>() = basis * x.asDiagonal() * basis.inverse();
    for (int k = 0; k < D; ++k) m(k, D) = g(rng);
    const Hom<D> g1 = reference::integrate_order_n<D>(m, 3, {1.0}, {})[0];
    const Vertices<D> p1 = vertices_of<D>(Hom<D>(f0 * g1));
    const auto list = solve_all_order_n_rest<D>(3, p0, p1);
    ASSERT_TRUE(list) << "case " << i << ": " << list.failure().message;
    const double scale = configuration_scale<D>({p0, p1});
    int defaults = 0;
    bool found = false;
    for (const auto& o : list->motions) {
      defaults += o.is_default;
      const Hom<D> a =
          reference::integrate_order_n<D>(o.motion.local_derivative(), 3, {1.0}, {})[0];
      EXPECT_LE((vertices_of<D>(Hom<D>(f0 * a)) - p1).cwiseAbs().maxCoeff(), 1e-7 * scale)
          << "case " << i;
      found = found || max_error<D>(o.motion.local_derivative(), m) <=
                           1e-6 * (1.0 + m.cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(defaults, 1) << "case " << i;
    EXPECT_TRUE(found) << "case " << i << ": " << list->motions.size()
                       << " listed, x = " << x.transpose() << "; " << list->searched;
    listed += found;
    complete += list->complete;
    most = std::max(most, list->motions.size());
  }
  std::printf(
      "order 3 from rest, %dD, real roots down to -2500: %d of %d sampled motions listed, %d "
      "lists complete, at most %zu motions in one\n",
      D, listed, count, complete, most);
}

TEST(OrderN, EveryRealRootFromRestIsListed2D) { real_roots_are_listed<2>(81, 60); }
TEST(OrderN, EveryRealRootFromRestIsListed3D) { real_roots_are_listed<3>(82, 40); }

// A quarter turn has complex eigenvalues, whose other roots are not searched: the list holds the
// default and says it is incomplete; orders below 3 are not listed here.
TEST(OrderN, ComplexEigenvaluesKeepTheirPrincipalRootAndTheListSaysSo) {
  const Vertices<2> p0 = (Vertices<2>() << 0.3, 1.3, 0.3, 0.1, 0.1, 1.1).finished();
  const Vertices<2> p1 = (Vertices<2>() << -0.1, -0.1, -1.1, 0.3, 1.3, 0.3).finished();
  const auto list = solve_all_order_n_rest<2>(3, p0, p1);
  ASSERT_TRUE(list) << list.failure().message;
  EXPECT_FALSE(list->complete);
  ASSERT_EQ(list->motions.size(), 1u);
  EXPECT_TRUE(list->motions[0].is_default);
  EXPECT_NE(list->searched.find("complex"), std::string::npos) << list->searched;
  EXPECT_EQ(solve_all_order_n_rest<2>(2, p0, p1).failure().reason, Reason::kInvalidInput);
}

// ---- order 3 through four poses --------------------------------------------------------------

// A true order-3 motion through four poses: M, V and W sampled, the poses at t = 0, 1/3, 2/3, 1
// made by the ODE reference (never F_3), then solved back: the sampled motion must come back.
template <int D>
void true_four_pose_motions_come_back(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  int same = 0, count = 0;
  for (int i = 0; i < 200; ++i) {
    const Vertices<D> p0 = random_pose<D>(rng);
    const Hom<D> f0 = *world_from_local<D>(p0, "p0");
    const double size = 0.2 + 20.0 * (i % 10) / 10.0;  // |M| entries up to 18
    Hom<D> m = Hom<D>::Zero(), v = Hom<D>::Zero(), w = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) m(r, c) = size * g(rng), v(r, c) = g(rng), w(r, c) = g(rng);
    const auto ode =
        reference::integrate_order_n<D>(m, 3, {1.0 / 3.0, 2.0 / 3.0, 1.0, 0.5}, {}, {v, w});
    std::vector<Vertices<D>> poses = {p0};
    for (int k = 0; k < 3; ++k) poses.push_back(vertices_of<D>(f0 * ode[k]));
    const auto motion = solve_order_3_through_four<D>(poses);
    ASSERT_TRUE(motion) << "case " << i << ": " << motion.failure().message;
    ++count;
    const double scale = configuration_scale<D>(poses);
    for (int k = 0; k < 4; ++k)
      EXPECT_LE((vertices_of<D>(motion->pose(k / 3.0)) - poses[k]).cwiseAbs().maxCoeff(),
                1e-10 * scale)
          << "case " << i << " pose " << k;
    const double gap =
        max_error<D>(motion->local_derivative(), m) / (1.0 + m.cwiseAbs().maxCoeff());
    const std::vector<Hom<D>> initial = motion->initial_derivatives();
    ASSERT_EQ(initial.size(), 2u);
    if (size <= 10.0 || gap <= 1e-7) {
      // Up to |M| ~ 10 Newton from the cubic's seed reaches the sampled motion every time.
      EXPECT_LE(gap, 1e-7) << "case " << i << ", |M| ~ " << size;
      same += gap <= 1e-7;
      EXPECT_LE(
          (vertices_of<D>(motion->pose(0.5)) - vertices_of<D>(f0 * ode[3])).cwiseAbs().maxCoeff(),
          1e-9 * scale)
          << "case " << i;
      EXPECT_LE(max_error<D>(initial[0], v), 1e-7 * (1.0 + v.cwiseAbs().maxCoeff())) << i;
      EXPECT_LE(max_error<D>(initial[1], w), 1e-7 * (1.0 + w.cwiseAbs().maxCoeff())) << i;
    } else {
      // Beyond, the four poses may carry more than one real order-3 motion, and Newton may reach
      // another: it must then be one, by the ODE from its own M, V and W.
      const auto own = reference::integrate_order_n<D>(motion->local_derivative(), 3,
                                                       {1.0 / 3.0, 2.0 / 3.0, 1.0}, {}, initial);
      for (int k = 0; k < 3; ++k)
        EXPECT_LE((vertices_of<D>(f0 * own[k]) - poses[k + 1]).cwiseAbs().maxCoeff(), 1e-8 * scale)
            << "case " << i << " (another motion) pose " << k + 1;
    }
  }
  std::printf("order 3 through four poses, %dD: %d of %d sampled motions given back\n", D, same,
              count);
}

TEST(OrderThree, TrueMotionsThroughFourPosesAreGivenBack2D) {
  true_four_pose_motions_come_back<2>(51);
}
TEST(OrderThree, TrueMotionsThroughFourPosesAreGivenBack3D) {
  true_four_pose_motions_come_back<3>(52);
}

// The list of every order-3 motion Newton reaches: each one meets the poses by the ODE from its
// own M, V and W, no two are the same, the default is among them, and a sampled motion is given
// back by the default or listed, also where M is large enough for the poses to carry several.
template <int D>
void sampled_motions_are_listed(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  int listed = 0, by_default = 0, several = 0;
  for (int i = 0; i < count; ++i) {
    const Vertices<D> p0 = random_pose<D>(rng);
    const Hom<D> f0 = *world_from_local<D>(p0, "p0");
    const double size = 2.0 + 58.0 * (i % 8) / 7.0;  // |M| entries up to 60
    Hom<D> m = Hom<D>::Zero(), v = Hom<D>::Zero(), w = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) m(r, c) = size * g(rng), v(r, c) = g(rng), w(r, c) = g(rng);
    const auto ode = reference::integrate_order_n<D>(m, 3, {1.0 / 3.0, 2.0 / 3.0, 1.0}, {}, {v, w});
    std::vector<Vertices<D>> poses = {p0};
    for (int k = 0; k < 3; ++k) poses.push_back(vertices_of<D>(f0 * ode[k]));
    const double scale = configuration_scale<D>(poses);
    const auto list = solve_all_order_3_through_four<D>(poses);
    ASSERT_TRUE(list) << list.failure().message;
    EXPECT_NE(list->searched.find("no proof"), std::string::npos);
    const auto single = solve_order_3_through_four<D>(poses);
    int defaults = 0;
    bool found = false;
    for (std::size_t a = 0; a < list->motions.size(); ++a) {
      const auto& o = list->motions[a];
      const auto own = reference::integrate_order_n<D>(o.motion.local_derivative(), 3,
                                                       {1.0 / 3.0, 2.0 / 3.0, 1.0}, {},
                                                       o.motion.initial_derivatives());
      for (int k = 0; k < 3; ++k)
        EXPECT_LE((vertices_of<D>(f0 * own[k]) - poses[k + 1]).cwiseAbs().maxCoeff(), 1e-8 * scale)
            << "case " << i << ", motion " << a << ", pose " << k + 1;
      if (a > 0) {
        EXPECT_GE(o.measure, list->motions[a - 1].measure);
      }
      for (std::size_t b = 0; b < a; ++b)
        EXPECT_GT(
            max_error<D>(o.motion.local_derivative(), list->motions[b].motion.local_derivative()),
            1e-6 * (1.0 + o.motion.local_derivative().cwiseAbs().maxCoeff()));
      if (o.is_default) {
        ++defaults;
        ASSERT_TRUE(single);
        EXPECT_EQ(max_error<D>(o.motion.local_derivative(), single->local_derivative()), 0.0);
      }
      found = found || max_error<D>(o.motion.local_derivative(), m) <=
                           1e-7 * (1.0 + m.cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(defaults, single ? 1 : 0) << "case " << i;
    listed += found;
    several += list->motions.size() > 1;
    by_default += single && max_error<D>(single->local_derivative(), m) <=
                                1e-7 * (1.0 + m.cwiseAbs().maxCoeff());
    EXPECT_TRUE(found) << "case " << i << ", |M| ~ " << size << ": " << list->motions.size()
                       << " motions listed, none the sampled one";
  }
  std::printf(
      "order 3 through four poses, %dD, |M| entries up to 60: %d of %d sampled motions listed "
      "(%d by the default), %d lists with more than one motion\n",
      D, listed, count, by_default, several);
}

TEST(OrderThree, SampledMotionsAreListedAmongAllThatNewtonReaches2D) {
  sampled_motions_are_listed<2>(61, 80);
}
TEST(OrderThree, SampledMotionsAreListedAmongAllThatNewtonReaches3D) {
  sampled_motions_are_listed<3>(62, 80);
}

// At key times: a sampled motion through poses at t = 0, s1, s2, 1 with uneven steps comes back.
TEST(OrderThree, TrueMotionsAtKeyTimesAreGivenBack) {
  std::mt19937 rng(54);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int i = 0; i < 100; ++i) {
    const Vertices<2> p0 = random_pose<2>(rng);
    const Hom<2> f0 = *world_from_local<2>(p0, "p0");
    Hom<2> m = Hom<2>::Zero(), v = Hom<2>::Zero(), w = Hom<2>::Zero();
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c <= 2; ++c) m(r, c) = 3.0 * g(rng), v(r, c) = g(rng), w(r, c) = g(rng);
    double a = u(rng), b = u(rng);
    if (a > b) std::swap(a, b);
    if (b - a < 0.05) continue;
    const auto ode = reference::integrate_order_n<2>(m, 3, {a, b, 1.0}, {}, {v, w});
    std::vector<Vertices<2>> poses = {p0};
    for (int k = 0; k < 3; ++k) poses.push_back(vertices_of<2>(f0 * ode[k]));
    // The same motion in a clock that starts at -2 and runs 4 times as long.
    const auto motion =
        solve_order_3_through_four<2>(poses, {-2.0, -2.0 + 4.0 * a, -2.0 + 4.0 * b, 2.0});
    ASSERT_TRUE(motion) << "case " << i << ": " << motion.failure().message;
    EXPECT_LE(max_error<2>(motion->local_derivative(), m), 1e-7 * (1.0 + m.cwiseAbs().maxCoeff()))
        << "case " << i << ", s = " << a << ", " << b;
  }
}

// Four poses in general position (each a world map of the last): either a motion that meets all
// four and agrees with the ODE reference between them, or not-found with its message.
TEST(OrderThree, GeneralPosesMeetTheirPosesOrSayNotFound) {
  std::mt19937 rng(53);
  int solved = 0;
  for (int i = 0; i < 300; ++i) {
    std::vector<Vertices<2>> poses = {random_pose<2>(rng)};
    for (int k = 0; k < 3; ++k) poses.push_back(moved<2>(poses.back(), rng));
    const auto motion = solve_order_3_through_four<2>(poses);
    if (!motion) {
      EXPECT_EQ(motion.failure().reason, Reason::kNotFound) << motion.failure().message;
      EXPECT_NE(motion.failure().message.find("no proof"), std::string::npos);
      continue;
    }
    ++solved;
    const double scale = configuration_scale<2>(poses);
    for (int k = 0; k < 4; ++k)
      EXPECT_LE((vertices_of<2>(motion->pose(k / 3.0)) - poses[k]).cwiseAbs().maxCoeff(),
                1e-6 * scale)
          << "case " << i << " pose " << k;
    const auto ode = reference::integrate_order_n<2>(motion->local_derivative(), 3, {0.5, 1.2}, {},
                                                     motion->initial_derivatives());
    const Hom<2> f0 = *world_from_local<2>(poses[0], "p0");
    for (int k = 0; k < 2; ++k) {
      const Hom<2> want = f0 * ode[k];
      // A = c0 + V c1 + W c2 cancels from the sizes of its terms: the bar scales with them.
      const std::vector<Hom<2>> vw = motion->initial_derivatives();
      const double terms = 1.0 + vw[0].cwiseAbs().maxCoeff() + vw[1].cwiseAbs().maxCoeff();
      EXPECT_LE(max_error<2>(motion->pose(k == 0 ? 0.5 : 1.2), want),
                1e-9 * terms * std::max(1.0, want.cwiseAbs().maxCoeff()))
          << "case " << i;
    }
  }
  std::printf("order 3 through four general poses: %d of 300 solved\n", solved);
  EXPECT_GE(solved, 30);
}

// ---- against the high-precision and least-squares references ------------------------------

template <int D>
std::vector<Eigen::MatrixXd> dynamic_poses(const std::vector<Vertices<D>>& poses) {
  return std::vector<Eigen::MatrixXd>(poses.begin(), poses.end());
}

// From rest, orders 3 and 4: the MPFR reference refines the solver's M into a root of
// F_n(M) = G1's own equations (the companion exponential) at 128 bits, and the solver's motion
// lies within 1e-12 x scale x conditioning of it. Ceres, started from n! (G1 - I) and never told
// the solver's answer, reaches the same M wherever G1 is near I (|G1 - I| <= 0.4: the principal
// branch is the root nearest 0 there); on the general set, every M it reaches meets the poses
// by the ODE reference, and the count that is the solver's is reported. UAM_ORDER_N_REST_CASES
// sets the number of each kind (default 30; fewer run the first of the same draws of each).
template <int D>
void from_rest_agrees_with_the_references(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  int near_agree = 0, general_converged = 0, general_same = 0;
  double worst_hp = 0.0;
  const int cases = testing::sample_count("UAM_ORDER_N_REST_CASES", 30);
  for (int i = 0; i < 2 * cases; ++i) {
    const bool near = i % 2 == 0;
    const Vertices<D> p0 = random_pose<D>(rng);
    Vertices<D> p1 = moved<D>(p0, rng);
    if (near) {  // a world map within 0.4 / (D + 1) of the identity in each entry
      Eigen::Matrix<double, D, D> w = Eigen::Matrix<double, D, D>::Identity();
      for (int r = 0; r < D; ++r)
        for (int c = 0; c < D; ++c) w(r, c) += 0.1 * g(rng);
      for (int j = 0; j <= D; ++j) p1.col(j) = w * p0.col(j) + 0.1 * p0.col(0);
    }
    const auto motion = solve_order_n_rest<D>(n, p0, p1);
    ASSERT_TRUE(motion) << motion.failure().message;
    const double scale = configuration_scale<D>({p0, p1});
    const auto hp = reference::high_precision_order_n(n, dynamic_poses<D>({p0, p1}), {0.0, 1.0},
                                                      motion->local_derivative(), {});
    ASSERT_TRUE(hp) << "case " << i << ": " << hp.failure().message;
    const double bar = 1e-12 * conditioning<D>(n, p0, p1);
    for (const double s : {0.25, 0.5, 1.0}) {
      const double e =
          (vertices_of<D>(motion->pose(s)) - Vertices<D>(hp->vertices(s))).cwiseAbs().maxCoeff() /
          scale;
      EXPECT_LE(e, bar) << "case " << i << ", s = " << s;
      worst_hp = std::max(worst_hp, e / bar);
    }
    const auto fit = reference::fit_order_n<D>(n, {p0, p1}, {0.0, 1.0});
    const Hom<D>& m = motion->local_derivative();
    const bool same = fit && max_error<D>(fit->m, m) <= 1e-8 * (1.0 + m.cwiseAbs().maxCoeff());
    if (near) {
      EXPECT_TRUE(same) << "case " << i << ": "
                        << (fit ? "Ceres reached another M" : fit.failure().message);
      near_agree += same;
      continue;
    }
    if (!fit) continue;
    ++general_converged;
    general_same += same;
    const auto ode = reference::integrate_order_n<D>(fit->m, n, {1.0}, {});
    const Hom<D> g1 = world_from_local<D>(p0, "p0")->inverse() * *world_from_local<D>(p1, "p1");
    EXPECT_LE(max_error<D>(ode[0], g1), 1e-8 * (1.0 + g1.cwiseAbs().maxCoeff())) << "case " << i;
  }
  std::printf(
      "order %d from rest, %dD: MPFR within %.3g of the bar; Ceres from n! (G1 - I): %d/%d near I "
      "the solver's M, %d/%d general converged (%d the solver's)\n",
      n, D, worst_hp, near_agree, cases, general_converged, cases, general_same);
}

TEST(OrderNReferences, FromRestAgreesWithHighPrecisionAndCeres2D) {
  from_rest_agrees_with_the_references<2>(3, 71);
  from_rest_agrees_with_the_references<2>(4, 72);
}
TEST(OrderNReferences, FromRestAgreesWithHighPrecisionAndCeres3D) {
  from_rest_agrees_with_the_references<3>(3, 73);
  from_rest_agrees_with_the_references<3>(4, 74);
}

// Order 3 through four poses of a sampled motion (|M| entries ~ 2): Ceres from the cubic through
// the poses (never the solver's answer) and the MPFR reference from the solver's answer both
// give the sampled M, V and W back, and the solver's motion lies within 1e-11 of the scale of
// the MPFR one between the poses. UAM_ORDER_N_FOUR_POSE_CASES sets the number of motions
// (default 30; fewer run the first of the same draws).
template <int D>
void four_poses_agree_with_the_references(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  const int cases = testing::sample_count("UAM_ORDER_N_FOUR_POSE_CASES", 30);
  int ceres_same = 0;
  const std::vector<double> times = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  for (int i = 0; i < cases; ++i) {
    const Vertices<D> p0 = random_pose<D>(rng);
    const Hom<D> f0 = *world_from_local<D>(p0, "p0");
    Hom<D> m = Hom<D>::Zero(), v = Hom<D>::Zero(), w = Hom<D>::Zero();
    for (int r = 0; r < D; ++r)
      for (int c = 0; c <= D; ++c) m(r, c) = 2.0 * g(rng), v(r, c) = g(rng), w(r, c) = g(rng);
    const auto ode = reference::integrate_order_n<D>(m, 3, {1.0 / 3.0, 2.0 / 3.0, 1.0}, {}, {v, w});
    std::vector<Vertices<D>> poses = {p0};
    for (int k = 0; k < 3; ++k) poses.push_back(vertices_of<D>(f0 * ode[k]));
    const double scale = configuration_scale<D>(poses);
    const auto motion = solve_order_3_through_four<D>(poses);
    ASSERT_TRUE(motion) << motion.failure().message;
    const auto initial = motion->initial_derivatives();
    const auto hp = reference::high_precision_order_n(
        3, dynamic_poses<D>(poses), times, motion->local_derivative(),
        {Eigen::MatrixXd(initial[0]), Eigen::MatrixXd(initial[1])});
    ASSERT_TRUE(hp) << "case " << i << ": " << hp.failure().message;
    EXPECT_LE(max_error<D>(Hom<D>(hp->local_derivative()), m),
              1e-9 * (1.0 + m.cwiseAbs().maxCoeff()))
        << "case " << i;
    for (const double s : {0.1, 0.5, 0.9})
      EXPECT_LE(
          (vertices_of<D>(motion->pose(s)) - Vertices<D>(hp->vertices(s))).cwiseAbs().maxCoeff(),
          1e-11 * scale)
          << "case " << i << ", s = " << s;
    const auto fit = reference::fit_order_n<D>(3, poses, times);
    const bool same = fit && max_error<D>(fit->m, m) <= 1e-7 * (1.0 + m.cwiseAbs().maxCoeff()) &&
                      max_error<D>(fit->initial[0], v) <= 1e-7 * (1.0 + v.cwiseAbs().maxCoeff()) &&
                      max_error<D>(fit->initial[1], w) <= 1e-7 * (1.0 + w.cwiseAbs().maxCoeff());
    EXPECT_TRUE(same) << "case " << i << ": "
                      << (fit ? "Ceres reached another motion" : fit.failure().message);
    ceres_same += same;
  }
  std::printf(
      "order 3 through four poses, %dD: Ceres from the cubic gave back %d/%d sampled "
      "motions; MPFR agreed on all\n",
      D, ceres_same, cases);
}

TEST(OrderNReferences, ThroughFourPosesAgreesWithHighPrecisionAndCeres2D) {
  four_poses_agree_with_the_references<2>(75);
}
TEST(OrderNReferences, ThroughFourPosesAgreesWithHighPrecisionAndCeres3D) {
  four_poses_agree_with_the_references<3>(76);
}

// ---- orders 1 and 2 against the golden cases and the SAM and UAM solvers ------------------

std::vector<nlohmann::json> read_lines(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(f, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

template <int D>
std::vector<Vertices<D>> golden_poses(const nlohmann::json& c) {
  std::vector<Vertices<D>> poses;
  for (const auto& pose : c["poses"]) {
    Vertices<D> v;
    for (int j = 0; j <= D; ++j)
      for (int i = 0; i < D; ++i) v(i, j) = pose[j][i].get<double>();
    poses.push_back(v);
  }
  return poses;
}

template <int D>
void compare_golden_case(const nlohmann::json& c, const nlohmann::json& expected, double kappa,
                         int* compared) {
  const std::string method = c["method"];
  const int n = method == "sam" ? 1 : 2;
  const std::vector<Vertices<D>> poses = golden_poses<D>(c);
  const auto order_n = solve_order_n_rest<D>(n, poses[0], poses[1]);
  const auto closed = solve_closed_form<D>(n == 1 ? Method::kSam : Method::kUamRest, poses);
  if (!expected["exists"].get<bool>() || !closed) {
    // No principal motion where the oracle has none (the engine then asks sam or uam-rest).
    if (!expected["near_boundary"].get<bool>()) {
      EXPECT_FALSE(order_n && order_n->principal()) << c["id"];
    }
    return;
  }
  if (!order_n) {
    // A motion sam or uam-rest found off the principal branch (a derogatory G1).
    EXPECT_EQ(order_n.failure().reason, Reason::kNoRealSolution) << c["id"];
    return;
  }
  double scale = configuration_scale<D>(poses);
  const auto& times = c["times"];
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    Vertices<D> want;
    for (int j = 0; j <= D; ++j)
      for (int i = 0; i < D; ++i) want(i, j) = expected["frames"][k][j][i].get<double>();
    scale = std::max(scale, want.cwiseAbs().maxCoeff());
    const Vertices<D> got = vertices_of<D>(order_n->pose(t));
    EXPECT_LE((got - want).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, kappa) * scale)
        << c["id"] << " t = " << t << " (golden)";
    EXPECT_LE((got - vertices_of<D>(closed->pose(t))).cwiseAbs().maxCoeff(),
              1e-13 * std::max(1.0, kappa) * scale)
        << c["id"] << " t = " << t << " (" << method << ")";
  }
  ++*compared;
}

TEST(OrderN, OrdersOneAndTwoReproduceSamAndUamRestOnTheGoldenCases) {
  const std::filesystem::path dir = std::filesystem::path(UAM_SOURCE_DIR) / "tests" / "golden";
  const auto cases = read_lines(dir / "cases.jsonl");
  std::map<std::string, nlohmann::json> expected, cond;
  for (const auto& e : read_lines(dir / "expected.jsonl")) expected[e["id"]] = e;
  for (const auto& e : read_lines(dir / "cond.jsonl")) cond[e["id"]] = e;
  int compared = 0;
  for (const auto& c : cases) {
    if (c["method"] == "uam-mid") continue;
    const std::string id = c["id"];
    const double kappa = cond[id]["cond"].is_number() ? cond[id]["cond"].get<double>() : 1.0;
    if (c["dim"] == 2)
      compare_golden_case<2>(c, expected[id], kappa, &compared);
    else
      compare_golden_case<3>(c, expected[id], kappa, &compared);
  }
  EXPECT_GE(compared, 25);
  std::printf("%d golden sam and uam-rest cases compared\n", compared);
}

}  // namespace
}  // namespace uam
