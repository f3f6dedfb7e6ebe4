// The order-n existence region (experiments/order_region.hpp): the solver's own map of where a
// real M is found agrees with lambda_c(n), and from order 3 no cell is left without a motion.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/order_region.hpp"

namespace uam {
namespace {

TEST(OrderRegion, TheSolversBoundaryIsLambdaCAndOrderThreeAlwaysHasARealMotion) {
  OrderRegionOptions o;
  o.out_dir = ::testing::TempDir() + "/uam-order-region-test";
  o.nx = 67;
  o.ny = 9;
  std::ostringstream out, err;
  ASSERT_EQ(run_order_region(o, out, err), 0) << out.str() << err.str();
  for (const char* f :
       {"order-region.csv", "order-region.json", "order-region.png", "order-region.svg"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir + "/" + f)) << f;
  std::ifstream in(o.out_dir + "/order-region.json");
  const auto doc = nlohmann::json::parse(in);
  const double expected_cut[] = {0.0, -1.0, -4.7864208078238961, -17.951224408141453};
  for (int n = 1; n <= 4; ++n) {
    const auto& entry = doc["orders"][std::to_string(n)];
    EXPECT_NEAR(entry["lambda_c"].get<double>(), expected_cut[n - 1], 1e-12) << n;
    EXPECT_TRUE(entry["boundary_agrees"].get<bool>()) << n;
    const auto& counts = entry["counts"];
    if (n <= 2) {
      // Only the real axis left of the cut: the cells of the middle row with Re lambda < cut.
      EXPECT_GT(counts["none"].get<int>(), 0) << n;
      EXPECT_LT(counts["none"].get<int>(), o.nx) << n;
      EXPECT_EQ(counts["real-root-past-the-cut"].get<int>(), 0) << n;
    } else {
      EXPECT_EQ(counts["none"].get<int>(), 0) << n;
      EXPECT_GT(counts["real-root-past-the-cut"].get<int>(), 0) << n;
    }
  }
}

}  // namespace
}  // namespace uam
