#include "reference/screw.hpp"

#include <cmath>
#include <numbers>

namespace uam::reference {

namespace {
// Rigidity of M's linear part, and the distance from a half turn below which the axis of the
// turn is ill-determined by the skew part of R.
constexpr double kRigid = 1e-9;
constexpr double kHalfTurnGap = 1e-6;

// Rodrigues: the turn by a about the unit axis n.
Eigen::Matrix3d turn(const Eigen::Vector3d& n, double a) {
  Eigen::Matrix3d k;
  k << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  return Eigen::Matrix3d::Identity() + std::sin(a) * k + (1 - std::cos(a)) * k * k;
}
}  // namespace

std::optional<ScrewMotion> ScrewMotion::between(const Hom<3>& f0, const Hom<3>& f1) {
  const Hom<3> m = f1 * f0.inverse();
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const Eigen::Vector3d d = m.topRightCorner<3, 1>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > kRigid ||
      std::abs(r.determinant() - 1) > kRigid)
    return std::nullopt;
  ScrewMotion s;
  s.f0_ = f0;
  // Axis from the skew part (sin theta n), angle from the trace (1 + 2 cos theta).
  const Eigen::Vector3d w(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  const double sin_theta = 0.5 * w.norm(), cos_theta = 0.5 * (r.trace() - 1);
  s.theta_ = std::atan2(sin_theta, cos_theta);
  if (std::numbers::pi - s.theta_ < kHalfTurnGap) return std::nullopt;
  if (sin_theta < 1e-300) {  // no turn: a pure translation
    s.theta_ = 0;
    s.slide_ = d.norm();
    s.n_ = s.slide_ > 0 ? Eigen::Vector3d(d / s.slide_) : Eigen::Vector3d::UnitZ();
    s.c_.setZero();
    return s;
  }
  s.n_ = w / w.norm();
  s.slide_ = d.dot(s.n_);
  // The axis point c orthogonal to n: (I - R) c = d - s n, solved on the plane normal to n, where
  // I - R is invertible; adding n n^T makes the 3x3 system regular without changing c.
  const Eigen::Matrix3d a = Eigen::Matrix3d::Identity() - r + s.n_ * s.n_.transpose();
  s.c_ = a.partialPivLu().solve(d - s.slide_ * s.n_);
  return s;
}

Hom<3> ScrewMotion::pose(double t) const {
  Hom<3> m = Hom<3>::Identity();
  const Eigen::Matrix3d r = turn(n_, t * theta_);
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 1>() = c_ - r * c_ + t * slide_ * n_;
  return m * f0_;
}

}  // namespace uam::reference
