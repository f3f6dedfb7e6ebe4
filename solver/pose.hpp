// Poses (triangles, tetrahedra) and their homogeneous frames.
#pragma once

#include <cmath>
#include <string_view>

#include "solver/result.hpp"
#include "solver/types.hpp"

namespace uam {

/// The frame of a pose, F = [[p1 - p0, ..., pD - p0, p0], [0, 1]] (MATH.md): it maps local
/// coordinates (vertex 0 at the origin, vertex k at e_k) to world coordinates.
/// Fails with kInvalidInput on non-finite coordinates and with kDegeneratePose when the
/// normalised volume |det E| / prod |e_i| is below thresholds::kDegeneratePose (collinear or
/// coplanar vertices, or coincident ones), judged independently of the pose's size.
template <int D>
Result<Hom<D>> world_from_local(const Vertices<D>& pose, std::string_view name);

/// The relative motion G = Fa^-1 Fb = [[Ea^-1 Eb, Ea^-1 (ob - oa)], [0, 1]] of two frames
/// (E: linear part, o: origin). Differencing the origins first keeps the digits of poses far
/// from the world origin.
template <int D>
Hom<D> relative_motion(const Hom<D>& from, const Hom<D>& to) {
  // Inverse of the edge matrix scaled to unit size: its determinant neither under- nor
  // overflows for poses of size 1e-150 or 1e150.
  const Lin<D> edges = from.template topLeftCorner<D, D>();
  const double size = edges.cwiseAbs().maxCoeff();
  const Lin<D> from_inv = (edges / size).inverse() / size;
  Hom<D> g = Hom<D>::Identity();
  g.template topLeftCorner<D, D>() = from_inv * to.template topLeftCorner<D, D>();
  g.template topRightCorner<D, 1>() =
      from_inv * (to.template topRightCorner<D, 1>() - from.template topRightCorner<D, 1>());
  return g;
}

/// cond_F(E) = |E|_F |E^-1|_F of the linear part E of a frame (infinite when singular).
template <int D>
double frame_condition(const Hom<D>& frame) {
  // At unit size (cond_F is scale-invariant): the determinant of a pose of size 1e-237 would
  // underflow to 0 and call it singular.
  const double size = frame.template topLeftCorner<D, D>().cwiseAbs().maxCoeff();
  if (!(size > 0.0) || !std::isfinite(size)) return HUGE_VAL;
  const Lin<D> e = frame.template topLeftCorner<D, D>() / size;
  const double det = e.determinant();
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return HUGE_VAL;
  const double c = e.norm() * e.inverse().norm();
  return std::isfinite(c) ? c : HUGE_VAL;
}

/// Vertices of the frame F: p0 = translation column, pk = p0 + k-th linear column.
template <int D>
Vertices<D> vertices_of(const Hom<D>& frame) {
  Vertices<D> v;
  v.col(0) = frame.template topRightCorner<D, 1>();
  for (int k = 1; k <= D; ++k) v.col(k) = v.col(0) + frame.template block<D, 1>(0, k - 1);
  return v;
}

/// Images of the vertex velocities (or accelerations) under a derivative F' of a frame:
/// p0' = translation column, pk' = p0' + k-th linear column (same map as vertices_of).
template <int D>
Vertices<D> vertex_derivatives_of(const Hom<D>& frame_derivative) {
  return vertices_of<D>(frame_derivative);
}

}  // namespace uam
