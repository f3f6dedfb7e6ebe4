// Animations of shapes carried by motions (docs/animate.md; the library uam_animate, built from
// animate/): a shape given at the first pose, sampled at uniform times along one or more
// motions, written as the format a file's extension names. `uam animate`, the viewer's
// downloads and `uam experiments` all write through write_animation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <iosfwd>
#include <optional>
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
  std::vector<double> times;              // the motion's time at each frame
  std::vector<Eigen::MatrixXd> carriers;  // F(t) F(t0)^-1 at each frame, (D+1) x (D+1)
  double fps = 30.0;                      // frame k is shown at k / fps seconds
};

/// `frames` frames at uniform times over `range` (by default the motion's first key time to its
/// last, 0 to 1 where it has none). invalid-input where the shape's dimension is not the
/// motion's, the range is not finite or is empty, or the motion is not finite at a frame
/// (bisam's inner SAM; the failure says at which t).
Result<SampledAnimation> sample_animation(const SolvedMotion& motion, const shape::Shape& shape,
                                          int frames, double fps,
                                          std::optional<std::array<double, 2>> range = {});

/// What a file's extension names: .svg (plays in a browser; 2D), .glb (glTF 2.0; 2D and 3D),
/// .gif and .mp4 (video; 2D), .png (one frame; 2D).
enum class Format : std::uint8_t { kSvg, kGlb, kGif, kMp4, kPng };
/// The format of `file` by its extension (any case), or nothing.
std::optional<Format> format_of(const std::string& file);
/// Whether `format` draws 3D shapes (only .glb does).
bool draws_3d(Format format);

struct WriteOptions {
  std::ostream* progress = nullptr;  // video: a line every tenth of the frames
  std::size_t png_frame = 0;         // .png: the frame drawn
};

/// Writes `motions` (one or more animations of the same shape over the same number of frames)
/// to `file` in the format its extension names. Several motions go side by side in labelled
/// panels (SVG), together in each frame in their own colours (video, PNG), or as one node pair
/// per motion playing in one glTF animation. false with the reason in *error; nothing is left
/// at `file` on failure.
bool write_animation(const std::vector<SampledAnimation>& motions, const std::string& file,
                     const WriteOptions& options, std::string* error);

}  // namespace uam::animate
