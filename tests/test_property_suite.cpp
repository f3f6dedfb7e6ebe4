// `uam check`'s property suite passes on the motions of the project and fails, naming the
// property, when a motion is deliberately broken.
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "comparison/catalog.hpp"
#include "experiments/property_suite.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

// A motion run on a distorted clock: phi(t) = t + a t (1 - t) (1 - 2 t) keeps t = 0, 1/2 and 1
// (so the poses are still met, and phi(1 - t) = 1 - phi(t) keeps it reversible) but makes the
// local acceleration vary along the motion.
template <int D>
class DistortedClock final : public AnyMotion<D> {
 public:
  explicit DistortedClock(std::shared_ptr<const AnyMotion<D>> m) : m_(std::move(m)) {}
  std::string name() const override { return m_->name(); }
  Hom<D> piece_pose(int, double t) const override {
    return m_->pose(t + 0.05 * t * (1 - t) * (1 - 2 * t));
  }

 private:
  std::shared_ptr<const AnyMotion<D>> m_;
};

template <int D>
MotionFactory<D> broken_uam_mid() {
  return [](const std::string& name,
            const std::vector<Vertices<D>>& poses) -> Result<std::shared_ptr<const AnyMotion<D>>> {
    auto m = make_motion<D>(name, poses);
    if (!m || name != "uam-mid") return m;
    return std::shared_ptr<const AnyMotion<D>>(std::make_shared<DistortedClock<D>>(*m));
  };
}

PropertyOptions small() {
  PropertyOptions o;
  o.configurations = testing::sample_count("UAM_PROPERTY_CONFIGURATIONS", 6);
  o.quiet = true;
  return o;
}

TEST(PropertySuite, EveryClaimHoldsForTheProjectsMotions) {
  std::ostringstream progress, out, err;
  const auto rows = run_properties(small(), MotionFactories::standard(), progress);
  EXPECT_EQ(report_properties(rows, small(), out, err), 0) << out.str();
  std::set<std::string> properties;
  for (const auto& r : rows) properties.insert(r.property);
  for (const char* p : {"boundary-conditions", "constant-local-acceleration", "zero-unsteadiness",
                        "affine-invariance", "reversibility", "sam-is-uam-at-its-midpoint",
                        "rigid-stays-rigid", "similar-stays-similar", "no-flips", "no-cusps",
                        "flips-at-a-half-turn", "sam-is-the-screw-motion"})
    EXPECT_TRUE(properties.count(p)) << p;
}

TEST(PropertySuite, FailsNamingThePropertyWhenAMotionIsBroken) {
  std::ostringstream progress, out, err;
  const auto rows = run_properties(small(), {broken_uam_mid<2>(), broken_uam_mid<3>()}, progress);
  EXPECT_EQ(report_properties(rows, small(), out, err), 1);
  std::set<std::string> failed;
  for (const auto& r : rows)
    if (!r.pass) failed.insert(r.property + " " + r.method);
  // The clock keeps the poses, reversibility and affine invariance; it breaks exactly these.
  EXPECT_EQ(failed, (std::set<std::string>{"constant-local-acceleration uam-mid",
                                           "sam-is-uam-at-its-midpoint uam-mid"}));
  EXPECT_NE(out.str().find("FAILED: constant-local-acceleration (uam-mid, 2D)"), std::string::npos)
      << out.str();
}

}  // namespace
}  // namespace uam
