// write_animation (include/uam/animate.hpp): the format by the file's extension, then its
// writer.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <uam/animate.hpp>

#include "animate/gltf_animation.hpp"
#include "animate/svg_animation.hpp"
#include "animate/video.hpp"

namespace uam::animate {

std::optional<Format> format_of(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".svg") return Format::kSvg;
  if (extension == ".glb") return Format::kGlb;
  if (extension == ".gif") return Format::kGif;
  if (extension == ".mp4") return Format::kMp4;
  if (extension == ".png") return Format::kPng;
  return std::nullopt;
}

bool draws_3d(Format format) { return format == Format::kGlb; }

bool write_animation(const std::vector<SampledAnimation>& motions, const std::string& file,
                     const WriteOptions& options, std::string* error) {
  const std::optional<Format> format = format_of(file);
  if (!format) {
    *error = file + ": the extension names the format, one of .svg, .gif, .mp4, .png (2D) and .glb";
    return false;
  }
  if (motions.empty()) {
    *error = "no motion to animate";
    return false;
  }
  if (!draws_3d(*format) &&
      std::any_of(motions.begin(), motions.end(), [](const auto& a) { return a.dimension != 2; })) {
    *error = std::filesystem::path(file).extension().string() +
             " draws a 2D shape; a 3D one goes to .glb";
    return false;
  }
  switch (*format) {
    case Format::kSvg: {
      if (motions.size() == 1) return write_svg_animation(motions.front(), file, error);
      std::vector<std::string> labels;
      for (const SampledAnimation& a : motions) labels.push_back(a.method);
      return write_svg_animations(motions, labels, file, error);
    }
    case Format::kGlb:
      return write_gltf_animation(motions, file, error);
    case Format::kPng:
      return write_frame_png(motions, options.png_frame, file, error);
    case Format::kGif:
    case Format::kMp4:
      return write_video(motions, file, options.progress, error);
  }
  return false;
}

}  // namespace uam::animate
