// A 2D animation as a video (.gif, .mp4) or one frame of it (.png), drawn with the project's
// cairo canvas (plotting/canvas.hpp) and encoded by Debian's ffmpeg, fed the raw frames on a
// pipe (docs/animate.md, "Video").
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "animate/animation.hpp"

namespace uam::animate {

/// Width of the drawn frames in pixels; the height follows the content (both even, as H.264's
/// 4:2:0 sampling needs).
inline constexpr int kVideoWidth = 640;

/// Writes every frame of `motions` (2D, of one shape over the same frames; each motion's shape
/// in its own colour, over the poses) to `file`, .gif or .mp4 by its extension, reporting
/// progress on `progress` (nullptr: silent); false with the reason in *error (no ffmpeg, a 3D
/// shape, an encoder failure). Nothing is left at `file` on failure.
bool write_video(const std::vector<SampledAnimation>& motions, const std::string& file,
                 std::ostream* progress, std::string* error);

/// Writes frame `frame` of `motions` as the PNG that write_video encodes for it.
bool write_frame_png(const std::vector<SampledAnimation>& motions, std::size_t frame,
                     const std::string& file, std::string* error);

}  // namespace uam::animate
