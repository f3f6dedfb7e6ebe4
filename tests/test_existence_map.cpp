// `uam map`: the closed-form criteria on known spectra, a coarse map of every slice in which every
// cell away from the boundary agrees with the criterion, and the Monte-Carlo tally.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "analysis/existence_criteria.hpp"
#include "experiments/existence_map.hpp"
#include "experiments/key_time_map.hpp"

namespace uam {
namespace {

using nlohmann::json;

Vertices<2> moved(const Eigen::Matrix2d& e) {
  Vertices<2> v;
  v << 0, e(0, 0), e(0, 1), 0, e(1, 0), e(1, 1);
  return v;
}

const Vertices<2> kUnit = moved(Eigen::Matrix2d::Identity());

TEST(ExistenceCriteria, MatchMathMdOnKnownSpectra) {
  // docs/math.md's counterexample: eigenvalues -2 and -0.5. No SAM, no UAM from rest.
  const Vertices<2> p1 = moved(Eigen::Vector2d(-2, -0.5).asDiagonal());
  EXPECT_EQ(analytic_existence("sam", {kUnit, p1}).cls, CellClass::kNoRealSolution);
  EXPECT_EQ(analytic_existence("uam-rest", {kUnit, p1}).cls, CellClass::kNoRealSolution);
  // Eigenvalues -0.5 and -0.25: no SAM, but a UAM from rest (both in (-1, 0)).
  const Vertices<2> p2 = moved(Eigen::Vector2d(-0.5, -0.25).asDiagonal());
  EXPECT_EQ(analytic_existence("sam", {kUnit, p2}).cls, CellClass::kNoRealSolution);
  EXPECT_EQ(analytic_existence("uam-rest", {kUnit, p2}).cls, CellClass::kExists);
  // A turn by 3 rad: complex eigenvalues, every method exists.
  Eigen::Matrix2d r;
  r << std::cos(3.0), -std::sin(3.0), std::sin(3.0), std::cos(3.0);
  EXPECT_EQ(analytic_existence("sam", {kUnit, moved(r)}).cls, CellClass::kExists);
  // uam-mid: c = Em^-1 (E0 + E1) / 2 = -2 I when Pm = -P0 / 2 ... about the origin and P1 = P0:
  // no principal motion, but -2 I is a multiple of the identity, so another branch (a spiral
  // family) is real; c = diag(-2, -3) (two simple eigenvalues below -1) has none.
  const Vertices<2> pm = moved(-0.5 * Eigen::Matrix2d::Identity());
  EXPECT_EQ(analytic_existence("uam-mid", {kUnit, pm, kUnit}).cls, CellClass::kOtherBranch);
  const Vertices<2> pm2 = moved(Eigen::Vector2d(-0.5, -1.0 / 3.0).asDiagonal());
  EXPECT_EQ(analytic_existence("uam-mid", {kUnit, pm2, kUnit}).cls, CellClass::kNoRealSolution);
  // uam-rest: G1 = -2 I (another branch) against a Jordan block at -2 (none: a single block
  // below -1 has no equal partner, docs/math.md "Every real UAM").
  EXPECT_EQ(analytic_existence("uam-rest", {kUnit, moved(-2.0 * Eigen::Matrix2d::Identity())}).cls,
            CellClass::kOtherBranch);
  Eigen::Matrix2d jordan;
  jordan << -2, 1, 0, -2;
  EXPECT_EQ(analytic_existence("uam-rest", {kUnit, moved(jordan)}).cls, CellClass::kNoRealSolution);
  // The branch point itself: G1 = -I for uam-rest.
  const Criterion at = analytic_existence("uam-rest", {kUnit, moved(-Eigen::Matrix2d::Identity())});
  EXPECT_EQ(at.branch_distance, 0.0);
  // A collinear pose.
  Vertices<2> flat;
  flat << 0, 1, 2, 0, 1, 2;
  EXPECT_EQ(analytic_existence("uam-mid", {kUnit, flat, kUnit}).cls, CellClass::kDegenerate);
}

TEST(ExistenceCriteria, EigenvaluesByTheQuadraticFormula) {
  Eigen::Matrix2d m;
  m << 2, 1, 1, 2;
  const auto ev = eigenvalues_2x2(m);
  EXPECT_DOUBLE_EQ(ev[0].real(), 3.0);
  EXPECT_DOUBLE_EQ(ev[1].real(), 1.0);
  m << 0, -1, 1, 0;
  const auto rot = eigenvalues_2x2(m);
  EXPECT_DOUBLE_EQ(rot[0].imag(), 1.0);
  EXPECT_DOUBLE_EQ(rot[0].real(), 0.0);
}

// A coarse map of every slice: every judged cell (away from the boundary and the branch point)
// agrees with the criterion, the references confirm their sample, the files are written, and
// the maps are not trivial (both classes appear where the slice is built to show them).
TEST(ExistenceMap, CoarseMapOfEverySliceAgreesWithTheCriterion) {
  const std::string dir = ::testing::TempDir() + "/uam-map-test";
  std::filesystem::remove_all(dir);
  MapOptions o;
  o.out_dir = dir;
  o.nx = 24;
  o.ny = 18;
  o.confirm = 4;
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_map(o, out, err), 0) << out.str() << err.str();
  std::ifstream in(dir + "/map.json");
  const json j = json::parse(in);
  ASSERT_EQ(j["slices"].size(), map_slices().size());
  for (const auto& slice : j["slices"]) {
    EXPECT_TRUE(
        std::filesystem::exists(dir + "/map-" + slice["slice"].get<std::string>() + ".png"));
    EXPECT_TRUE(
        std::filesystem::exists(dir + "/map-" + slice["slice"].get<std::string>() + ".csv"));
    for (const auto& m : slice["methods"]) {
      EXPECT_EQ(m["disagreements"], 0) << slice["slice"] << " " << m["method"];
      EXPECT_EQ(m["references"]["contradicted"], 0) << slice["slice"] << " " << m["method"];
      if (m["criterion_exact"].get<bool>()) {
        EXPECT_GT(m["judged_cells"].get<int>(), 300);
      }
    }
  }
  // The uniform-scale slice: below the principal region, the solver answers a motion off the
  // principal branch, and the criterion says so, cell for cell (no disagreement above).
  for (const auto& slice : j["slices"]) {
    if (slice["slice"] != "uniform-scale") continue;
    for (const auto& m : slice["methods"]) {
      EXPECT_GT(m["classes"]["another-branch"].get<int>(), 0) << m["method"];
    }
  }
  const auto& sam = j["slices"][0]["methods"][0];
  ASSERT_EQ(sam["method"], "sam");
  EXPECT_GT(sam["classes"]["exists"].get<int>(), 0);
  EXPECT_GT(sam["classes"]["no-real-solution"].get<int>(), 0);
  EXPECT_GT(sam["boundary_segments"].get<int>(), 0);
  EXPECT_GT(sam["references"]["confirmed"].get<int>(), 0);
}

TEST(ExistenceMap, UnknownSliceIsAnError) {
  MapOptions o;
  o.slices = {"no-such-slice"};
  std::ostringstream out, err;
  EXPECT_EQ(run_map(o, out, err), 2);
  EXPECT_NE(err.str().find("unknown slice"), std::string::npos);
}

TEST(MonteCarlo, TalliesEveryConfigurationWithAnInterval) {
  const std::string dir = ::testing::TempDir() + "/uam-mc-test";
  MonteCarloOptions o;
  o.out_dir = dir;
  o.samples = 2000;
  o.distribution = "near-rigid";
  o.quiet = true;
  std::ostringstream out, err;
  ASSERT_EQ(run_monte_carlo(o, out, err), 0) << err.str();
  std::ifstream in(dir + "/monte-carlo.json");
  const json j = json::parse(in);
  ASSERT_EQ(j["results"].size(), 8u);  // 4 methods x 2 dimensions
  for (const auto& r : j["results"]) {
    EXPECT_EQ(
        r["exists"].get<long>() + r["no_real_solution"].get<long>() + r["degenerate"].get<long>(),
        2000);
    const double f = r["nonexistence_fraction"], lo = r["nonexistence_ci95"][0],
                 hi = r["nonexistence_ci95"][1];
    EXPECT_LE(lo, f);
    EXPECT_GE(hi, f);
    EXPECT_GT(hi - lo, 0.0);
  }
  o.distribution = "nonsense";
  EXPECT_EQ(run_monte_carlo(o, out, err), 2);
}

// The key-time map writes its files; Newton and the independent Ceres fit find a UAM in most
// cells and agree in most of those (the 48 x 36 default: 1283 agree, 166 on other branches,
// 227 Newton only, 42 Ceres only, 10 neither). The Ceres-only cells, where the continued Newton
// solve misses a UAM, lie in the band of turns near a full turn (theta above 340 degrees).
TEST(KeyTimeMap, WritesItsFilesAndTheTwoSolversMostlyAgree) {
  KeyTimeMapOptions o;
  o.out_dir = ::testing::TempDir() + "/uam-key-time-map-test";
  o.nx = 16;
  o.ny = 12;
  std::ostringstream out, err;
  ASSERT_EQ(run_key_time_map(o, out, err), 0) << err.str();
  for (const char* f : {"/key-time-map.csv", "/key-time-map.png", "/key-time-map.svg"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir + f)) << f;
  std::ifstream in(o.out_dir + "/key-time-map.json");
  const auto doc = nlohmann::json::parse(in);
  const auto& n = doc["counts"];
  const int cells = 16 * 12;
  EXPECT_EQ(n["both-agree"].get<int>() + n["both-other-branch"].get<int>() +
                n["newton-only"].get<int>() + n["ceres-only"].get<int>() + n["neither"].get<int>(),
            cells);
  EXPECT_GE(n["both-agree"].get<int>(), cells / 2);
  EXPECT_LE(n["ceres-only"].get<int>(), cells / 10);
}

}  // namespace
}  // namespace uam
