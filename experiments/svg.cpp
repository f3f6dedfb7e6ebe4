#include "experiments/svg.hpp"

#include <algorithm>

namespace uam {

namespace {

std::string points_attr(const std::vector<Point2>& pts) {
  std::ostringstream s;
  s.precision(6);
  for (const auto& p : pts) s << p.x << ',' << p.y << ' ';
  return s.str();
}

std::string escape(const std::string& in) {
  std::string out;
  for (char c : in) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

void Svg::polyline(const std::vector<Point2>& pts, const std::string& colour, double width,
                   double opacity) {
  body_ << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width
        << "\" stroke-opacity=\"" << opacity << "\" points=\"" << points_attr(pts) << "\"/>\n";
}

void Svg::polygon(const std::vector<Point2>& pts, const std::string& stroke,
                  const std::string& fill, double width, double opacity) {
  body_ << "<polygon stroke=\"" << stroke << "\" fill=\"" << fill << "\" stroke-width=\"" << width
        << "\" fill-opacity=\"" << opacity * 0.35 << "\" stroke-opacity=\"" << opacity
        << "\" points=\"" << points_attr(pts) << "\"/>\n";
}

void Svg::text(Point2 at, const std::string& s, double size, const std::string& anchor) {
  body_ << "<text x=\"" << at.x << "\" y=\"" << at.y << "\" font-family=\"sans-serif\" font-size=\""
        << size << "\" text-anchor=\"" << anchor << "\">" << escape(s) << "</text>\n";
}

void Svg::circle(Point2 c, double r, const std::string& fill) {
  body_ << "<circle cx=\"" << c.x << "\" cy=\"" << c.y << "\" r=\"" << r << "\" fill=\"" << fill
        << "\"/>\n";
}

std::string Svg::str() const {
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width_ << "\" height=\"" << height_
    << "\" viewBox=\"0 0 " << width_ << ' ' << height_ << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return s.str();
}

PanelMap::PanelMap(double xmin, double xmax, double ymin, double ymax, Point2 origin, double w,
                   double h) {
  const double dx = std::max(xmax - xmin, 1e-300), dy = std::max(ymax - ymin, 1e-300);
  scale_ = 0.9 * std::min(w / dx, h / dy);
  cx_ = 0.5 * (xmin + xmax);
  cy_ = 0.5 * (ymin + ymax);
  centre_ = {origin.x + 0.5 * w, origin.y + 0.5 * h};
}

Point2 PanelMap::operator()(Point2 p) const {
  return {centre_.x + scale_ * (p.x - cx_), centre_.y - scale_ * (p.y - cy_)};
}

}  // namespace uam
