// A minimal SVG writer for the figures of the drivers (no dependency).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace uam {

struct Point2 {
  double x, y;
};

class Svg {
 public:
  Svg(double width, double height) : width_(width), height_(height) {}

  void polyline(const std::vector<Point2>& pts, const std::string& colour, double width,
                double opacity = 1.0);
  void polygon(const std::vector<Point2>& pts, const std::string& stroke, const std::string& fill,
               double width, double opacity = 1.0);
  void text(Point2 at, const std::string& s, double size = 14.0,
            const std::string& anchor = "start");
  void circle(Point2 c, double r, const std::string& fill);

  std::string str() const;

 private:
  double width_, height_;
  std::ostringstream body_;
};

/// Maps world rectangle [xmin, xmax] x [ymin, ymax] into a panel, y up, keeping aspect.
class PanelMap {
 public:
  PanelMap(double xmin, double xmax, double ymin, double ymax, Point2 origin, double w, double h);
  Point2 operator()(Point2 p) const;

 private:
  double scale_, cx_, cy_;
  Point2 centre_;
};

}  // namespace uam
