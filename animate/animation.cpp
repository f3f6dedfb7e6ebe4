#include "animate/animation.hpp"

#include <cmath>

namespace uam::animate {

Result<SampledAnimation> sample_animation(const SolvedMotion& motion, const shape::Shape& shape,
                                          int frames, double fps,
                                          std::optional<std::array<double, 2>> range) {
  if (frames < kMinFrames || frames > kMaxFrames)
    return Failure{Reason::kInvalidInput, "frames must be " + std::to_string(kMinFrames) + " to " +
                                              std::to_string(kMaxFrames) + ", not " +
                                              std::to_string(frames)};
  if (!(fps > 0.0) || !std::isfinite(fps))
    return Failure{Reason::kInvalidInput, "fps must be a positive number"};
  if (shape.dimension != motion.dimension())
    return Failure{Reason::kInvalidInput, "the shape is " + std::to_string(shape.dimension) +
                                              "D and the poses " +
                                              std::to_string(motion.dimension()) + "D"};
  SampledAnimation a;
  a.method = motion.method();
  a.dimension = motion.dimension();
  a.shape = shape;
  a.poses = motion.problem().poses;
  a.fps = fps;
  const std::vector<double>& keys = motion.problem().key_times;
  if (!range) range = {keys.empty() ? 0.0 : keys.front(), keys.empty() ? 1.0 : keys.back()};
  const auto [first, last] = *range;
  if (!std::isfinite(first) || !std::isfinite(last) || !(first < last))
    return Failure{Reason::kInvalidInput, "the time range must be finite and increasing, not " +
                                              std::to_string(first) + " to " +
                                              std::to_string(last)};
  for (int k = 0; k < frames; ++k) {
    const double t = first + (last - first) * k / (frames - 1);
    Eigen::MatrixXd c = shape::carrier(motion, t);
    if (!c.allFinite()) {
      const Failure why = motion.undefined_at(t);
      return Failure{why.reason, "the motion is not defined at t = " + std::to_string(t) +
                                     " (frame " + std::to_string(k) + "): " + why.message};
    }
    a.times.push_back(t);
    a.carriers.push_back(std::move(c));
  }
  return a;
}

Eigen::MatrixXd frame_points(const SampledAnimation& a, std::size_t k) {
  const Eigen::Index d = a.dimension;
  const Eigen::MatrixXd& c = a.carriers[k];
  Eigen::MatrixXd p = c.topLeftCorner(d, d) * shape::shape_points(a.shape);
  p.colwise() += Eigen::VectorXd(c.topRightCorner(d, 1));
  return p;
}

void include_bounds(const SampledAnimation& a, Eigen::Vector2d* lo, Eigen::Vector2d* hi) {
  const auto include = [&](const Eigen::MatrixXd& points) {
    if (points.cols() == 0) return;
    *lo = lo->cwiseMin(Eigen::Vector2d(points.topRows(2).rowwise().minCoeff()));
    *hi = hi->cwiseMax(Eigen::Vector2d(points.topRows(2).rowwise().maxCoeff()));
  };
  for (std::size_t k = 0; k < a.carriers.size(); ++k) include(frame_points(a, k));
  for (const auto& p : a.poses) include(p);
}

}  // namespace uam::animate
