// The frames of a sampled animation (include/uam/animate.hpp) as the writers draw them.
#pragma once

#include <Eigen/Core>
#include <uam/animate.hpp>

namespace uam::animate {

/// The points of the shape at frame k.
Eigen::MatrixXd frame_points(const SampledAnimation& a, std::size_t k);

/// Widens [*lo, *hi] (2D, world coordinates) to hold the shape at every frame and every pose.
void include_bounds(const SampledAnimation& a, Eigen::Vector2d* lo, Eigen::Vector2d* hi);

}  // namespace uam::animate
