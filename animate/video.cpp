#include "animate/video.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "plotting/canvas.hpp"

namespace uam::animate {
namespace {

using Kind = shape::PathCommand::Kind;

// Margin around everything drawn, in pixels.
constexpr double kMarginPixels = 24.0;

struct View {
  int width = kVideoWidth, height = kVideoWidth;
  Axes axes{0, 0, 1, 1, 0, 1, 0, 1};
};

// One view for every frame: the bounds of every motion's shape at all frames and of the poses.
View view_of(const std::vector<SampledAnimation>& motions) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const SampledAnimation& a : motions) include_bounds(a, &lo, &hi);
  const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-300);
  View v;
  const double inner = kVideoWidth - 2 * kMarginPixels;
  v.height = 2 * static_cast<int>(std::ceil((inner * size.y() / size.x() + 2 * kMarginPixels) / 2));
  v.axes = Axes::equal(kMarginPixels, kMarginPixels, inner, v.height - 2 * kMarginPixels, lo.x(),
                       hi.x(), lo.y(), hi.y());
  return v;
}

void draw_pose(const Eigen::MatrixXd& p, const View& v, Canvas& canvas) {
  std::vector<Pt> corners;
  for (Eigen::Index c = 0; c < p.cols(); ++c) corners.push_back(v.axes(p(0, c), p(1, c)));
  corners.push_back(corners.front());
  canvas.polyline(corners, colours::kGrey, 1.0, true);
}

void draw_shape(const SampledAnimation& a, std::size_t k, const Colour& colour, const View& v,
                Canvas& canvas) {
  const shape::Shape at = shape::carried(a.shape, a.carriers[k]);
  const auto pt = [&](const Eigen::Vector2d& x) { return v.axes(x.x(), x.y()); };
  for (const shape::Path& path : at.paths) {
    std::vector<Canvas::PathStep> steps;
    Eigen::Vector2d current = Eigen::Vector2d::Zero();
    for (const shape::PathCommand& c : path) {
      switch (c.kind) {
        case Kind::kMove:
          steps.push_back({'M', {pt(c.points[0])}});
          break;
        case Kind::kLine:
          steps.push_back({'L', {pt(c.points[0])}});
          break;
        case Kind::kQuadratic: {  // the same curve as a cubic: controls 2/3 of the way
          const Eigen::Vector2d c1 = current + 2.0 / 3.0 * (c.points[0] - current);
          const Eigen::Vector2d c2 = c.points[1] + 2.0 / 3.0 * (c.points[0] - c.points[1]);
          steps.push_back({'C', {pt(c1), pt(c2), pt(c.points[1])}});
          break;
        }
        case Kind::kCubic:
          steps.push_back({'C', {pt(c.points[0]), pt(c.points[1]), pt(c.points[2])}});
          break;
        case Kind::kClose:
          steps.push_back({'Z', {}});
          break;
      }
      if (c.point_count() > 0) current = c.points[c.point_count() - 1];
    }
    canvas.path(steps, colour, {colour.r, colour.g, colour.b, 0.35}, 2.0);
  }
}

// Frame k: the poses of every motion (each drawn once), then each motion's shape in its colour.
void draw_frame(const std::vector<SampledAnimation>& motions, std::size_t k, const View& v,
                Canvas& canvas) {
  std::vector<const Eigen::MatrixXd*> drawn;
  for (const SampledAnimation& a : motions)
    for (const auto& p : a.poses) {
      const bool seen = std::any_of(drawn.begin(), drawn.end(), [&](const Eigen::MatrixXd* q) {
        return q->rows() == p.rows() && q->cols() == p.cols() && *q == p;
      });
      if (seen) continue;
      drawn.push_back(&p);
      draw_pose(p, v, canvas);
    }
  for (std::size_t m = 0; m < motions.size(); ++m)
    draw_shape(motions[m], k, colours::series(static_cast<int>(m)), v, canvas);
}

// Whether the motions can be drawn together: 2D, of the same number of frames.
bool drawable(const std::vector<SampledAnimation>& motions, const char* what, std::string* error) {
  if (motions.empty()) {
    *error = "no motion to animate";
    return false;
  }
  for (const SampledAnimation& a : motions) {
    if (a.dimension != 2) {
      *error = std::string(what) + " draws a 2D shape; a 3D one goes to .glb";
      return false;
    }
    if (a.carriers.size() != motions.front().carriers.size()) {
      *error = "the motions of one animation need the same frames";
      return false;
    }
  }
  return true;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool write_frame_png(const std::vector<SampledAnimation>& motions, std::size_t frame,
                     const std::string& file, std::string* error) {
  if (!drawable(motions, "a PNG frame", error)) return false;
  if (frame >= motions.front().carriers.size()) {
    *error = "frame " + std::to_string(frame) + " is past the last of " +
             std::to_string(motions.front().carriers.size());
    return false;
  }
  const View v = view_of(motions);
  Canvas canvas(v.width, v.height);
  draw_frame(motions, frame, v, canvas);
  return canvas.save_png(file, error);
}

bool write_video(const std::vector<SampledAnimation>& motions, const std::string& file,
                 std::ostream* progress, std::string* error) {
  if (!drawable(motions, "a video", error)) return false;
  const SampledAnimation& a = motions.front();
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    *error = "ffmpeg is not installed (Debian's ffmpeg; scripts/install-deps.sh installs it)";
    return false;
  }
  const std::filesystem::path target(file);
  const std::string extension = target.extension().string();
  // Under a temporary name with the same extension (ffmpeg picks the format by it).
  const std::filesystem::path partial =
      target.parent_path() / ("." + target.stem().string() + ".partial" + extension);
  const View v = view_of(motions);
  char size[64], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", v.width, v.height);
  std::snprintf(rate, sizeof rate, "%.17g", a.fps);
  // GIF: one palette for the whole animation (palettegen over every frame), no dithering, so
  // that still areas stay still. MP4: H.264 at near-visually-lossless quality, playable anywhere.
  const std::string encoding =
      extension == ".gif"
          ? "-vf 'split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=none' "
            "-loop 0"
          : "-c:v libx264 -preset veryfast -crf 18 -pix_fmt yuv420p -movflags +faststart";
  const std::string command = std::string("ffmpeg -hide_banner -loglevel error -y -f rawvideo ") +
                              "-pix_fmt bgra -s " + size + " -r " + rate + " -i - " + encoding +
                              " " + quoted(partial.string());
  FILE* pipe = ::popen(command.c_str(), "w");
  if (!pipe) {
    *error = "cannot start ffmpeg";
    return false;
  }
  bool written = true;
  const std::size_t n = a.carriers.size();
  for (std::size_t k = 0; k < n && written; ++k) {
    Canvas canvas(v.width, v.height);
    draw_frame(motions, k, v, canvas);
    int w = 0, h = 0;
    const std::vector<unsigned char> pixels = canvas.pixels(&w, &h);
    written = std::fwrite(pixels.data(), 1, pixels.size(), pipe) == pixels.size();
    if (progress && (k + 1) % std::max<std::size_t>(1, n / 10) == 0)
      *progress << "uam animate: frame " << k + 1 << " of " << n << std::endl;
  }
  const int status = ::pclose(pipe);
  std::error_code ec;
  if (!written || status != 0) {
    std::filesystem::remove(partial, ec);
    *error = "ffmpeg failed to encode " + file + " (status " + std::to_string(status) + ")";
    return false;
  }
  std::filesystem::rename(partial, target, ec);
  if (ec) {
    *error = "cannot write " + file + ": " + ec.message();
    return false;
  }
  return true;
}

}  // namespace uam::animate
