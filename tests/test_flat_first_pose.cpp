// A nearly flat first pose (normalised volume 1e-9 .. 1e-6) in 3D: the SAM and the UAM from rest
// come from the pencil (F1, F0) (solver/pencil_motion.hpp) and must match the 128-bit reference
// along the whole motion, within the accuracy the pose's conditioning allows.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "reference/high_precision.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// eps cond_F(E0) is the sensitivity of the motion to rounding of P0; 64 of it is the bar the
// pencil path checks at the poses, here required at every time.
constexpr double kBarPerConditioning = 64 * 2.220446049250313e-16;

TEST(FlatFirstPose, PencilMotionMatchesHighPrecisionAlongTheMotion) {
  sampling::ConfigurationSampler<3> s(testing::test_seed() + 97);
  int compared = 0, pencil = 0;
  double worst_ratio = 0.0;
  std::map<std::string, int> no_truth;  // why the reference gave no answer
  for (int trial = 0; trial < 200; ++trial) {
    Vertices<3> p0 = s.random_pose();
    // Flatten: vertex 3 onto the plane of the others, then lift it by h along the normal.
    const Eigen::Vector3d n = (p0.col(1) - p0.col(0)).cross(p0.col(2) - p0.col(0)).normalized();
    const double h = std::pow(10.0, s.uniform(-9.0, -6.0));
    p0.col(3) -= n * n.dot(p0.col(3) - p0.col(0));
    p0.col(3) += h * n;
    const auto c = s.sample(sampling::Regime::kGeneric);
    const Vertices<3> p1 = c.p1;
    for (const Method m : {Method::kSam, Method::kUamRest}) {
      const auto motion = solve_closed_form<3>(m, {p0, p1});
      if (!motion) continue;
      pencil += motion->uses_pencil();
      const auto truth = reference::high_precision_solve(m, {p0, p1});
      if (!truth) {
        ++no_truth[reason_name(truth.failure().reason)];
        continue;
      }
      ++compared;
      const double cond = frame_condition<3>(*world_from_local<3>(p0, "P0"));
      const double scale = sampling::scale_of<3>({p0, p1});
      for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const double err = (motion->vertices(t) - truth->vertices(t)).cwiseAbs().maxCoeff() / scale;
        const double ratio = err / (kBarPerConditioning * cond);
        worst_ratio = std::max(worst_ratio, ratio);
        EXPECT_LE(ratio, 1.0) << method_name(m) << " trial " << trial << " t = " << t
                              << " h = " << h << " err " << err;
      }
    }
  }
  std::cout << "[flat first pose] compared " << compared << " motions, " << pencil
            << " through the pencil; worst error / (64 eps cond) = " << worst_ratio
            << "; no reference:";
  for (const auto& [why, n] : no_truth) std::cout << " " << why << " " << n;
  std::cout << "\n";
  EXPECT_GE(compared, 40);
  EXPECT_GE(pencil, compared / 2);
}

}  // namespace
}  // namespace uam
