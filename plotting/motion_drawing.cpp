#include "plotting/motion_drawing.hpp"

#include <cmath>
#include <numbers>

#include "analysis/measures.hpp"

namespace uam {

template <>
Pt view_of<2>(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}

template <>
Pt view_of<3>(const Eigen::Vector3d& p) {
  const double a = 35 * std::numbers::pi / 180, b = 25 * std::numbers::pi / 180;
  const double x = std::cos(a) * p.x() - std::sin(a) * p.y();
  const double y = std::sin(a) * p.x() + std::cos(a) * p.y();
  return {x, std::cos(b) * p.z() - std::sin(b) * y};
}

template <int D>
std::array<double, 4> view_bounds(const std::vector<const AnyMotion<D>*>& motions,
                                  const std::vector<Vertices<D>>& extra) {
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  auto take = [&](const Vertices<D>& v) {
    for (int k = 0; k <= D; ++k) {
      const Pt p = view_of<D>(v.col(k));
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    }
  };
  for (const auto* m : motions)
    for (int i = 0; i <= 200; ++i) take(vertices_of<D>(m->pose(i / 200.0)));
  for (const auto& v : extra) take(v);
  if (!(x1 > x0)) x0 -= 1, x1 += 1;
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  const double mx = 0.08 * (x1 - x0), my = 0.08 * (y1 - y0), m = std::max(mx, my);
  return {x0 - m, x1 + m, y0 - m, y1 + m};
}

namespace {
std::vector<Pt> outline(const Axes& ax, const std::vector<Pt>& pts) {
  std::vector<Pt> out;
  for (const Pt& p : pts) out.push_back(ax(p.x, p.y));
  return out;
}

template <int D>
std::vector<Pt> view_pose(const Vertices<D>& v) {
  std::vector<Pt> pts;
  for (int k = 0; k <= D; ++k) pts.push_back(view_of<D>(v.col(k)));
  if constexpr (D == 3) {  // the edges of the tetrahedron as one closed walk
    return {pts[0], pts[1], pts[2], pts[0], pts[3], pts[1], pts[3], pts[2]};
  }
  return pts;
}
}  // namespace

template <int D>
void draw_pose(Canvas& c, const Axes& ax, const Vertices<D>& p, Colour colour,
               const std::string& label, double line_width) {
  const std::vector<Pt> pts = outline(ax, view_pose<D>(p));
  if constexpr (D == 2) {
    c.polygon(pts, colour, {colour.r, colour.g, colour.b, 0.18}, line_width);
  } else {
    c.polyline(pts, colour, line_width);
  }
  const Pt v0 = ax(view_of<D>(p.col(0)).x, view_of<D>(p.col(0)).y);
  if (!label.empty()) c.text({v0.x + 4, v0.y - 5}, label, 11, 0.0, colour);
  c.circle(v0, 2.5, colour);
}

template <int D>
void draw_motion(Canvas& c, const Axes& ax, const AnyMotion<D>& m, Colour colour,
                 const DrawStyle& style) {
  const Colour faint{colour.r, colour.g, colour.b, 0.55};
  for (int k = 0; k <= D; ++k) {
    std::vector<Pt> trail;
    for (int i = 0; i <= style.trail_samples; ++i) {
      const Vertices<D> v = vertices_of<D>(m.pose(static_cast<double>(i) / style.trail_samples));
      const Pt p = view_of<D>(v.col(k));
      trail.push_back(ax(p.x, p.y));
    }
    c.polyline(trail, faint, 1.3, style.dashed);
  }
  for (int s = 0; s < style.snapshots; ++s) {
    const double t = style.snapshots == 1 ? 0.0 : static_cast<double>(s) / (style.snapshots - 1);
    const Vertices<D> v = vertices_of<D>(m.pose(t));
    const std::vector<Pt> pts = outline(ax, view_pose<D>(v));
    if constexpr (D == 2) {
      c.polygon(pts, faint, {colour.r, colour.g, colour.b, 0.06}, 0.9);
    } else {
      c.polyline(pts, faint, 0.9);
    }
    if (style.velocities || style.accelerations) {
      const MotionState<D> st = world_state<D>(m, std::min(std::max(t, 1e-6), 1 - 1e-6));
      const Vertices<D> vec = vertices_of<D>(style.velocities ? st.velocity : st.acceleration);
      for (int k = 0; k <= D; ++k) {
        const Pt a = view_of<D>(v.col(k));
        const Pt b =
            view_of<D>(Eigen::Matrix<double, D, 1>(v.col(k) + style.vector_scale * vec.col(k)));
        c.arrow(ax(a.x, a.y), ax(b.x, b.y), style.velocities ? colours::kGreen : colours::kRed,
                1.2);
      }
    }
  }
}

template std::array<double, 4> view_bounds<2>(const std::vector<const AnyMotion<2>*>&,
                                              const std::vector<Vertices<2>>&);
template std::array<double, 4> view_bounds<3>(const std::vector<const AnyMotion<3>*>&,
                                              const std::vector<Vertices<3>>&);
template void draw_motion<2>(Canvas&, const Axes&, const AnyMotion<2>&, Colour, const DrawStyle&);
template void draw_motion<3>(Canvas&, const Axes&, const AnyMotion<3>&, Colour, const DrawStyle&);
template void draw_pose<2>(Canvas&, const Axes&, const Vertices<2>&, Colour, const std::string&,
                           double);
template void draw_pose<3>(Canvas&, const Axes&, const Vertices<3>&, Colour, const std::string&,
                           double);

}  // namespace uam
