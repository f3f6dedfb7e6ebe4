// SVG paths into world paths (docs/animate.md, "SVG subset"). pugixml parses the XML; this
// file reads the geometry it holds: path data, points lists and transform lists, by the
// grammars of SVG 1.1 (sections 8.3.9 and 7.6.1). SVG's y axis points down; the world's, as in
// every figure of the project, points up: a point (x, y) of the file is (x, -y) in the world.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <pugixml.hpp>
#include <string>
#include <uam/shape.hpp>

namespace uam::shape {
namespace {

using Affine = Eigen::Matrix3d;  // an SVG transform, acting on (x, y, 1)
using Kind = PathCommand::Kind;

// The cubic control-point distance that approximates a quarter circle of radius 1 (radial
// error at most 2.7e-4 of the radius): how circles and ellipses become paths.
constexpr double kQuarterCircleKappa = 0.5522847498307936;

struct ReadError {
  std::string message;
};

// Numbers, commands and separators of an attribute, read left to right.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : s_(text) {}

  void skip_separators() {
    while (i_ < s_.size() && (std::isspace(static_cast<unsigned char>(s_[i_])) || s_[i_] == ','))
      ++i_;
  }
  bool at_end() {
    skip_separators();
    return i_ >= s_.size();
  }
  std::size_t position() const { return i_; }
  char peek() {
    skip_separators();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  char take() { return s_[i_++]; }
  bool starts_number() {
    const char c = peek();
    return c == '-' || c == '+' || c == '.' || std::isdigit(static_cast<unsigned char>(c));
  }
  // A finite number, or a ReadError saying what stands there instead.
  double number() {
    skip_separators();
    std::size_t start = i_;
    if (start < s_.size() && s_[start] == '+') ++start;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s_.data() + start, s_.data() + s_.size(), value);
    if (ec == std::errc::result_out_of_range)
      throw ReadError{"a number beyond double range at character " + std::to_string(i_ + 1)};
    if (ec != std::errc() || !std::isfinite(value))
      throw ReadError{
          "expected a finite number at character " + std::to_string(i_ + 1) +
          (i_ < s_.size() ? ", found '" + std::string(s_.substr(i_, 8)) + "'" : ", found the end")};
    i_ = static_cast<std::size_t>(end - s_.data());
    return value;
  }
  Eigen::Vector2d point() {
    const double x = number();
    return {x, number()};
  }
  std::string_view word() {
    skip_separators();
    const std::size_t start = i_;
    while (i_ < s_.size() && std::isalpha(static_cast<unsigned char>(s_[i_]))) ++i_;
    return s_.substr(start, i_ - start);
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

Affine translation(double x, double y) {
  Affine m = Affine::Identity();
  m(0, 2) = x;
  m(1, 2) = y;
  return m;
}

// A transform list: matrix, translate, scale, rotate, skewX, skewY (SVG 1.1, 7.6.1).
Affine parse_transform(std::string_view text) {
  Scanner s(text);
  Affine total = Affine::Identity();
  while (!s.at_end()) {
    const std::string name(s.word());
    if (name.empty() || s.peek() != '(')
      throw ReadError{"expected a transform function at character " +
                      std::to_string(s.position() + 1)};
    s.take();
    std::vector<double> a;
    while (s.peek() != ')') {
      if (s.at_end()) throw ReadError{"transform '" + name + "' is not closed by ')'"};
      a.push_back(s.number());
    }
    s.take();
    const auto want = [&](std::initializer_list<std::size_t> counts) {
      if (std::find(counts.begin(), counts.end(), a.size()) == counts.end())
        throw ReadError{"transform '" + name + "' takes " + std::to_string(*counts.begin()) +
                        (counts.size() > 1 ? " or more" : "") + " numbers, not " +
                        std::to_string(a.size())};
    };
    Affine m = Affine::Identity();
    if (name == "matrix") {
      want({6});
      m << a[0], a[2], a[4], a[1], a[3], a[5], 0, 0, 1;
    } else if (name == "translate") {
      want({1, 2});
      m = translation(a[0], a.size() > 1 ? a[1] : 0.0);
    } else if (name == "scale") {
      want({1, 2});
      m(0, 0) = a[0];
      m(1, 1) = a.size() > 1 ? a[1] : a[0];
    } else if (name == "rotate") {
      want({1, 3});
      const double r = a[0] * std::numbers::pi / 180.0;
      Affine turn = Affine::Identity();
      turn << std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1;
      m = a.size() == 3 ? Affine(translation(a[1], a[2]) * turn * translation(-a[1], -a[2])) : turn;
    } else if (name == "skewX" || name == "skewY") {
      want({1});
      m(name == "skewX" ? 0 : 1, name == "skewX" ? 1 : 0) =
          std::tan(a[0] * std::numbers::pi / 180.0);
    } else {
      throw ReadError{"unknown transform function '" + name + "'"};
    }
    total = total * m;
  }
  return total;
}

// Path data (SVG 1.1, 8.3): M L H V C S Q T Z, absolute and relative; arcs are refused.
Path parse_path_data(std::string_view d) {
  Scanner s(d);
  Path path;
  Eigen::Vector2d current = Eigen::Vector2d::Zero(), start = current;
  Eigen::Vector2d last_control = current;  // reflected by S and T
  char previous = '\0';
  char command = '\0';
  while (!s.at_end()) {
    if (std::isalpha(static_cast<unsigned char>(s.peek()))) {
      command = s.take();
    } else if (command == '\0') {
      throw ReadError{"path data must begin with a moveto (M or m) at character " +
                      std::to_string(s.position() + 1)};
    } else if (command == 'z' || command == 'Z') {
      throw ReadError{"a number after closepath (Z) at character " +
                      std::to_string(s.position() + 1)};
    }
    // After a moveto's first pair, further pairs are linetos (8.3.2).
    const bool relative = std::islower(static_cast<unsigned char>(command));
    const Eigen::Vector2d origin = relative ? current : Eigen::Vector2d::Zero();
    const auto at = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(origin + p); };
    PathCommand c;
    switch (std::toupper(static_cast<unsigned char>(command))) {
      case 'M':
        c.kind = Kind::kMove;
        c.points[0] = at(s.point());
        start = c.points[0];
        command = relative ? 'l' : 'L';
        break;
      case 'L':
        c.kind = Kind::kLine;
        c.points[0] = at(s.point());
        break;
      case 'H':
        c.kind = Kind::kLine;
        c.points[0] = {s.number() + (relative ? current.x() : 0.0), current.y()};
        break;
      case 'V':
        c.kind = Kind::kLine;
        c.points[0] = {current.x(), s.number() + (relative ? current.y() : 0.0)};
        break;
      case 'C':
        c.kind = Kind::kCubic;
        for (int k = 0; k < 3; ++k) c.points[k] = at(s.point());
        break;
      case 'S': {
        c.kind = Kind::kCubic;
        const bool smooth = previous != '\0' && std::strchr("CcSs", previous) != nullptr;
        c.points[0] = smooth ? Eigen::Vector2d(2 * current - last_control) : current;
        c.points[1] = at(s.point());
        c.points[2] = at(s.point());
        break;
      }
      case 'Q':
        c.kind = Kind::kQuadratic;
        for (int k = 0; k < 2; ++k) c.points[k] = at(s.point());
        break;
      case 'T': {
        c.kind = Kind::kQuadratic;
        const bool smooth = previous != '\0' && std::strchr("QqTt", previous) != nullptr;
        c.points[0] = smooth ? Eigen::Vector2d(2 * current - last_control) : current;
        c.points[1] = at(s.point());
        break;
      }
      case 'Z':
        c.kind = Kind::kClose;
        break;
      case 'A':
        throw ReadError{
            "elliptical arcs (A, a) are not in the subset uam reads; convert them "
            "to curves (Inkscape: Path > Object to Path)"};
      default:
        throw ReadError{std::string("unknown path command '") + command + "'"};
    }
    if (c.kind == Kind::kClose) {
      current = start;
      last_control = current;
    } else {
      const int n = c.point_count();
      current = c.points[n - 1];
      last_control = n > 1 ? c.points[n - 2] : current;
    }
    if (path.empty() && c.kind != Kind::kMove)
      throw ReadError{"path data must begin with a moveto (M or m)"};
    path.push_back(c);
    previous = c.kind == Kind::kMove ? 'M' : command;
    if (c.kind == Kind::kClose) command = 'Z';
  }
  return path;
}

// A points list (polygon, polyline): pairs, an even count of numbers.
Path parse_points(std::string_view text, bool closed) {
  Scanner s(text);
  Path path;
  while (!s.at_end()) {
    PathCommand c;
    c.kind = path.empty() ? Kind::kMove : Kind::kLine;
    c.points[0] = s.point();
    path.push_back(c);
  }
  if (path.size() < 2) throw ReadError{"'points' holds fewer than two points"};
  if (closed) path.push_back(PathCommand(Kind::kClose));
  return path;
}

double number_attribute(const pugi::xml_node& node, const char* name, bool required) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) {
    if (required) throw ReadError{std::string("the attribute '") + name + "' is missing"};
    return 0.0;
  }
  Scanner s(a.value());
  const double v = s.number();
  const std::string_view rest = std::string_view(a.value()).substr(s.position());
  if (!rest.empty() && rest != "px")
    throw ReadError{std::string("'") + name + "' has units or text after its number ('" +
                    std::string(rest) + "'); only plain numbers (user units) are read"};
  return v;
}

// An ellipse as four cubic arcs (kQuarterCircleKappa), counter-clockwise from (cx + rx, cy).
Path ellipse_path(double cx, double cy, double rx, double ry) {
  if (!(rx > 0 && ry > 0)) throw ReadError{"a radius is not positive"};
  const double k = kQuarterCircleKappa;
  const Eigen::Vector2d c(cx, cy);
  const Eigen::Vector2d u(rx, 0), v(0, ry);
  Path path{PathCommand(Kind::kMove, c + u)};
  const Eigen::Vector2d corners[5] = {u, v, -u, -v, u};
  for (int q = 0; q < 4; ++q) {
    const Eigen::Vector2d a = corners[q], b = corners[q + 1];
    path.push_back(PathCommand(Kind::kCubic, c + a + k * b, c + b + k * a, c + b));
  }
  path.push_back(PathCommand(Kind::kClose));
  return path;
}

bool is_skipped(std::string_view name) {
  static constexpr std::string_view kSkipped[] = {
      "title",  "desc",   "metadata", "defs",   "style",  "clipPath",       "mask",
      "symbol", "marker", "pattern",  "filter", "script", "linearGradient", "radialGradient"};
  return name.find(':') != std::string_view::npos ||  // an editor's own elements
         std::find(std::begin(kSkipped), std::end(kSkipped), name) != std::end(kSkipped);
}

class Reader {
 public:
  Reader(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  Result<Shape> read() {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text_.data(), text_.size());
    if (!parsed)
      return fail("line " + std::to_string(line_of(static_cast<std::size_t>(parsed.offset))) +
                  ": malformed XML (" + parsed.description() + ")");
    const pugi::xml_node root = doc.document_element();
    if (std::string_view(root.name()) != "svg")
      return fail("the document element is <" + std::string(root.name()) + ">, not <svg>");
    try {
      visit_children(root, Affine::Identity());
    } catch (const ReadError& e) {
      return fail(e.message);
    }
    if (shape_.paths.empty())
      return fail("no path, polygon, polyline, line, rect, circle or ellipse to carry");
    return shape_;
  }

 private:
  Failure fail(const std::string& what) const {
    return {Reason::kInvalidInput, name_ + ": " + what};
  }
  std::size_t line_of(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    return 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + offset, '\n'));
  }
  std::string where(const pugi::xml_node& node) const {
    return "line " + std::to_string(line_of(static_cast<std::size_t>(node.offset_debug()))) +
           ", <" + node.name() + ">";
  }

  void visit_children(const pugi::xml_node& parent, const Affine& transform) {
    for (const pugi::xml_node& child : parent.children()) {
      if (child.type() != pugi::node_element) continue;
      try {
        visit(child, transform);
      } catch (const ReadError& e) {
        if (e.message.rfind("line ", 0) == 0) throw;
        throw ReadError{where(child) + ": " + e.message};
      }
    }
  }

  void visit(const pugi::xml_node& node, const Affine& parent) {
    const std::string_view name = node.name();
    if (is_skipped(name)) return;
    Affine transform = parent;
    if (const auto t = node.attribute("transform")) transform = parent * parse_transform(t.value());
    if (name == "g" || name == "a") {
      visit_children(node, transform);
      return;
    }
    Path path;
    if (name == "path") {
      path = parse_path_data(node.attribute("d").value());
      if (path.empty()) return;  // "d" empty or absent: the element draws nothing (8.3.9)
    } else if (name == "polygon" || name == "polyline") {
      path = parse_points(node.attribute("points").value(), name == "polygon");
    } else if (name == "line") {
      path = {PathCommand(Kind::kMove, {number_attribute(node, "x1", false),
                                        number_attribute(node, "y1", false)}),
              PathCommand(Kind::kLine, {number_attribute(node, "x2", false),
                                        number_attribute(node, "y2", false)})};
    } else if (name == "rect") {
      const double x = number_attribute(node, "x", false), y = number_attribute(node, "y", false);
      const double w = number_attribute(node, "width", true);
      const double h = number_attribute(node, "height", true);
      if (node.attribute("rx") || node.attribute("ry"))
        throw ReadError{"rounded corners (rx, ry) are not in the subset uam reads"};
      if (!(w > 0 && h > 0)) throw ReadError{"width or height is not positive"};
      path = {PathCommand(Kind::kMove, {x, y}), PathCommand(Kind::kLine, {x + w, y}),
              PathCommand(Kind::kLine, {x + w, y + h}), PathCommand(Kind::kLine, {x, y + h}),
              PathCommand(Kind::kClose)};
    } else if (name == "circle") {
      const double r = number_attribute(node, "r", true);
      path = ellipse_path(number_attribute(node, "cx", false), number_attribute(node, "cy", false),
                          r, r);
    } else if (name == "ellipse") {
      path = ellipse_path(number_attribute(node, "cx", false), number_attribute(node, "cy", false),
                          number_attribute(node, "rx", true), number_attribute(node, "ry", true));
    } else {
      throw ReadError{
          "this element is not in the subset uam reads (path, polygon, polyline, "
          "line, rect, circle, ellipse in g groups; docs/animate.md)"};
    }
    add(path, transform);
  }

  void add(Path path, const Affine& transform) {
    for (PathCommand& c : path) {
      for (int k = 0; k < c.point_count(); ++k) {
        const Eigen::Vector3d p =
            transform * Eigen::Vector3d(c.points[k].x(), c.points[k].y(), 1.0);
        if (!p.allFinite()) throw ReadError{"a point is not finite after its transforms"};
        c.points[k] = {p.x(), -p.y()};  // SVG's y points down, the world's up
      }
      points_ += static_cast<std::size_t>(c.point_count());
    }
    if (points_ > kMaxShapeElements)
      throw ReadError{"more than " + std::to_string(kMaxShapeElements) +
                      " path points (the limit of docs/animate.md)"};
    shape_.paths.push_back(std::move(path));
  }

  std::string_view text_;
  std::string name_;
  Shape shape_;
  std::size_t points_ = 0;
};

}  // namespace

Result<Shape> read_svg(std::string_view text, const std::string& name) {
  return Reader(text, name).read();
}

}  // namespace uam::shape
