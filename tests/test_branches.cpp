// Every real UAM through the poses (solver/branches.hpp) on poses sampled from true UAMs whose
// frames turn past the principal strip (testing/true_uam.hpp: random eigen-directions, a
// random first pose anywhere, frames from Eigen's exponential). Checks that need no oracle:
// the generating motion is among those listed, every listed motion meets its poses and
// follows A'' = A K as the ODE reference integrates it (never calling the closed form), and
// the default is solve_closed_form's motion wherever that exists. UAM_BRANCH_SAMPLES sets the
// configurations per (method, dimension) (default 300), UAM_BRANCH_KEY_TIME_SAMPLES those per
// (tau, kind, dimension) at key times (default 10: a 3D case lists hundreds of motions, each
// checked against the ODE reference, in about 0.3 s).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <iostream>
#include <numbers>
#include <random>

#include "analysis/iterative_eigenvalues.hpp"
#include "reference/least_squares.hpp"
#include "reference/ode.hpp"
#include "solver/branches.hpp"
#include "solver/cosh_sinh_series.hpp"
#include "solver/key_times.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"
#include "testing/true_uam.hpp"

namespace uam {
namespace {

constexpr double kPi = std::numbers::pi;

int samples() { return testing::sample_count("UAM_BRANCH_SAMPLES", 300); }

// How far a listed motion is from the generating one, over times off the poses (-0.25, 0.2,
// 0.6, 1.3), relative to the largest |vertex coordinate| of the generating motion there.
template <int D>
double distance(const ClosedFormMotion<D>& m, const testing::TrueUam<D>& truth) {
  double worst = 0.0;
  for (double t : {-0.25, 0.2, 0.6, 1.3}) {
    const Vertices<D> want = vertices_of<D>(truth.frame(t));
    const double size = std::max(1.0, want.cwiseAbs().maxCoeff());
    worst = std::max(worst, (m.vertices(t) - want).cwiseAbs().maxCoeff() / size);
  }
  return worst;
}

// max |A(t) - A_ode(t)| / M at t = 0.5, 1 and 1.3, with A_ode integrated from the motion's own K
// and V, and M = max(1, |A|, |A'|, |C|, |V| |S|): the integrator's tolerance is relative to its
// state (A, A'), and the closed form rounds relative to the largest intermediate of A = C + V S
// (a motion that grows like e^{|sqrt K| t}, or whose K is large, meets its poses by
// cancellation).
template <int D>
double ode_gap(const ClosedFormMotion<D>& m) {
  const std::vector<double> times = {0.5, 1.0, 1.3};
  const auto ode = reference::integrate_motion<D>(m.local_acceleration(), m.initial_velocity(),
                                                  times, reference::OdeOptions{});
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i)
    worst = std::max(worst, (m.relative_pose(times[i]) - ode[i]).cwiseAbs().maxCoeff() /
                                std::max({1.0, ode[i].cwiseAbs().maxCoeff(),
                                          m.relative_state(times[i]).velocity.cwiseAbs().maxCoeff(),
                                          m.cosh_part(times[i]).cwiseAbs().maxCoeff(),
                                          m.initial_velocity().cwiseAbs().maxCoeff() *
                                              m.sinhc_part(times[i]).cwiseAbs().maxCoeff()}));
  return worst;
}

template <int D>
void check_turning_uams(Method method, unsigned seed) {
  const bool mid = method == Method::kUamMid;
  sampling::ConfigurationSampler<D> sampler(seed);
  const int n = samples();
  // The turns reach past the principal strip (pi from rest, 2 pi through a midpoint) by up to
  // two more half turns, within the default bound (branches.hpp).
  const double max_turn = mid ? 6.0 * kPi : 3.0 * kPi;
  int listed = 0, failed = 0, motions = 0, beyond_principal = 0;
  double worst_miss = 0.0, worst_ode = 0.0;
  for (int i = 0; i < n; ++i) {
    const testing::TrueUam<D> truth = testing::sample_turning_uam<D>(sampler, max_turn, !mid);
    const auto poses =
        truth.poses_at(mid ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.0, 1.0});
    const auto all = solve_all_closed_form<D>(method, poses);
    if (!all) {
      // A real UAM exists (the generating one): no failure may say otherwise.
      EXPECT_NE(all.failure().reason, Reason::kNoRealSolution) << all.failure().message;
      ++failed;
      continue;
    }
    const double bound = all->miss_bound;
    const std::vector<double> times =
        mid ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.0, 1.0};
    double nearest = HUGE_VAL;
    int defaults = 0;
    for (const BranchMotion<D>& b : all->motions) {
      ++motions;
      const double miss = pose_miss<D>(b.motion, poses, times);
      worst_miss = std::max(worst_miss, miss);
      EXPECT_LE(miss, bound) << "case " << i;
      const double gap = ode_gap<D>(b.motion);
      worst_ode = std::max(worst_ode, gap);
      EXPECT_LT(gap, 1e-10) << "case " << i << " measure " << b.measure;
      nearest = std::min(nearest, distance<D>(b.motion, truth));
      defaults += b.is_default;
    }
    EXPECT_EQ(defaults, 1) << "case " << i;
    for (std::size_t j = 1; j < all->motions.size(); ++j)
      EXPECT_LE(all->motions[j - 1].measure, all->motions[j].measure);
    // The principal motion, where it exists, is the default: solve_closed_form's, bit for bit.
    const auto principal = solve_closed_form<D>(method, poses);
    if (principal) {
      for (const BranchMotion<D>& b : all->motions)
        if (b.is_default) {
          EXPECT_EQ(b.motion.vertices(0.3), principal->vertices(0.3));
        }
    } else {
      ++beyond_principal;
    }
    const double cond = bound / (thresholds::kConditionedResidual * thresholds::kEps);
    listed += nearest <= 1e-9 * cond;
    if (!(nearest <= 1e-9 * cond))
      std::cout << "[branches] case " << i << ": nearest " << nearest << ", cond " << cond << ", "
                << all->motions.size() << " listed, " << all->searched << "\n";
  }
  std::cout << "[branches] " << method_name(method) << " D=" << D
            << ": the generating UAM listed in " << listed << " of " << n << " (" << failed
            << " failures, " << beyond_principal << " with no principal motion), " << motions
            << " motions, worst pose miss " << worst_miss << ", worst ODE gap " << worst_ode
            << "\n";
  EXPECT_GE(listed, 0.99 * n) << method_name(method) << " D " << D;
}

TEST(Branches, ListTheGeneratingUamFromRestIn2D) {
  check_turning_uams<2>(Method::kUamRest, testing::test_seed() + 701);
}
TEST(Branches, ListTheGeneratingUamFromRestIn3D) {
  check_turning_uams<3>(Method::kUamRest, testing::test_seed() + 702);
}
TEST(Branches, ListTheGeneratingUamThroughAMidpointIn2D) {
  check_turning_uams<2>(Method::kUamMid, testing::test_seed() + 703);
}
TEST(Branches, ListTheGeneratingUamThroughAMidpointIn3D) {
  check_turning_uams<3>(Method::kUamMid, testing::test_seed() + 704);
}

// A 3D turn about an axis, sampled at 0, 50 and 100 degrees: c = cos(50 deg) on the turned plane
// (derogatory: families of turns there) and 1 on the axis (principal arccosh 0, S(K / 4) = 1).
// The axis' value must not stop the plane's branches from being built (the singular-V guard is
// on S(K / 4), not on sinh theta; with the latter only the principal motion was listed). The
// axis' own non-principal values meet the corner's eigenvalue 1 and are not built, which the list
// says (complete: false).
TEST(Branches, ATurnAboutAnAxisListsItsExtraTurnsThroughAMidpoint) {
  Vertices<3> p0;
  p0 << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  const auto turned = [&](double degrees) {
    const double a = degrees * kPi / 180.0;
    Lin<3> r;
    r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
    return Vertices<3>(r * p0);
  };
  const std::vector<Vertices<3>> poses = {p0, turned(50.0), turned(100.0)};
  const auto all = solve_all_closed_form<3>(Method::kUamMid, poses);
  ASSERT_TRUE(all.ok()) << all.failure().message;
  EXPECT_FALSE(all->complete);
  EXPECT_NE(all->searched.find("could not be built"), std::string::npos) << all->searched;
  EXPECT_GE(all->motions.size(), 10u) << all->searched;  // measured: 15
  for (const BranchMotion<3>& b : all->motions)
    EXPECT_LE(pose_miss<3>(b.motion, poses, {0.0, 0.5, 1.0}), all->miss_bound);
}

// A half turn about an axis, with the eigenvalue 1 of G1 double (configuration 919168 of
// `uam check --stress 10000000 --seed 1`, structured family, as the stress run prints it): the
// spectrum puts the simple eigenvalue at -1 + 3.5e-13, within rounding of the branch point,
// where solve finds its motion; the listing took -1 - 8.5e-13 from an SVD and answered
// no-real-solution. It must list solve's motion as its default.
TEST(Branches, AHalfTurnNextToADoubleEigenvalueOneListsSolvesMotion) {
  Vertices<3> p0, p1;
  p0 << 0.5625, -2.8125, -0.1875, 2.25, 0.375, -2.75, 0.4375, -1.9375, -0.6875, -1.0625, -0.875,
      -0.3125;
  p1 << 0.4553571428582537, -0.746173469388362, -0.15688775510261943, 2.9081632653150433,
      0.05357142857243391, 3.448979591831497, 0.5293367346937123, 0.03698979592138679,
      -0.8482142857127483, 2.0369897959146908, -0.8290816326523505, 0.6747448979619574;
  const std::vector<Vertices<3>> poses = {p0, p1};
  const auto motion = solve_closed_form<3>(Method::kUamRest, poses);
  ASSERT_TRUE(motion.ok()) << motion.failure().message;
  const auto all = solve_all_closed_form<3>(Method::kUamRest, poses);
  ASSERT_TRUE(all.ok()) << all.failure().message;
  int defaults = 0;
  for (const BranchMotion<3>& b : all->motions) {
    EXPECT_LE(pose_miss<3>(b.motion, poses, {0.0, 1.0}), all->miss_bound);
    if (!b.is_default) continue;
    ++defaults;
    EXPECT_EQ(b.motion.vertices(0.3), motion->vertices(0.3));
  }
  EXPECT_EQ(defaults, 1);
}

// The Ceres multistart (reference/least_squares.hpp: random starts, K of size up to (4 pi)^2,
// never the closed form) finds no real UAM within the default bound that the enumeration lacks:
// every distinct fit whose ODE check meets the poses and whose arccosh values theta = sqrt(kappa)
// / s (s = 1 from rest, 2 through a midpoint) have |Im theta| < pi + bound - kCeresMargin is
// listed, with K within 1e-6 of 1 + |K| (the fits stop at ~1e-10 of the poses; a K beyond the
// bound by less than the margin may round either way). UAM_BRANCH_CERES_CONFIGURATIONS sets the
// configurations (default 24; the acceptance run in docs/math.md uses 500).
template <int D>
void check_against_multistart(Method method, unsigned seed, int* compared, int* fits) {
  constexpr double kCeresMargin = 0.1;
  sampling::ConfigurationSampler<D> sampler(seed);
  const int n = testing::sample_count("UAM_BRANCH_CERES_CONFIGURATIONS", 24) / 4;
  const double s = method == Method::kUamMid ? 2.0 : 1.0;
  for (int i = 0; i < n; ++i) {
    const testing::TrueUam<D> truth =
        testing::sample_turning_uam<D>(sampler, s * 2.0 * kPi, method == Method::kUamRest);
    const auto poses = truth.poses_at(method == Method::kUamMid ? std::vector<double>{0.0, 0.5, 1.0}
                                                                : std::vector<double>{0.0, 1.0});
    const auto all = solve_all_closed_form<D>(method, poses);
    const auto found = reference::multistart<D>(method, poses, 30, seed + static_cast<unsigned>(i));
    ++*compared;
    for (const auto& b : found) {
      if (!(b.ode_misfit < 1e-8)) continue;
      const auto kappa = iterative_eigenvalues<D>(Lin<D>(b.fit.k.template topLeftCorner<D, D>()));
      bool inside = true;
      for (int j = 0; j < D; ++j)
        inside = inside && std::abs((std::sqrt(kappa(j)) / s).imag()) <
                               kPi + thresholds::kBranchBound - kCeresMargin;
      if (!inside) continue;
      ++*fits;
      ASSERT_TRUE(all.ok()) << "case " << i << ": " << all.failure().message;
      const double size = 1.0 + b.fit.k.cwiseAbs().maxCoeff();
      const bool listed = std::any_of(all->motions.begin(), all->motions.end(), [&](const auto& m) {
        return (m.motion.local_acceleration() - b.fit.k).cwiseAbs().maxCoeff() <= 1e-6 * size;
      });
      EXPECT_TRUE(listed) << method_name(method) << " " << D << "D case " << i
                          << ": the multistart's K (|K| = " << b.fit.k.norm() << ") is not listed; "
                          << all->searched;
    }
  }
}

TEST(Branches, TheCeresMultistartFindsNoRealUamTheEnumerationLacks) {
  int compared = 0, fits = 0;
  check_against_multistart<2>(Method::kUamRest, testing::test_seed() + 707, &compared, &fits);
  check_against_multistart<2>(Method::kUamMid, testing::test_seed() + 708, &compared, &fits);
  check_against_multistart<3>(Method::kUamRest, testing::test_seed() + 709, &compared, &fits);
  check_against_multistart<3>(Method::kUamMid, testing::test_seed() + 710, &compared, &fits);
  std::cout << "[branches] Ceres multistart (30 starts) on " << compared
            << " configurations: " << fits
            << " distinct real UAMs within the bound, each listed unless reported above\n";
  EXPECT_GT(fits, compared);  // the multistart does find branches beyond the principal one
}

// The ODE gap allowed a key-time motion: 1e-10, and beyond it (kappa / 30)^2 times that for a K
// whose eigenbasis (unit columns, from Eigen's eigensolver) has condition kappa above 30: such a
// motion is as poorly conditioned as its basis (thresholds::kKeyTimeMaxBasisCondition;
// docs/math.md, "Key times: the spectrum": 3 of 120,000 listed motions, at kappa 60 and 95,
// reached 2.1e-10).
template <int D>
double ode_tolerance(const ClosedFormMotion<D>& m) {
  const Eigen::Matrix<double, D, D> k = m.local_acceleration().template topLeftCorner<D, D>();
  Eigen::Matrix<std::complex<double>, D, D> p =
      Eigen::EigenSolver<Eigen::Matrix<double, D, D>>(k).eigenvectors();
  for (int c = 0; c < D; ++c) p.col(c).normalize();
  const double kappa = p.norm() * p.inverse().norm();
  return 1e-10 * std::max(1.0, std::pow(kappa / 30.0, 2));
}

// Key times: the poses of a true UAM at s = 0, tau, 1 (K and V N(0, 0.8^2) as in
// test_key_times.cpp, or turning past the principal strip), every motion the continuations reach
// (solver/key_times.hpp). No answer may be no-real-solution: a real UAM exists.
template <int D>
void check_key_time_branches(double tau, bool turning, unsigned seed) {
  sampling::ConfigurationSampler<D> sampler(seed);
  const int n = testing::sample_count("UAM_BRANCH_KEY_TIME_SAMPLES", 10);
  int listed = 0, not_found = 0, motions = 0, defaults_changed = 0;
  double worst_miss = 0.0;
  for (int i = 0; i < n; ++i) {
    const testing::TrueUam<D> truth =
        turning ? testing::sample_turning_uam<D>(sampler, 4.0 * kPi, false)
                : testing::sample_uam<D>(sampler);
    const auto poses = truth.poses(tau);
    const auto all = solve_all_uam_at_tau<D>(poses, tau);
    if (!all) {
      EXPECT_NE(all.failure().reason, Reason::kNoRealSolution) << all.failure().message;
      not_found += all.failure().reason == Reason::kNotFound;
      continue;
    }
    double nearest = HUGE_VAL;
    for (const BranchMotion<D>& b : all->motions) {
      ++motions;
      const double miss = pose_miss<D>(b.motion, poses, {0.0, tau, 1.0});
      worst_miss = std::max(worst_miss, miss);
      EXPECT_LE(miss, all->miss_bound) << "case " << i;
      EXPECT_LT(ode_gap<D>(b.motion), ode_tolerance<D>(b.motion)) << "case " << i;
      nearest = std::min(nearest, distance<D>(b.motion, truth));
    }
    // The default is solve_uam_at_tau's answer.
    const auto chosen = solve_uam_at_tau<D>(poses, tau);
    for (const BranchMotion<D>& b : all->motions)
      if (b.is_default && chosen)
        defaults_changed += !(b.motion.vertices(0.3) == chosen->vertices(0.3));
    // Conditioning of the poses themselves (not all->miss_bound, which an ill-conditioned motion
    // among those listed raises).
    const double cond =
        newton_pose_bound<D>({truth.frame(0.0), truth.frame(tau), truth.frame(1.0)}) /
        (thresholds::kConditionedResidual * thresholds::kEps);
    listed += nearest <= 1e-9 * cond;
  }
  std::cout << "[branches] key times D=" << D << " tau=" << tau << (turning ? " turning" : "")
            << ": the generating UAM listed in " << listed << " of " << n << " (" << not_found
            << " not-found), " << motions << " motions, worst pose miss " << worst_miss << "\n";
  EXPECT_EQ(defaults_changed, 0);
  // Measured 400 of 400 per dimension at 50 per tau and kind (docs/math.md, "Key times: the
  // spectrum").
  EXPECT_GE(listed, 0.99 * n) << "D " << D << " tau " << tau;
}

TEST(Branches, ListTheGeneratingUamAtKeyTimesIn2D) {
  for (double tau : {0.05, 0.3, 0.7, 0.95})
    for (bool turning : {false, true})
      check_key_time_branches<2>(tau, turning, testing::test_seed() + 705);
}
TEST(Branches, ListTheGeneratingUamAtKeyTimesIn3D) {
  for (double tau : {0.05, 0.3, 0.7, 0.95})
    for (bool turning : {false, true})
      check_key_time_branches<3>(tau, turning, testing::test_seed() + 706);
}

// The key-time search's lower bound on a block's measure, computed in the block's eigenbasis
// (linear_acceleration_energy), against acceleration_energy of the ClosedFormMotion through the
// ends with that linear block and a zero translation column (then A'' = A K has no translation
// part, so the two are the same quadrature by two evaluations); and each eigenpair's own bound
// (eigenpair_acceleration_energy), at most that measure. Bases of random directions (of
// condition up to the listing's kKeyTimeMaxBasisCondition), with real eigenvalues of either sign
// and conjugate pairs.
template <int D>
void check_linear_energy_in_the_eigenbasis(unsigned seed) {
  using CMatrix = Eigen::Matrix<cplx, D, D>;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double worst = 0.0, closest_pair = 0.0;
  int checked = 0;
  for (int c = 0; c < 200; ++c) {
    CMatrix p;
    Eigen::Matrix<cplx, D, 1> lambda;
    const bool pair = c % 2 == 1;
    int j = 0;
    if (pair) {  // (a + i w)^2 and its conjugate on columns q and conj(q)
      Eigen::Matrix<cplx, D, 1> q;
      for (int r = 0; r < D; ++r) q(r) = cplx(normal(rng), normal(rng));
      const cplx mu(uniform(rng), 3.0 * std::abs(uniform(rng)) + 0.1);
      p.col(0) = q.normalized(), p.col(1) = q.conjugate().normalized();
      lambda(0) = mu * mu, lambda(1) = std::conj(mu * mu);
      j = 2;
    }
    for (; j < D; ++j) {
      Eigen::Matrix<cplx, D, 1> q;
      for (int r = 0; r < D; ++r) q(r) = normal(rng);
      p.col(j) = q.normalized();
      lambda(j) = 4.0 * uniform(rng);
    }
    const CMatrix inverse = p.inverse();
    // The search lists blocks on bases up to this condition only.
    if (!(p.norm() * inverse.norm() <= thresholds::kKeyTimeMaxBasisCondition)) continue;
    Hom<D> k = Hom<D>::Zero();
    k.template topLeftCorner<D, D>() = (p * lambda.asDiagonal() * inverse).real();
    Hom<D> gb = Hom<D>::Identity();
    for (int r = 0; r < D; ++r)
      for (int col = 0; col <= D; ++col) gb(r, col) += 0.5 * normal(rng);
    const auto unit = ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), k, Hom<D>::Zero());
    const Eigen::FullPivLU<Hom<D>> s1(unit.sinhc_part(1.0));
    if (!s1.isInvertible()) continue;
    Hom<D> v = (gb - unit.cosh_part(1.0)) * s1.inverse();
    v.row(D).setZero();
    const auto m = ClosedFormMotion<D>::accelerated(Hom<D>::Identity(), k, v);
    const double energy = acceleration_energy<D>(m);
    const Eigen::Matrix<double, D, D> gb_l = gb.template topLeftCorner<D, D>();
    const double bound = linear_acceleration_energy<D>(p, inverse, lambda, gb_l);
    const double coarse = linear_acceleration_energy<D>(p, inverse, lambda, gb_l, 6);
    ASSERT_TRUE(std::isfinite(energy) && energy > 0.0) << "case " << c;
    worst = std::max(worst, std::abs(bound - energy) / energy);
    EXPECT_LE(coarse, bound) << "case " << c;
    for (int col = 0; col < D; ++col) {
      const double own = eigenpair_acceleration_energy<D>(p.col(col), lambda(col), gb_l);
      EXPECT_LE(own, energy * (1.0 + 1e-10)) << "case " << c << ", eigenpair " << col;
      closest_pair = std::max(closest_pair, own / energy);
    }
    ++checked;
  }
  std::cout << "D " << D << ": " << checked << " blocks, worst relative difference " << worst
            << "; an eigenpair's own bound at most " << closest_pair << " of the measure\n";
  EXPECT_GE(checked, 150);
  EXPECT_LT(worst, 1e-10);
}

TEST(Branches, TheKeyTimeMeasureBoundInTheEigenbasisIsTheMotionsOwnQuadrature) {
  check_linear_energy_in_the_eigenbasis<2>(testing::test_seed() + 708);
  check_linear_energy_in_the_eigenbasis<3>(testing::test_seed() + 709);
}

}  // namespace
}  // namespace uam
