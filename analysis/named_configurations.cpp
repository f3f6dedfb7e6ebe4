#include "analysis/named_configurations.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "comparison/catalog.hpp"

namespace uam {

template <int D>
Vertices<D> placed(const Lin<D>& e, const Eigen::Matrix<double, D, 1>& t) {
  Vertices<D> v;
  v.col(0) = t;
  for (int k = 0; k < D; ++k) v.col(k + 1) = t + e.col(k);
  return v;
}

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix2d turn(double degrees) { return plane_rotation(degrees * kPi / 180); }

Eigen::Matrix2d stretch(double sx, double sy) { return Eigen::Vector2d(sx, sy).asDiagonal(); }

Vertices<2> at(const Eigen::Matrix2d& e, double x, double y) {
  return placed<2>(e, Eigen::Vector2d(x, y));
}

}  // namespace

const std::vector<NamedConfiguration<2>>& named_configurations_2d() {
  static const std::vector<NamedConfiguration<2>> c = [] {
    std::vector<NamedConfiguration<2>> v;
    const Eigen::Matrix2d id = Eigen::Matrix2d::Identity();
    v.push_back({"turn-and-stretch",
                 "a quarter-turn-and-a-half with a 1.6x stretch; the intermediate pose lifted off "
                 "the SAM's path",
                 at(id, 0, 0),
                 at(turn(70) * stretch(1.3, 1.0), 1.6, 1.6),
                 at(turn(135) * stretch(1.6, 1.0), 3.2, 0.2),
                 {at(id, 0, 0), at(turn(70) * stretch(1.3, 1.0), 1.6, 1.6),
                  at(turn(135) * stretch(1.6, 1.0), 3.2, 0.2),
                  at(turn(200) * stretch(1.2, 1.0), 4.6, 1.4)}});
    Eigen::Matrix2d shear, half_shear;
    shear << 1, 2, 0, 1;
    half_shear << 1, 1, 0, 1;
    v.push_back({"shear",
                 "a pure shear (a Jordan block), the intermediate pose raised by 0.8",
                 at(id, 0, 0),
                 at(half_shear, 0.5, 0.8),
                 at(shear, 1.0, 0.0),
                 {}});
    v.push_back({"near-half-turn",
                 "turns of 170 degrees about the origin: eigenvalues next to the branch point -1",
                 at(id, -0.4, -0.3),
                 Vertices<2>(turn(170) * at(id, -0.4, -0.3)),
                 Vertices<2>(turn(340) * at(id, -0.4, -0.3)),
                 {}});
    v.push_back(
        {"s-curve",
         "four triangles along an S (thesis fig. 6.2): polyuam blends the UAMs of the two "
         "consecutive triples",
         at(id, 0, 0),
         at(turn(-60), 2.0, 1.2),
         at(turn(0), 0.2, 2.6),
         {at(id, 0, 0), at(turn(-60), 2.0, 1.2), at(turn(0), 0.2, 2.6), at(turn(-80), 1.8, 4.2)}});
    return v;
  }();
  return c;
}

const std::vector<NamedConfiguration<3>>& named_configurations_3d() {
  static const std::vector<NamedConfiguration<3>> c = [] {
    std::vector<NamedConfiguration<3>> v;
    auto about_z = [](double degrees) {
      return Eigen::AngleAxisd(degrees * kPi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    };
    const Eigen::Matrix3d grow = Eigen::Vector3d(1.3, 1.0, 1.0).asDiagonal();
    v.push_back(
        {"screw-3d",
         "a tetrahedron turned by 150 degrees about z while rising by 2 and growing 1.3x "
         "along one axis; the intermediate pose tipped by 30 degrees about x",
         placed<3>(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, 0)),
         placed<3>(Eigen::Matrix3d(
                       about_z(75) *
                       Eigen::AngleAxisd(kPi / 6, Eigen::Vector3d::UnitX()).toRotationMatrix()),
                   Eigen::Vector3d(0.4, 0.6, 1.0)),
         placed<3>(Eigen::Matrix3d(about_z(150) * grow), Eigen::Vector3d(0.0, 0.3, 2.0)),
         {}});
    return v;
  }();
  return c;
}

template <int D>
std::vector<Vertices<D>> poses_for_method(const std::string& method,
                                          const NamedConfiguration<D>& c) {
  const MotionKind* k = find_motion_kind(method);
  if (!k) return {};
  if (k->max_poses == 2) return {c.p0, c.p1};
  if (k->max_poses == 3) return {c.p0, c.pm, c.p1};
  std::vector<Vertices<D>> seq =
      c.sequence.empty() ? std::vector<Vertices<D>>{c.p0, c.pm, c.p1} : c.sequence;
  if (static_cast<int>(seq.size()) < k->min_poses) return {};
  return seq;
}

template Vertices<2> placed<2>(const Lin<2>&, const Eigen::Vector2d&);
template Vertices<3> placed<3>(const Lin<3>&, const Eigen::Vector3d&);
template std::vector<Vertices<2>> poses_for_method<2>(const std::string&,
                                                      const NamedConfiguration<2>&);
template std::vector<Vertices<3>> poses_for_method<3>(const std::string&,
                                                      const NamedConfiguration<3>&);

}  // namespace uam
