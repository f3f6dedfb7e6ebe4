#include "plotting/canvas.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <numbers>
#include <sstream>
#include <string_view>

#include "io/output.hpp"

namespace uam {

Colour colours::series(int i) {
  static const Colour kSeries[] = {kBlue,
                                   kRed,
                                   kGreen,
                                   kOrange,
                                   kPurple,
                                   kBrown,
                                   {0.09, 0.75, 0.81},
                                   {0.89, 0.47, 0.76},
                                   {0.74, 0.74, 0.13},
                                   kGrey};
  return kSeries[static_cast<unsigned>(i) % (sizeof(kSeries) / sizeof(kSeries[0]))];
}

namespace {

void set(cairo_t* cr, Colour c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Canvas::Canvas(double width, double height) : width_(width), height_(height) {
  const cairo_rectangle_t extents{0, 0, width, height};
  recording_ = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &extents);
  cr_ = cairo_create(recording_);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
  fill_rect(0, 0, width, height, {1, 1, 1});
}

Canvas::~Canvas() {
  cairo_destroy(cr_);
  cairo_surface_destroy(recording_);
}

void Canvas::fill_rect(double x, double y, double w, double h, Colour c) {
  set(cr_, c);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_fill(cr_);
}

void Canvas::stroke_rect(double x, double y, double w, double h, Colour c, double line_width) {
  set(cr_, c);
  cairo_set_line_width(cr_, line_width);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_stroke(cr_);
}

void Canvas::line(Pt a, Pt b, Colour c, double line_width, bool dashed) {
  polyline({a, b}, c, line_width, dashed);
}

void Canvas::polyline(const std::vector<Pt>& pts, Colour c, double line_width, bool dashed) {
  if (pts.size() < 2) return;
  set(cr_, c);
  cairo_set_line_width(cr_, line_width);
  const double dash[] = {4.0 * line_width, 3.0 * line_width};
  cairo_set_dash(cr_, dash, dashed ? 2 : 0, 0);
  bool pen_down = false;
  for (const Pt& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      pen_down = false;  // a gap, not a line to infinity
      continue;
    }
    if (pen_down)
      cairo_line_to(cr_, p.x, p.y);
    else
      cairo_move_to(cr_, p.x, p.y);
    pen_down = true;
  }
  cairo_stroke(cr_);
  cairo_set_dash(cr_, dash, 0, 0);
}

void Canvas::polygon(const std::vector<Pt>& pts, Colour stroke, Colour fill, double line_width) {
  if (pts.size() < 2) return;
  cairo_move_to(cr_, pts[0].x, pts[0].y);
  for (std::size_t i = 1; i < pts.size(); ++i) cairo_line_to(cr_, pts[i].x, pts[i].y);
  cairo_close_path(cr_);
  set(cr_, fill);
  cairo_fill_preserve(cr_);
  set(cr_, stroke);
  cairo_set_line_width(cr_, line_width);
  cairo_stroke(cr_);
}

void Canvas::circle(Pt centre, double radius, Colour fill) {
  set(cr_, fill);
  cairo_arc(cr_, centre.x, centre.y, radius, 0, 2 * std::numbers::pi);
  cairo_fill(cr_);
}

void Canvas::arrow(Pt from, Pt to, Colour c, double line_width, double head) {
  const double dx = to.x - from.x, dy = to.y - from.y, len = std::hypot(dx, dy);
  if (!(len > 1e-9) || !std::isfinite(len)) return;
  line(from, to, c, line_width);
  const double ux = dx / len, uy = dy / len, h = std::min(head, 0.5 * len);
  polygon({to,
           {to.x - h * ux + 0.5 * h * uy, to.y - h * uy - 0.5 * h * ux},
           {to.x - h * ux - 0.5 * h * uy, to.y - h * uy + 0.5 * h * ux}},
          c, c, line_width);
}

void Canvas::text(Pt at, const std::string& s, double size, double anchor, Colour c, double angle) {
  cairo_save(cr_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, s.c_str(), &ext);
  cairo_translate(cr_, at.x, at.y);
  cairo_rotate(cr_, angle);
  cairo_move_to(cr_, -anchor * ext.x_advance, 0);
  set(cr_, c);
  cairo_show_text(cr_, s.c_str());
  cairo_restore(cr_);
}

namespace {

// cairo names the surfaces of an SVG by a counter shared by the whole process ("surface218"),
// so the same figure drawn after other figures would differ in its ids alone. Renumbered in
// order of first appearance, a figure's SVG depends on the figure only (reproducible outputs;
// merged shards equal an unsharded run byte for byte).
std::string with_local_surface_ids(const std::string& svg) {
  static constexpr std::string_view kPrefix = "surface";
  std::map<std::string_view, int> local;
  std::string out;
  out.reserve(svg.size());
  const std::string_view text(svg);
  std::size_t at = 0;
  for (std::size_t hit; (hit = text.find(kPrefix, at)) != std::string_view::npos;) {
    std::size_t end = hit + kPrefix.size();
    while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
    out.append(text.substr(at, end - at));
    if (end > hit + kPrefix.size()) {
      out.resize(out.size() - (end - hit - kPrefix.size()));
      const auto [it, added] =
          local.emplace(text.substr(hit, end - hit), static_cast<int>(local.size()) + 1);
      out += std::to_string(it->second);
    }
    at = end;
  }
  out.append(text.substr(at));
  return out;
}

}  // namespace

namespace {

// The recording replayed into an image surface of the canvas's size (rounded up); the caller
// destroys it.
cairo_surface_t* rendered(cairo_surface_t* recording, double width, double height) {
  cairo_surface_t* image = cairo_image_surface_create(
      CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)), static_cast<int>(std::ceil(height)));
  cairo_t* cr = cairo_create(image);
  cairo_set_source_surface(cr, recording, 0, 0);
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(image);
  return image;
}

bool png_bytes(cairo_surface_t* recording, double width, double height, std::string* png,
               std::string* error) {
  cairo_surface_t* image = rendered(recording, width, height);
  const cairo_status_t st = cairo_surface_write_to_png_stream(image, append_to_string, png);
  cairo_surface_destroy(image);
  if (st != CAIRO_STATUS_SUCCESS) {
    *error = std::string("cairo PNG: ") + cairo_status_to_string(st);
    return false;
  }
  return true;
}

}  // namespace

void Canvas::path(const std::vector<PathStep>& steps, Colour stroke, Colour fill,
                  double line_width) {
  if (steps.empty()) return;
  cairo_new_path(cr_);
  for (const PathStep& s : steps) {
    switch (s.op) {
      case 'M':
        cairo_move_to(cr_, s.p[0].x, s.p[0].y);
        break;
      case 'L':
        cairo_line_to(cr_, s.p[0].x, s.p[0].y);
        break;
      case 'C':
        cairo_curve_to(cr_, s.p[0].x, s.p[0].y, s.p[1].x, s.p[1].y, s.p[2].x, s.p[2].y);
        break;
      case 'Z':
        cairo_close_path(cr_);
        break;
      default:
        break;
    }
  }
  cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
  set(cr_, fill);
  cairo_fill_preserve(cr_);
  set(cr_, stroke);
  cairo_set_line_width(cr_, line_width);
  cairo_stroke(cr_);
  cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING);
}

std::vector<unsigned char> Canvas::pixels(int* width, int* height) const {
  cairo_surface_t* image = rendered(recording_, width_, height_);
  *width = cairo_image_surface_get_width(image);
  *height = cairo_image_surface_get_height(image);
  const int stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const std::size_t row = static_cast<std::size_t>(*width) * 4;
  std::vector<unsigned char> out(row * static_cast<std::size_t>(*height));
  for (int y = 0; y < *height; ++y)
    std::memcpy(out.data() + row * static_cast<std::size_t>(y),
                data + static_cast<std::ptrdiff_t>(stride) * y, row);
  cairo_surface_destroy(image);
  return out;
}

bool Canvas::save_png(const std::string& file, std::string* error) const {
  std::string png;
  return png_bytes(recording_, width_, height_, &png, error) &&
         write_file_atomically(file, png, error);
}

bool Canvas::save(const std::string& stem, std::string* error) const {
  std::string png, svg;
  if (!png_bytes(recording_, width_, height_, &png, error)) return false;
  {
    cairo_surface_t* vector =
        cairo_svg_surface_create_for_stream(append_to_string, &svg, width_, height_);
    cairo_t* cr = cairo_create(vector);
    cairo_set_source_surface(cr, recording_, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_finish(vector);
    const cairo_status_t st = cairo_surface_status(vector);
    cairo_surface_destroy(vector);
    if (st != CAIRO_STATUS_SUCCESS) {
      *error = std::string("cairo SVG: ") + cairo_status_to_string(st);
      return false;
    }
  }
  return write_file_atomically(stem + ".png", png, error) &&
         write_file_atomically(stem + ".svg", with_local_surface_ids(svg), error);
}

Axes::Axes(double left, double top, double width, double height, double xmin, double xmax,
           double ymin, double ymax)
    : left_(left),
      top_(top),
      width_(width),
      height_(height),
      xmin_(xmin),
      xmax_(xmax),
      ymin_(ymin),
      ymax_(ymax) {}

Axes Axes::equal(double left, double top, double width, double height, double xmin, double xmax,
                 double ymin, double ymax) {
  const double sx = width / (xmax - xmin), sy = height / (ymax - ymin), s = std::min(sx, sy);
  const double w = (xmax - xmin) * s, h = (ymax - ymin) * s;
  return Axes(left + 0.5 * (width - w), top + 0.5 * (height - h), w, h, xmin, xmax, ymin, ymax);
}

Pt Axes::operator()(double x, double y) const {
  return {left_ + (x - xmin_) / (xmax_ - xmin_) * width_,
          top_ + (ymax_ - y) / (ymax_ - ymin_) * height_};
}

namespace {

// A round tick step: 1, 2 or 5 times a power of ten, about (hi - lo) / ticks.
double tick_step(double lo, double hi, int ticks) {
  const double raw = (hi - lo) / ticks, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

}  // namespace

void Axes::draw_frame(Canvas& c, const std::string& xlabel, const std::string& ylabel, int ticks,
                      bool y_ticks) const {
  c.stroke_rect(left_, top_, width_, height_, colours::kBlack, 1.0);
  const double xs = tick_step(xmin_, xmax_, ticks), ys = tick_step(ymin_, ymax_, ticks);
  for (double x = std::ceil(xmin_ / xs - 1e-9) * xs; x <= xmax_ + 1e-9 * xs; x += xs) {
    const Pt p = (*this)(x, ymin_);
    c.line(p, {p.x, p.y + 4}, colours::kBlack, 1.0);
    c.text({p.x, p.y + 16}, tick_label(x), 10, 0.5);
  }
  for (double y = std::ceil(ymin_ / ys - 1e-9) * ys; y_ticks && y <= ymax_ + 1e-9 * ys; y += ys) {
    const Pt p = (*this)(xmin_, y);
    c.line(p, {p.x - 4, p.y}, colours::kBlack, 1.0);
    c.text({p.x - 6, p.y + 3.5}, tick_label(y), 10, 1.0);
  }
  c.text({left_ + 0.5 * width_, top_ + height_ + 32}, xlabel, 12, 0.5);
  c.text({left_ - 40, top_ + 0.5 * height_}, ylabel, 12, 0.5, colours::kBlack,
         -std::numbers::pi / 2);
}

}  // namespace uam
