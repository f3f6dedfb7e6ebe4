// Drawing motions on a canvas: vertex trails, snapshot poses, key poses, and velocity or
// acceleration vectors at the vertices (thesis figs. 4.3 and 4.4). 3D poses are drawn in a
// fixed oblique orthographic view.
#pragma once

#include <string>
#include <vector>

#include "comparison/any_motion.hpp"
#include "plotting/canvas.hpp"

namespace uam {

/// The view of a point: (x, y) in 2D; in 3D a turn of 35 degrees about z, then a tilt of 25
/// degrees about x, keeping the new x and y.
template <int D>
Pt view_of(const Eigen::Matrix<double, D, 1>& p);

struct DrawStyle {
  int snapshots = 5;           // poses drawn at equal times (0 and 1 included)
  int trail_samples = 400;     // points per vertex trail
  bool velocities = false;     // arrows F'(t) at the snapshot vertices
  bool accelerations = false;  // arrows F''(t) at the snapshot vertices
  double vector_scale = 0.15;  // arrow length per unit of speed (acceleration) in data units
  bool dashed = false;
};

/// The box (xmin, xmax, ymin, ymax) of the view of every motion's vertices, with a margin.
template <int D>
std::array<double, 4> view_bounds(const std::vector<const AnyMotion<D>*>& motions,
                                  const std::vector<Vertices<D>>& extra = {});

/// Trails, snapshots and (optionally) vectors of one motion in `colour`.
template <int D>
void draw_motion(Canvas& c, const Axes& ax, const AnyMotion<D>& m, Colour colour,
                 const DrawStyle& style);

/// A pose drawn bold (the given key poses), with its label next to vertex 0.
template <int D>
void draw_pose(Canvas& c, const Axes& ax, const Vertices<D>& p, Colour colour,
               const std::string& label, double line_width = 2.0);

}  // namespace uam
