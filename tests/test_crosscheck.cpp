// `uam crosscheck` as a user runs it: every pair that is a pass criterion passes on a small
// built-in set, the JSON report names each pair, and bad flags are an error.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "testing/seed.hpp"
#include "tests/process.hpp"

namespace uam {
namespace {

TEST(Crosscheck, SmallDefaultSetPassesAndWritesEveryPairAsJson) {
  const std::string json_path = ::testing::TempDir() + "crosscheck.json";
  std::remove(json_path.c_str());
  // Per regime and map: 3, or fewer where the sanitized suites set UAM_CROSSCHECK_PER_REGIME.
  const int per_regime = testing::sample_count("UAM_CROSSCHECK_PER_REGIME", 3);
  const auto r =
      testing::run_process(testing::uam_binary() + " crosscheck -n " + std::to_string(per_regime) +
                               " --seed 5 --order-n-every 3 --json " + json_path + " 2>/dev/null",
                           "");
  EXPECT_EQ(r.exit_status, 0) << r.out;
  EXPECT_NE(r.out.find("odeint"), std::string::npos) << r.out;
  std::ifstream in(json_path);
  ASSERT_TRUE(in.good());
  const auto report = nlohmann::json::parse(in);
  // 9 sampled regimes and 10 structured maps in general position, in 2D and 3D.
  EXPECT_EQ(report["configurations"], per_regime * (9 + 10) * 2);
  EXPECT_NE(r.out.find("structured maps in general position"), std::string::npos) << r.out;
  EXPECT_TRUE(report.contains("closed_form_declined_per_family"));
  EXPECT_TRUE(report["matfun_declined_per_family"].is_object());
  // jerk-rest and order-3, each against odeint, Ceres and MPFR.
  ASSERT_EQ(report["order_n_pairs"].size(), 6u);
  for (const auto& p : report["order_n_pairs"]) {
    EXPECT_GT(p["cases"].get<int>(), 0) << p["method"] << " " << p["reference"];
    EXPECT_GT(p["both"].get<int>(), 0) << p["method"] << " " << p["reference"];
    EXPECT_EQ(p["failures"].get<int>(), 0) << p["method"] << " " << p["reference"];
  }
  ASSERT_EQ(report["pairs"].size(), 7u);
  for (const auto& p : report["pairs"]) {
    EXPECT_GT(p["cases"].get<int>(), 0) << p["reference"];
    if (p["pass_criterion"].get<bool>()) {
      EXPECT_EQ(p["existence_disagreements"].get<int>(), 0) << p["reference"];
      EXPECT_EQ(p["failures"].get<int>(), 0) << p["reference"];
      EXPECT_TRUE(p["first_failures"].empty()) << p["reference"];
    }
  }
}

TEST(Crosscheck, BadSizeIsAnError) {
  const auto r = testing::run_process(testing::uam_binary() + " crosscheck -n 0 2>&1", "");
  EXPECT_NE(r.exit_status, 0);
  EXPECT_NE(r.out.find("per-regime"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace uam
