// Poses (triangles, tetrahedra) and their homogeneous frames.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <uam/uam.hpp>
#include <utility>
#include <vector>

#include "solver/types.hpp"

namespace uam {

/// The frame of a pose, F = [[p1 - p0, ..., pD - p0, p0], [0, 1]] (docs/math.md): it maps local
/// coordinates (vertex 0 at the origin, vertex k at e_k) to world coordinates.
/// Fails with kInvalidInput on non-finite coordinates and with kDegeneratePose when the
/// normalised volume |det E| / prod |e_i| is below thresholds::kDegeneratePose (collinear or
/// coplanar vertices, or coincident ones), judged independently of the pose's size.
template <int D>
Result<Hom<D>> world_from_local(const Vertices<D>& pose, std::string_view name);

/// The power of two p = 2^-floor(log2 x) (x p in [1, 2)) for a positive normal x, so that
/// scaling by p is exact and costs a product; 0 when x is 0, subnormal, Inf or NaN (where
/// callers divide by x instead: 2^1074 is not a double).
inline double power_of_two_scale(double x) {
  // From the exponent bits: x's biased exponent b (x in [2^(b - 1023), 2^(b - 1022))) gives p's,
  // 2046 - b; b = 0 (0, subnormal), b >= 2046 (p = 2^-1023 is subnormal) and 2047 (Inf, NaN)
  // have no such p. (Negative x never reaches here: callers pass sizes.)
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const std::uint64_t biased = (bits >> 52) & 0x7ff;
  if (biased == 0 || biased >= 2046 || x < 0.0) return 0.0;
  return std::bit_cast<double>((2046 - biased) << 52);
}

/// The sign of det E (+1, -1, or 0 when singular) of a frame's linear part, from its columns
/// scaled to unit size: det E itself underflows to 0 for a triangle of size 1e-170 (its
/// determinant 1e-340) and overflows for one of size 1e170, losing the orientation.
template <int D>
int orientation_of(const Hom<D>& frame) {
  Lin<D> edges = frame.template topLeftCorner<D, D>();
  for (int k = 0; k < D; ++k) {
    const double largest = edges.col(k).cwiseAbs().maxCoeff();
    if (!(largest > 0.0) || !std::isfinite(largest)) return 0;
    if (const double p = power_of_two_scale(largest); p > 0.0)
      edges.col(k) *= p;
    else
      edges.col(k) /= largest;
  }
  const double det = edges.determinant();
  return det > 0.0 ? 1 : det < 0.0 ? -1 : 0;
}

/// What relative motions from a frame Fa need of it: Ea^-1 and the origin oa.
template <int D>
struct FrameInverse {
  Lin<D> inverse_edges;
  Eigen::Matrix<double, D, 1> origin;
};

template <int D>
FrameInverse<D> inverse_of(const Hom<D>& frame) {
  // Inverse of the edge matrix scaled to unit size: its determinant neither under- nor
  // overflows for poses of size 1e-150 or 1e150.
  const Lin<D> edges = frame.template topLeftCorner<D, D>();
  const double size = edges.cwiseAbs().maxCoeff();
  if (const double p = power_of_two_scale(size); p > 0.0)
    return {(edges * p).inverse() * p, frame.template topRightCorner<D, 1>()};
  return {(edges / size).inverse() / size, frame.template topRightCorner<D, 1>()};
}

/// The relative motion G = Fa^-1 Fb = [[Ea^-1 Eb, Ea^-1 (ob - oa)], [0, 1]] of two frames
/// (E: linear part, o: origin). Differencing the origins first keeps the digits of poses far
/// from the world origin.
template <int D>
Hom<D> relative_motion(const FrameInverse<D>& from, const Hom<D>& to) {
  Hom<D> g = Hom<D>::Identity();
  g.template topLeftCorner<D, D>() = from.inverse_edges * to.template topLeftCorner<D, D>();
  g.template topRightCorner<D, 1>() =
      from.inverse_edges * (to.template topRightCorner<D, 1>() - from.origin);
  return g;
}
template <int D>
Hom<D> relative_motion(const Hom<D>& from, const Hom<D>& to) {
  return relative_motion<D>(inverse_of<D>(from), to);
}

/// cond_F(E) = |E|_F |E^-1|_F of the linear part E of a frame (infinite when singular), from
/// its inverse_of().
template <int D>
double frame_condition(const Hom<D>& frame, const FrameInverse<D>& inverse) {
  // At unit size (cond_F is scale-invariant): |E|_F of a pose of size 1e200 would overflow.
  const double size = frame.template topLeftCorner<D, D>().cwiseAbs().maxCoeff();
  if (!(size > 0.0) || !std::isfinite(size)) return HUGE_VAL;
  const double p = power_of_two_scale(size);
  const double c = p > 0.0 ? (frame.template topLeftCorner<D, D>() * p).norm() *
                                 (inverse.inverse_edges * (1.0 / p)).norm()
                           : (frame.template topLeftCorner<D, D>() / size).norm() *
                                 (inverse.inverse_edges * size).norm();
  return std::isfinite(c) ? c : HUGE_VAL;  // a singular E has a non-finite inverse
}
template <int D>
double frame_condition(const Hom<D>& frame) {
  return frame_condition<D>(frame, inverse_of<D>(frame));
}

/// The scale of a configuration (golden/README.md): the larger of the bounding-box diagonal of
/// all its vertices and their largest absolute coordinate (the size at which coordinates are
/// rounded). Residuals at the poses are measured relative to it.
template <int D>
double configuration_scale(const std::vector<Vertices<D>>& poses) {
  Eigen::Matrix<double, D, 1> lo = poses.at(0).rowwise().minCoeff();
  Eigen::Matrix<double, D, 1> hi = poses.at(0).rowwise().maxCoeff();
  double m = 0.0;
  for (const auto& p : poses) {
    lo = lo.cwiseMin(p.rowwise().minCoeff());
    hi = hi.cwiseMax(p.rowwise().maxCoeff());
    m = std::max(m, p.cwiseAbs().maxCoeff());
  }
  // The diagonal at unit size, so that it neither overflows nor underflows.
  const double extent = (hi - lo).cwiseAbs().maxCoeff();
  const double diagonal = extent > 0.0 ? extent * ((hi - lo) / extent).norm() : 0.0;
  return std::max(diagonal, m);
}

/// The frame X = [[s Q, o0], [0, 1]] of the first pose's vertex o0 and the orthonormal Q of
/// E0 = Q R (Householder QR; s a power of two near |E0|), and R0 = X^-1 F0 = [[R / s, 0], [0, 1]],
/// so that F0 = X R0. Relative motions in X are the world motion W = F1 F0^-1 seen from a
/// rigid, unit-size frame: a map that is structured in world coordinates (a shear along any
/// direction) stays as well conditioned as in the world, while in the first pose's own frame
/// it is conjugated by E0 (docs/math.md, "Solving in the rigid frame").
template <int D>
std::pair<Hom<D>, Hom<D>> rigid_frame(const Hom<D>& f0) {
  const Lin<D> e0 = f0.template topLeftCorner<D, D>();
  const double size = e0.cwiseAbs().maxCoeff();
  const double p = power_of_two_scale(size);
  const double s = p > 0.0 ? 1.0 / p : size;
  const Eigen::HouseholderQR<Lin<D>> qr(e0);
  const Lin<D> q = qr.householderQ();
  Hom<D> x = Hom<D>::Identity(), r0 = Hom<D>::Identity();
  x.template topLeftCorner<D, D>() = s * q;
  x.template topRightCorner<D, 1>() = f0.template topRightCorner<D, 1>();
  r0.template topLeftCorner<D, D>() = qr.matrixQR().template triangularView<Eigen::Upper>();
  r0.template topLeftCorner<D, D>() /= s;
  return {x, r0};
}

/// F R0^-1 for a frame F: its edges E (R0's linear block)^-1, by a triangular solve.
template <int D>
Hom<D> right_divided(const Hom<D>& f, const Hom<D>& r0) {
  Hom<D> out = f;
  const Lin<D> r = r0.template topLeftCorner<D, D>();
  out.template topLeftCorner<D, D>() =
      r.transpose()
          .template triangularView<Eigen::Lower>()
          .solve(Lin<D>(f.template topLeftCorner<D, D>().transpose()))
          .transpose();
  return out;
}

/// The rotation of the plane by `radians`, counterclockwise.
inline Lin<2> plane_rotation(double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  Lin<2> r;
  r << c, -s, s, c;
  return r;
}

/// Vertices of the frame F: p0 = translation column, pk = p0 + k-th linear column.
template <int D>
Vertices<D> vertices_of(const Hom<D>& frame) {
  Vertices<D> v;
  v.col(0) = frame.template topRightCorner<D, 1>();
  for (int k = 1; k <= D; ++k) v.col(k) = v.col(0) + frame.template block<D, 1>(0, k - 1);
  return v;
}

}  // namespace uam
