// Frames of poses (solver/pose.hpp): the power-of-two scaling that keeps tiny and huge poses in
// range is exact, so a pose scaled by 2^k has exactly the scaled frame inverse and the same
// condition and normalised volume at every size double precision can hold.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "solver/pose.hpp"

namespace uam {
namespace {

TEST(Pose, PowerOfTwoScaleBringsEveryNormalSizeToOneTwo) {
  for (double x : {std::numeric_limits<double>::min(), 1e-300, 3e-17, 0.75, 1.0, 1.5, 2.0, 1e10,
                   1e300, 0x1p1022, 0x1.fp1022}) {
    const double p = power_of_two_scale(x);
    EXPECT_GE(x * p, 1.0) << x;
    EXPECT_LT(x * p, 2.0) << x;
    int exponent = 0;
    EXPECT_EQ(std::frexp(p, &exponent), 0.5) << x << ": not a power of two";
  }
  // No such power of two: the callers divide instead.
  for (double x : {0.0, 4.9e-324, 1e-310, 0x1p1023, std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::infinity(), std::nan(""), -1.0})
    EXPECT_EQ(power_of_two_scale(x), 0.0) << x;
}

TEST(Pose, ScaledPoseHasExactlyTheScaledInverseAndTheSameShape) {
  const Vertices<2> base = (Vertices<2>() << 0.3, 1.7, -0.4, -0.2, 0.1, 1.3).finished();
  const auto f = world_from_local<2>(base, "pose");
  ASSERT_TRUE(f);
  const FrameInverse<2> inv = inverse_of<2>(*f);
  const double cond = frame_condition<2>(*f, inv);
  for (int k : {-1000, -500, -60, -1, 1, 60, 500, 1000}) {
    const double s = std::ldexp(1.0, k);
    const auto fs = world_from_local<2>(Vertices<2>(base * s), "scaled pose");
    ASSERT_TRUE(fs) << k;
    const FrameInverse<2> inv_s = inverse_of<2>(*fs);
    // E^-1 / 2^k bit for bit: every scaling on the way was by a power of two.
    EXPECT_EQ(inv_s.inverse_edges, Lin<2>(inv.inverse_edges / s)) << k;
    EXPECT_EQ(frame_condition<2>(*fs, inv_s), cond) << k;
  }
}

}  // namespace
}  // namespace uam
