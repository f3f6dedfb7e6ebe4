// Figures drawn once and written as both PNG and SVG (cairo): a recording surface is replayed
// into an image surface and an SVG surface, each written under a temporary name and renamed.
#pragma once

#include <string>
#include <vector>

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace uam {

struct Colour {
  double r, g, b, a = 1.0;
};

namespace colours {
inline constexpr Colour kBlack{0, 0, 0}, kGrey{0.55, 0.55, 0.55}, kLightGrey{0.85, 0.85, 0.85};
inline constexpr Colour kRed{0.84, 0.15, 0.16}, kBlue{0.12, 0.47, 0.71}, kGreen{0.17, 0.63, 0.17};
inline constexpr Colour kOrange{1.0, 0.5, 0.05}, kPurple{0.58, 0.4, 0.74}, kBrown{0.55, 0.34, 0.29};
/// A distinct colour per series index.
Colour series(int i);
}  // namespace colours

struct Pt {
  double x, y;
};

class Canvas {
 public:
  Canvas(double width, double height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  double width() const { return width_; }
  double height() const { return height_; }

  void fill_rect(double x, double y, double w, double h, Colour c);
  void stroke_rect(double x, double y, double w, double h, Colour c, double line_width);
  void line(Pt a, Pt b, Colour c, double line_width, bool dashed = false);
  void polyline(const std::vector<Pt>& pts, Colour c, double line_width, bool dashed = false);
  void polygon(const std::vector<Pt>& pts, Colour stroke, Colour fill, double line_width);
  void circle(Pt centre, double radius, Colour fill);
  /// An arrow from `from` to `to` with a head of size `head`.
  void arrow(Pt from, Pt to, Colour c, double line_width, double head = 6.0);
  /// Text at `at`; anchor 0 left, 0.5 centred, 1 right; rotated by `angle` radians.
  void text(Pt at, const std::string& s, double size = 12.0, double anchor = 0.0,
            Colour c = colours::kBlack, double angle = 0.0);

  /// One step of a path: 'M' move to p[0], 'L' line to p[0], 'C' cubic curve through the
  /// controls p[0], p[1] to p[2], 'Z' close the subpath.
  struct PathStep {
    char op;
    Pt p[3];
  };
  /// A path filled (even-odd) and stroked.
  void path(const std::vector<PathStep>& steps, Colour stroke, Colour fill, double line_width);

  /// Writes `stem`.png and `stem`.svg; false with *error on failure (no partial file is left).
  bool save(const std::string& stem, std::string* error) const;
  /// Writes `file` as PNG alone, as save() does.
  bool save_png(const std::string& file, std::string* error) const;
  /// The drawing's pixels, cairo's ARGB32 (B, G, R, A bytes on little-endian machines, the
  /// background opaque), row by row without padding; *width and *height are the rounded-up size.
  std::vector<unsigned char> pixels(int* width, int* height) const;

 private:
  double width_, height_;
  cairo_surface_t* recording_;
  cairo_t* cr_;
};

/// A rectangular plot area mapping data coordinates to canvas coordinates (y up).
class Axes {
 public:
  Axes(double left, double top, double width, double height, double xmin, double xmax, double ymin,
       double ymax);
  /// The same area with equal scales on x and y (the data box centred in it).
  static Axes equal(double left, double top, double width, double height, double xmin, double xmax,
                    double ymin, double ymax);
  Pt operator()(double x, double y) const;
  double left() const { return left_; }
  double top() const { return top_; }
  double width() const { return width_; }
  double height() const { return height_; }
  /// Frame, ticks (about `ticks` per axis) and axis labels.
  void draw_frame(Canvas& c, const std::string& xlabel, const std::string& ylabel, int ticks = 5,
                  bool y_ticks = true) const;

 private:
  double left_, top_, width_, height_, xmin_, xmax_, ymin_, ymax_;
};

}  // namespace uam
