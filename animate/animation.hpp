// A shape carried by a motion, sampled for export (docs/animate.md): the frames' times and the
// affine maps F(t) F(t0)^-1 that carry the first pose's points to them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <uam/engine.hpp>
#include <uam/shape.hpp>
#include <vector>

namespace uam::animate {

/// Frames of an animation: at least this many (a first and a last).
inline constexpr int kMinFrames = 2;
/// And at most this many: ten minutes at 60 frames a second.
inline constexpr int kMaxFrames = 36'000;

struct SampledAnimation {
  std::string method;
  int dimension = 2;
  shape::Shape shape;                     // at the first pose, world coordinates
  std::vector<Eigen::MatrixXd> poses;     // the motion's poses (vertices), for display
  std::vector<double> times;              // the motion's time at each frame, first to last key time
  std::vector<Eigen::MatrixXd> carriers;  // F(t) F(t0)^-1 at each frame, (D+1) x (D+1)
  double fps = 30.0;                      // frame k is shown at k / fps seconds
};

/// `frames` frames at uniform times from the motion's first key time to its last (0 to 1 where
/// it has none). invalid-input where the shape's dimension is not the motion's, or the motion
/// is not finite at a frame (bisam's inner SAM; the failure says at which t).
Result<SampledAnimation> sample_animation(const SolvedMotion& motion, const shape::Shape& shape,
                                          int frames, double fps);

/// The points of the shape at frame k.
Eigen::MatrixXd frame_points(const SampledAnimation& a, std::size_t k);

/// Widens [*lo, *hi] (2D, world coordinates) to hold the shape at every frame and every pose.
void include_bounds(const SampledAnimation& a, Eigen::Vector2d* lo, Eigen::Vector2d* hi);

}  // namespace uam::animate
