#include "animate/svg_animation.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/output.hpp"

namespace uam::animate {
namespace {

// Significant digits of the numbers written: the carriers and points to 1e-12 of their size,
// far below a pixel at any zoom a browser allows.
constexpr int kDigits = 12;
// Width of the drawing in CSS pixels; its height follows the content's aspect.
constexpr double kWidthPixels = 640.0;
// Margin around everything drawn, as a fraction of its larger extent.
constexpr double kMargin = 0.06;

std::string num(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", kDigits, x == 0.0 ? 0.0 : x);  // no "-0"
  return text;
}

std::string path_data(const shape::Path& path) {
  using Kind = shape::PathCommand::Kind;
  std::string d;
  for (const shape::PathCommand& c : path) {
    if (!d.empty()) d += ' ';
    switch (c.kind) {
      case Kind::kMove:
        d += 'M';
        break;
      case Kind::kLine:
        d += 'L';
        break;
      case Kind::kQuadratic:
        d += 'Q';
        break;
      case Kind::kCubic:
        d += 'C';
        break;
      case Kind::kClose:
        d += 'Z';
        break;
    }
    for (int k = 0; k < c.point_count(); ++k)
      d += ' ' + num(c.points[k].x()) + ' ' + num(c.points[k].y());
  }
  return d;
}

}  // namespace

std::string svg_animation_text(const std::vector<SampledAnimation>& panels,
                               const std::vector<std::string>& labels) {
  // Bounds of every frame of every shape and of every pose, in world coordinates.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const SampledAnimation& a : panels) include_bounds(a, &lo, &hi);
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  lo.array() -= kMargin * extent;
  hi.array() += kMargin * extent;
  const Eigen::Vector2d size = hi - lo;
  const bool labelled = !labels.empty();
  const double label_height = labelled ? 0.1 * size.y() : 0.0;  // world units above each panel
  const double count = static_cast<double>(panels.size());
  const double total_width = size.x() * count;
  const double total_height = size.y() + label_height;
  const double width_pixels = kWidthPixels * (labelled ? std::min(count, 3.0) / 1.5 : 1.0);
  const double height_pixels = width_pixels * total_height / total_width;

  std::ostringstream svg;
  // The world's y points up: each panel is flipped into SVG's, whose y points down, so a
  // panel's view spans -hi.y .. -lo.y, with the labels above it.
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width_pixels) << "\" height=\""
      << num(height_pixels) << "\" viewBox=\"" << num(lo.x()) << ' ' << num(-hi.y() - label_height)
      << ' ' << num(total_width) << ' ' << num(total_height)
      << "\">\n<title>uam: a shape carried by ";
  for (std::size_t i = 0; i < panels.size(); ++i) svg << (i ? ", " : "") << panels[i].method;
  svg << ", t = " << num(panels.front().times.front()) << " to " << num(panels.front().times.back())
      << " in " << panels.front().carriers.size() << " frames</title>\n<style>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const SampledAnimation& a = panels[i];
    const std::size_t n = a.carriers.size();
    const std::string name = "uam-motion-" + std::to_string(i);
    svg << "@keyframes " << name << " {\n";
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::MatrixXd& c = a.carriers[k];
      char percent[32];
      std::snprintf(percent, sizeof percent, "%.6f%%",
                    100.0 * static_cast<double>(k) / static_cast<double>(n - 1));
      svg << "  " << percent << " { transform: matrix(" << num(c(0, 0)) << ", " << num(c(1, 0))
          << ", " << num(c(0, 1)) << ", " << num(c(1, 1)) << ", " << num(c(0, 2)) << ", "
          << num(c(1, 2)) << "); }\n";
    }
    svg << "}\n.uam-carried-" << i << " { animation: " << name << ' '
        << num(static_cast<double>(n - 1) / a.fps)
        << "s linear infinite; transform-box: view-box; transform-origin: 0 0; }\n";
  }
  svg << "</style>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const SampledAnimation& a = panels[i];
    const double shift = size.x() * static_cast<double>(i);
    if (labelled)
      svg << "<text x=\"" << num(lo.x() + shift + size.x() / 2) << "\" y=\""
          << num(-hi.y() - 0.35 * label_height) << "\" font-family=\"sans-serif\" font-size=\""
          << num(0.6 * label_height) << "\" text-anchor=\"middle\">" << labels[i] << "</text>\n";
    svg << "<g transform=\"translate(" << num(shift) << " 0) scale(1,-1)\">\n"
        << "<g class=\"uam-poses\" fill=\"none\" stroke=\"#8c8c8c\" stroke-width=\"1\" "
           "stroke-dasharray=\"4 3\">\n";
    for (const auto& p : a.poses) {
      svg << "  <polygon vector-effect=\"non-scaling-stroke\" points=\"";
      for (Eigen::Index c = 0; c < p.cols(); ++c)
        svg << (c ? " " : "") << num(p(0, c)) << ',' << num(p(1, c));
      svg << "\"/>\n";
    }
    svg << "</g>\n"
        << "<g class=\"uam-carried uam-carried-" << i
        << "\" fill=\"#1f77b4\" fill-opacity=\"0.35\" "
           "fill-rule=\"evenodd\" stroke=\"#1f77b4\" stroke-width=\"2\">\n";
    for (const shape::Path& path : a.shape.paths)
      svg << "  <path vector-effect=\"non-scaling-stroke\" d=\"" << path_data(path) << "\"/>\n";
    svg << "</g>\n</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

bool write_svg_animations(const std::vector<SampledAnimation>& panels,
                          const std::vector<std::string>& labels, const std::string& file,
                          std::string* error) {
  for (const SampledAnimation& a : panels)
    if (a.dimension != 2) {
      *error = "an SVG animation carries a 2D shape; a 3D one goes to .glb";
      return false;
    }
  return write_file_atomically(file, svg_animation_text(panels, labels), error);
}

bool write_svg_animation(const SampledAnimation& a, const std::string& file, std::string* error) {
  return write_svg_animations({a}, {}, file, error);
}

}  // namespace uam::animate
