// The screw motion between two congruent 3D poses, built without the solver (Chasles): the
// rigid world motion M = F1 F0^-1 = [[R, d], [0, 1]] is a turn by theta about an axis with unit
// direction n through a point c, followed by a slide s along n; the screw motion turns by
// t theta and slides by t s:  M(t) x = c + R(t theta) (x - c) + t s n.  The SAM between rigid
// poses is this motion (thesis sec. 2.1), which `uam check` tests.
#pragma once

#include <optional>

#include "solver/types.hpp"

namespace uam::reference {

class ScrewMotion {
 public:
  /// The screw motion taking F0 to F1, or nothing when M = F1 F0^-1 is not rigid (|R^T R - I|
  /// or |det R - 1| above 1e-9) or is a half turn (theta = pi: the direction of turn is not
  /// unique).
  static std::optional<ScrewMotion> between(const Hom<3>& f0, const Hom<3>& f1);
  /// The world frame at t: M(t) F0.
  Hom<3> pose(double t) const;
  double angle() const { return theta_; }

 private:
  Hom<3> f0_;
  Eigen::Vector3d n_, c_;
  double theta_ = 0.0, slide_ = 0.0;
};

}  // namespace uam::reference
