// `uam compare` on its named configurations: every applicable motion is measured, meets its
// poses, and the SAM's known measures come out (zero unsteadiness, constant local acceleration).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "comparison/catalog.hpp"
#include "experiments/compare.hpp"

namespace uam {
namespace {

TEST(Compare, MeasuresEveryMotionOnEveryNamedConfiguration) {
  CompareOptions o;
  o.out_dir = ::testing::TempDir() + "/uam-compare-test";
  o.samples = 60;
  std::ostringstream out, err;
  ASSERT_EQ(run_compare(o, out, err), 0) << err.str();
  std::ifstream in(o.out_dir + "/compare.json");
  const auto doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc.size(), compare_configuration_names().size());
  for (const auto& c : doc) {
    const std::string name = c["configuration"];
    EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/compare-" + name + ".png")) << name;
    ASSERT_EQ(c["motions"].size(), motion_kinds().size());
    // The principal order-3 branch reaches past arccosh's cut (lambda_c(3) = -4.79 < -1), and
    // real roots past its own: wherever uam-rest exists, jerk-rest does.
    std::map<std::string, bool> exists;
    for (const auto& m : c["motions"]) exists[m["method"]] = m["exists"];
    if (exists["uam-rest"]) {
      EXPECT_TRUE(exists["jerk-rest"]) << name;
    }
    for (const auto& m : c["motions"]) {
      if (!m["exists"].get<bool>()) continue;
      EXPECT_LT(m["boundary_error"].get<double>(), 1e-12) << name << " " << m["method"];
      if (m["method"] == "sam") {
        EXPECT_LT(m["unsteadiness_max"].get<double>(), 1e-12) << name;
        EXPECT_LT(m["local_acceleration_deviation_max"].get<double>(),
                  1e-12 * std::max(1.0, m["local_acceleration_mean_norm"].get<double>()))
            << name;
      }
    }
  }
  o.configurations = {"no-such-configuration"};
  EXPECT_EQ(run_compare(o, out, err), 2);
  EXPECT_NE(err.str().find("unknown configuration"), std::string::npos);
}

}  // namespace
}  // namespace uam
