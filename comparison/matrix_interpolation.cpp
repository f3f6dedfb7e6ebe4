#include "comparison/matrix_interpolation.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "solver/solve.hpp"

namespace uam {
namespace {

template <int D>
using Ptr = std::shared_ptr<const AnyMotion<D>>;

template <int D>
class Lerp final : public AnyMotion<D> {
 public:
  Lerp(const Hom<D>& f0, const Hom<D>& f1) : f0_(f0), f1_(f1) {}
  std::string name() const override { return "lerp"; }
  Hom<D> piece_pose(int, double t) const override { return (1.0 - t) * f0_ + t * f1_; }
  std::optional<MotionState<D>> analytic_state(double t) const override {
    return MotionState<D>{piece_pose(0, t), f1_ - f0_, Hom<D>::Zero()};
  }

 private:
  Hom<D> f0_, f1_;
};

// The rotation of the polar decomposition and its interpolation R0 exp(t log(R0^T R1)).
template <int D>
struct RotationPath;

template <>
struct RotationPath<2> {
  Lin<2> r0;
  double angle = 0.0;
  RotationPath(const Lin<2>& a, const Lin<2>& b) : r0(a) {
    const Lin<2> rel = a.transpose() * b;
    angle = std::atan2(rel(1, 0), rel(0, 0));
  }
  Lin<2> at(double t) const { return r0 * Eigen::Rotation2Dd(t * angle).toRotationMatrix(); }
};

template <>
struct RotationPath<3> {
  Lin<3> r0;
  Eigen::AngleAxisd rel;
  RotationPath(const Lin<3>& a, const Lin<3>& b) : r0(a), rel(Lin<3>(a.transpose() * b)) {}
  Lin<3> at(double t) const {
    return r0 * Eigen::AngleAxisd(t * rel.angle(), rel.axis()).toRotationMatrix();
  }
};

template <int D>
class Polar final : public AnyMotion<D> {
 public:
  Polar(const Lin<D>& r0, const Lin<D>& s0, const Lin<D>& r1, const Lin<D>& s1, const Hom<D>& f0,
        const Hom<D>& f1)
      : rotation_(r0, r1),
        s0_(s0),
        s1_(s1),
        p0_(f0.template topRightCorner<D, 1>()),
        p1_(f1.template topRightCorner<D, 1>()) {}
  std::string name() const override { return "polar"; }
  Hom<D> piece_pose(int, double t) const override {
    Hom<D> f = Hom<D>::Identity();
    f.template topLeftCorner<D, D>() = rotation_.at(t) * ((1.0 - t) * s0_ + t * s1_);
    f.template topRightCorner<D, 1>() = (1.0 - t) * p0_ + t * p1_;
    return f;
  }

 private:
  RotationPath<D> rotation_;
  Lin<D> s0_, s1_;
  Eigen::Matrix<double, D, 1> p0_, p1_;
};

// M = R S with R orthogonal (a rotation when det M > 0, a rotation times a mirror when
// det M < 0) and S symmetric positive definite, from the SVD M = U W V^T: R = U V^T,
// S = V W V^T.
template <int D>
void polar_decomposition(const Lin<D>& m, Lin<D>* r, Lin<D>* s) {
  const Eigen::JacobiSVD<Lin<D>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  *r = svd.matrixU() * svd.matrixV().transpose();
  *s = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
}

template <int D>
class Alexa final : public AnyMotion<D> {
 public:
  Alexa(const Hom<D>& log0, const Hom<D>& log1) : log0_(log0), log1_(log1) {}
  std::string name() const override { return "alexa"; }
  Hom<D> piece_pose(int, double t) const override {
    // exp(M) of a homogeneous M (corner 0) is the SAM exp(s M) at s = 1.
    return ClosedFormMotion<D>::steady(Hom<D>::Identity(), (1.0 - t) * log0_ + t * log1_)
        .relative_pose(1.0);
  }

 private:
  Hom<D> log0_, log1_;
};

template <int D>
Result<Hom<D>> frame_of(const Vertices<D>& p, const char* name) {
  return world_from_local<D>(p, name);
}

}  // namespace

template <int D>
Result<Ptr<D>> make_lerp(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f0 = frame_of<D>(p0, "P0");
  if (!f0) return f0.failure();
  const auto f1 = frame_of<D>(p1, "P1");
  if (!f1) return f1.failure();
  return Ptr<D>(std::make_shared<Lerp<D>>(*f0, *f1));
}

template <int D>
Result<Ptr<D>> make_polar(const Vertices<D>& p0, const Vertices<D>& p1) {
  const auto f0 = frame_of<D>(p0, "P0");
  if (!f0) return f0.failure();
  const auto f1 = frame_of<D>(p1, "P1");
  if (!f1) return f1.failure();
  const Lin<D> e0 = f0->template topLeftCorner<D, D>(), e1 = f1->template topLeftCorner<D, D>();
  if (orientation_of<D>(*f0) != orientation_of<D>(*f1))
    return Failure{Reason::kNoRealSolution,
                   "polar: P1 is a mirror image of P0 (the frames' determinants differ in "
                   "sign): no rotation path between them"};
  Lin<D> r0, s0, r1, s1;
  polar_decomposition<D>(e0, &r0, &s0);
  polar_decomposition<D>(e1, &r1, &s1);
  return Ptr<D>(std::make_shared<Polar<D>>(r0, s0, r1, s1, *f0, *f1));
}

template <int D>
Result<Ptr<D>> make_alexa(const Vertices<D>& p0, const Vertices<D>& p1) {
  // log F of a world frame F is the SAM's L from the standard simplex (frame I) to F.
  const Vertices<D> standard = vertices_of<D>(Hom<D>::Identity());
  const auto sam0 = unchecked_sam<D>(standard, p0);
  if (!sam0)
    return Failure{sam0.failure().reason,
                   "alexa: no real log of the world frame F0 (the G1 of the SAM from the standard "
                   "simplex to P0): " +
                       sam0.failure().message};
  const auto sam1 = unchecked_sam<D>(standard, p1);
  if (!sam1)
    return Failure{sam1.failure().reason,
                   "alexa: no real log of the world frame F1 (the G1 of the SAM from the standard "
                   "simplex to P1): " +
                       sam1.failure().message};
  return Ptr<D>(std::make_shared<Alexa<D>>(sam0->local_velocity(), sam1->local_velocity()));
}

template Result<Ptr<2>> make_lerp<2>(const Vertices<2>&, const Vertices<2>&);
template Result<Ptr<3>> make_lerp<3>(const Vertices<3>&, const Vertices<3>&);
template Result<Ptr<2>> make_polar<2>(const Vertices<2>&, const Vertices<2>&);
template Result<Ptr<3>> make_polar<3>(const Vertices<3>&, const Vertices<3>&);
template Result<Ptr<2>> make_alexa<2>(const Vertices<2>&, const Vertices<2>&);
template Result<Ptr<3>> make_alexa<3>(const Vertices<3>&, const Vertices<3>&);

}  // namespace uam
