#include "animate/affine_trs.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <limits>

namespace uam::animate {
namespace {

// Weight of a negative scale entry in the choice of order: far above any change of the
// rotations' trace (at most 12), so a negative entry is taken only where det L < 0 needs one.
constexpr double kNegativeScalePenalty = 100.0;
// Singular values this close (relative) make L a rotation times a scale, whose singular
// vectors are free: any U will do, with V = L^T U / sigma. Rounding of the SVD itself.
constexpr double kSimilarityTolerance = 1e-12;

struct Choice {
  Eigen::Matrix3d u, v;
  Eigen::Vector3d scale;
};

// The decomposition of `linear` nearest to the previous frame's (u, v).
Choice choose(const Eigen::Matrix3d& linear, const Choice& previous) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd;
  svd.compute(linear, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  const Eigen::Vector3d sigma = svd.singularValues();
  if (sigma(0) - sigma(2) <= kSimilarityTolerance * sigma(0) && linear.determinant() > 0)
    return {previous.u, linear.transpose() * previous.u / sigma(0),
            Eigen::Vector3d::Constant(sigma(0))};
  // L = (U P D1)(D1 P^T S P D2)(V P D2)^T for a permutation P and signs D1, D2: every choice
  // with both rotations proper is the same map.
  double best = -std::numeric_limits<double>::infinity();
  Choice chosen{u, v, sigma};
  std::array<int, 3> order = {0, 1, 2};
  do {
    for (int s1 = 0; s1 < 8; ++s1)
      for (int s2 = 0; s2 < 8; ++s2) {
        Choice c;
        for (int k = 0; k < 3; ++k) {
          const double a = (s1 >> k) & 1 ? -1.0 : 1.0, b = (s2 >> k) & 1 ? -1.0 : 1.0;
          c.u.col(k) = a * u.col(order[k]);
          c.v.col(k) = b * v.col(order[k]);
          c.scale(k) = a * b * sigma(order[k]);
        }
        if (c.u.determinant() < 0 || c.v.determinant() < 0) continue;
        const double score =
            (previous.u.transpose() * c.u).trace() + (previous.v.transpose() * c.v).trace() -
            kNegativeScalePenalty * static_cast<double>((c.scale.array() < 0).count());
        if (score > best) {
          best = score;
          chosen = c;
        }
      }
  } while (std::next_permutation(order.begin(), order.end()));
  return chosen;
}

bool is_similarity(const Eigen::Matrix3d& linear) {
  const Eigen::Vector3d sigma = Eigen::JacobiSVD<Eigen::Matrix3d>(linear).singularValues();
  return sigma(0) - sigma(2) <= kSimilarityTolerance * sigma(0) && linear.determinant() > 0;
}

}  // namespace

Eigen::Matrix4d nested_matrix(const NestedTrs& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = n.outer_rotation.toRotationMatrix() * n.scale.asDiagonal() *
                            n.inner_rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = n.translation;
  return m;
}

std::vector<NestedTrs> nested_trs_sequence(const std::vector<Eigen::Matrix4d>& maps) {
  const std::size_t n = maps.size();
  std::vector<Choice> choices(n);
  // From the first map whose singular vectors are determined, forward; then back to the start,
  // so that leading similarities (the identity at t0) take that map's vectors rather than
  // the identity's, which the next frame's would swing away from.
  std::size_t first = 0;
  while (first < n && is_similarity(maps[first].topLeftCorner<3, 3>())) ++first;
  const Choice identity{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(),
                        Eigen::Vector3d::Ones()};
  for (std::size_t k = first; k < n; ++k)
    choices[k] = choose(maps[k].topLeftCorner<3, 3>(), k == first ? identity : choices[k - 1]);
  for (std::size_t k = std::min(first, n); k-- > 0;)
    choices[k] = choose(maps[k].topLeftCorner<3, 3>(), k + 1 < n ? choices[k + 1] : identity);

  std::vector<NestedTrs> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    NestedTrs& t = out[k];
    t.translation = maps[k].topRightCorner<3, 1>();
    t.outer_rotation = Eigen::Quaterniond(choices[k].u).normalized();
    t.inner_rotation = Eigen::Quaterniond(Eigen::Matrix3d(choices[k].v.transpose())).normalized();
    t.scale = choices[k].scale;
    // q and -q are one rotation: the one on the previous side, so that slerp takes the short way.
    if (k > 0 && t.outer_rotation.dot(out[k - 1].outer_rotation) < 0)
      t.outer_rotation.coeffs() *= -1.0;
    if (k > 0 && t.inner_rotation.dot(out[k - 1].inner_rotation) < 0)
      t.inner_rotation.coeffs() *= -1.0;
  }
  return out;
}

}  // namespace uam::animate
