// The default experiment: built-in configurations (2D and 3D, generic and adversarial) through
// sam, uam-rest and uam-mid. For each motion it records vertex paths, velocities and
// accelerations, the boundary errors |F(0) - F0|, |F(1/2) - Fm|, |F(1) - F1| and the constancy
// of the local acceleration A^-1 A'' over t (zero in exact arithmetic for a UAM).
#include "experiments/demo.hpp"

#include <cmath>
#include <numbers>
#include <ostream>
#include <sstream>

#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "solver/solve.hpp"

namespace uam {

namespace {

struct Configuration {
  std::string name;
  std::string caption;
  int dim;
  std::vector<Eigen::MatrixXd> poses;  // P0, Pm, P1 (D x (D+1)); sam and uam-rest use P0, P1
};

Eigen::MatrixXd triangle(double x0, double y0, double x1, double y1, double x2, double y2) {
  Eigen::MatrixXd p(2, 3);
  p << x0, x1, x2, y0, y1, y2;
  return p;
}

// The pose p mapped by the affine map x -> a x + b.
Eigen::MatrixXd mapped(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                       const Eigen::MatrixXd& p) {
  return (a * p).colwise() + b;
}

std::vector<Configuration> configurations() {
  const double pi = std::numbers::pi;
  std::vector<Configuration> cs;
  const Eigen::MatrixXd t0 = triangle(0, 0, 1, 0, 0.3, 0.8);
  {
    Eigen::Matrix2d s;
    s << 1.6, 0.0, 0.0, 0.7;
    cs.push_back({"turn-and-stretch-2d",
                  "2D: a 120 degree turn with an anisotropic stretch",
                  2,
                  {t0,
                   mapped(plane_rotation(pi / 3) * Eigen::Matrix2d::Identity() * 1.2,
                          Eigen::Vector2d(1.2, 0.9), t0),
                   mapped(plane_rotation(2 * pi / 3) * s, Eigen::Vector2d(1.5, 2.0), t0)}});
  }
  {
    Eigen::Matrix2d sh, half;
    sh << 1.0, 2.0, 0.0, 1.0;
    half << 1.0, 1.0, 0.0, 1.0;
    cs.push_back({"shear-2d",
                  "2D: a pure shear (a Jordan block at eigenvalue 1)",
                  2,
                  {t0, mapped(half, Eigen::Vector2d(0.8, 0.4), t0),
                   mapped(sh, Eigen::Vector2d(1.5, 0.5), t0)}});
  }
  {
    cs.push_back({"half-turn-2d",
                  "2D: a half turn; SAM and UAM from rest sit on the branch cut, UAM through a "
                  "quarter turn exists",
                  2,
                  {t0, mapped(plane_rotation(pi / 2), Eigen::Vector2d(1.0, 0.6), t0),
                   mapped(plane_rotation(pi), Eigen::Vector2d(1.4, 1.0), t0)}});
  }
  {
    Eigen::Matrix2d m;
    m << -2.0, 0.0, 0.0, -0.5;  // docs/math.md's counterexample: eigenvalues -2 and -0.5
    cs.push_back({"counterexample-2d",
                  "2D: eigenvalues -2 and -0.5; no SAM and no UAM from rest (docs/math.md), a UAM "
                  "through a midpoint exists",
                  2,
                  {t0,
                   mapped(plane_rotation(pi / 2) * Eigen::DiagonalMatrix<double, 2>(1.4, 0.7),
                          Eigen::Vector2d(0.5, 1.0), t0),
                   mapped(m, Eigen::Vector2d(1.0, 1.0), t0)}});
  }
  {
    Eigen::MatrixXd tet(3, 4);
    tet << 0, 1, 0, 0.2, 0, 0, 1, 0.3, 0, 0, 0, 1;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, 0.4, 1).normalized()).toRotationMatrix();
    const Eigen::Matrix3d rm =
        Eigen::AngleAxisd(1.0, Eigen::Vector3d(0.3, 0.4, 1).normalized()).toRotationMatrix();
    Eigen::Matrix3d grow = Eigen::Vector3d(1.5, 0.8, 1.1).asDiagonal();
    cs.push_back({"screw-and-grow-3d",
                  "3D: a screw motion (rotation 2 rad about an axis plus a translation along "
                  "it) combined with growth, drawn in an oblique projection",
                  3,
                  {tet, mapped(rm, Eigen::Vector3d(0.4, 0.5, 1.0), tet),
                   mapped(r * grow, Eigen::Vector3d(0.6, 1.0, 2.0), tet)}});
  }
  return cs;
}

template <int D>
std::vector<Vertices<D>> fixed_poses(const Configuration& c, Method m) {
  std::vector<Vertices<D>> v;
  for (std::size_t i = 0; i < c.poses.size(); ++i)
    if (m == Method::kUamMid || i != 1) v.push_back(c.poses[i]);
  return v;
}

// Oblique projection of 3D points for the figures.
Pt project(const Eigen::VectorXd& p) {
  if (p.size() == 2) return {p(0), p(1)};
  return {p(0) - 0.45 * p(2), p(1) - 0.3 * p(2)};
}

struct Run {
  Method method;
  bool exists = false;
  std::string reason, message;
  std::vector<double> times;
  std::vector<Eigen::MatrixXd> vertices, velocities, accelerations;
  double boundary_error = 0.0;   // max over the interpolated poses, relative to the pose size
  double constancy_error = 0.0;  // max_t |A^-1 A'' - K| / |K| (UAM), |A^-1 A' - L| / |L| (SAM)
  Eigen::MatrixXd k, v;
};

template <int D>
Run run_method(const Configuration& c, Method m, int frames) {
  Run r;
  r.method = m;
  const std::vector<Vertices<D>> poses = fixed_poses<D>(c, m);
  const Result<ClosedFormMotion<D>> motion = solve_closed_form<D>(m, poses);
  if (!motion) {
    r.reason = reason_name(motion.failure().reason);
    r.message = motion.failure().message;
    return r;
  }
  r.exists = true;
  r.k = motion->local_acceleration();
  r.v = motion->initial_velocity();
  double size = 0.0;
  for (const auto& p : poses) size = std::max(size, p.cwiseAbs().maxCoeff());
  const std::vector<double> at =
      m == Method::kUamMid ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.0, 1.0};
  for (std::size_t i = 0; i < at.size(); ++i)
    r.boundary_error = std::max(r.boundary_error,
                                (motion->vertices(at[i]) - poses[i]).cwiseAbs().maxCoeff() / size);
  const Hom<D> reference =
      motion->is_steady() ? motion->local_velocity() : motion->local_acceleration();
  const double ref_norm = std::max(reference.norm(), 1e-300);
  for (int i = 0; i < frames; ++i) {
    const double t = double(i) / (frames - 1);
    const MotionState<D> s = motion->relative_state(t);
    const Hom<D> local = s.pose.inverse() * (motion->is_steady() ? s.velocity : s.acceleration);
    r.constancy_error = std::max(r.constancy_error, (local - reference).norm() / ref_norm);
    r.times.push_back(t);
    r.vertices.push_back(motion->vertices(t));
    r.velocities.push_back(motion->vertex_velocities(t));
    r.accelerations.push_back(motion->vertex_accelerations(t));
  }
  return r;
}

std::string json_matrix(const Eigen::MatrixXd& m) {
  std::ostringstream s;
  s.precision(17);
  s << '[';
  for (int i = 0; i < m.rows(); ++i) {
    s << (i ? ",[" : "[");
    for (int j = 0; j < m.cols(); ++j) s << (j ? "," : "") << m(i, j);
    s << ']';
  }
  s << ']';
  return s.str();
}

std::string json_string(const std::string& in) {
  std::string out = "\"";
  for (char ch : in) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

Colour hex(unsigned rgb, double alpha = 1.0) {
  return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0, alpha};
}

// One panel per method: the input poses, frames every 1/8 and the vertex trails.
void draw_figure(Canvas& canvas, const Configuration& c, const std::vector<Run>& runs, double panel,
                 double top) {
  canvas.fill_rect(0, 0, canvas.width(), canvas.height(), {1, 1, 1});
  canvas.text({10, 22}, c.name, 16);
  canvas.text({10, 42}, c.caption, 13);
  canvas.text({10, 60},
              "input poses dark, frames every 1/8 light, vertex trails coloured (vertex 0 red, 1 "
              "green, 2 blue, 3 orange)",
              12);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  auto extend = [&](const Eigen::MatrixXd& p) {
    for (int j = 0; j < p.cols(); ++j) {
      const Pt q = project(p.col(j));
      xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
      ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
    }
  };
  for (const auto& p : c.poses) extend(p);
  for (const auto& r : runs)
    for (const auto& p : r.vertices) extend(p);
  const Colour trail_colours[] = {hex(0xd62728), hex(0x2ca02c), hex(0x1f77b4), hex(0xff7f0e)};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const double left = panel * double(k), margin = 12;
    const Axes axes = Axes::equal(left + margin, top + margin, panel - 2 * margin,
                                  panel - 2 * margin, xmin, xmax, ymin, ymax);
    canvas.text({left + panel / 2, top + panel + 20}, method_name(r.method), 15, 0.5);
    // A triangle as a filled polygon; a tetrahedron as its six projected edges.
    auto draw_pose = [&](const Eigen::MatrixXd& p, Colour stroke, Colour fill, double width) {
      std::vector<Pt> pts;
      for (int j = 0; j < p.cols(); ++j) {
        const Pt q = project(p.col(j));
        pts.push_back(axes(q.x, q.y));
      }
      if (pts.size() == 3) {
        canvas.polygon(pts, stroke, fill, width);
        return;
      }
      for (std::size_t a = 0; a < pts.size(); ++a)
        for (std::size_t b = a + 1; b < pts.size(); ++b) canvas.line(pts[a], pts[b], stroke, width);
    };
    for (std::size_t i = 0; i < c.poses.size(); ++i)
      if (r.method == Method::kUamMid || i != 1)
        draw_pose(c.poses[i], hex(0x333333), hex(0x888888), 1.5);
    if (!r.exists) {
      canvas.text({left + panel / 2, top + panel / 2}, "no motion: " + r.reason, 13, 0.5);
      continue;
    }
    const std::size_t n = r.vertices.size();
    for (std::size_t i = 0; i < n; i += std::max<std::size_t>(1, (n - 1) / 8))
      draw_pose(r.vertices[i], hex(0x6a5acd, 0.5), hex(0xb0a8f0, 0.5), 0.8);
    for (int v = 0; v < r.vertices[0].cols(); ++v) {
      std::vector<Pt> trail;
      for (const auto& p : r.vertices) {
        const Pt q = project(p.col(v));
        trail.push_back(axes(q.x, q.y));
      }
      canvas.polyline(trail, trail_colours[v % 4], 1.8);
    }
  }
}

}  // namespace

int run_demo(const DemoOptions& options, std::ostream& out, std::ostream& err) {
  const std::vector<Configuration> cs = configurations();
  const Method methods[] = {Method::kSam, Method::kUamRest, Method::kUamMid};
  std::ostringstream csv, summary;
  csv.precision(17);
  csv << "configuration,method,t,vertex,x,y,z,vx,vy,vz,ax,ay,az\n";
  summary << "{\"configurations\":[";
  std::string error;
  int index = 0;
  for (const Configuration& c : cs) {
    out << "[" << ++index << "/" << cs.size() << "] " << c.name << "\n";
    std::vector<Run> runs;
    for (Method m : methods)
      runs.push_back(c.dim == 2 ? run_method<2>(c, m, options.frames)
                                : run_method<3>(c, m, options.frames));
    summary << (index > 1 ? "," : "") << "{\"name\":" << json_string(c.name)
            << ",\"caption\":" << json_string(c.caption) << ",\"dim\":" << c.dim
            << ",\"motions\":[";
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Run& r = runs[k];
      summary << (k ? "," : "") << "{\"method\":\"" << method_name(r.method)
              << "\",\"exists\":" << (r.exists ? "true" : "false");
      if (!r.exists) {
        summary << ",\"reason\":\"" << r.reason << "\",\"message\":" << json_string(r.message)
                << "}";
        out << "    " << method_name(r.method) << ": no motion (" << r.reason << ")\n";
        continue;
      }
      std::ostringstream nums;
      nums.precision(3);
      nums << std::scientific << r.boundary_error << ", constancy " << r.constancy_error;
      out << "    " << method_name(r.method) << ": boundary error " << nums.str() << "\n";
      summary.precision(17);
      summary << ",\"boundary_error\":" << r.boundary_error
              << ",\"constancy_error\":" << r.constancy_error
              << ",\"local_acceleration\":" << json_matrix(r.k)
              << ",\"initial_velocity\":" << json_matrix(r.v) << "}";
      for (std::size_t i = 0; i < r.times.size(); ++i)
        for (int v = 0; v < r.vertices[i].cols(); ++v) {
          csv << c.name << ',' << method_name(r.method) << ',' << r.times[i] << ',' << v;
          for (const auto* m : {&r.vertices[i], &r.velocities[i], &r.accelerations[i]})
            for (int d = 0; d < 3; ++d) {
              csv << ',';
              if (d < m->rows()) csv << (*m)(d, v);
            }
          csv << '\n';
        }
    }
    summary << "]}";
    const double panel = 360, top = 70;
    Canvas canvas(panel * 3, panel + top + 30);
    draw_figure(canvas, c, runs, panel, top);
    if (!canvas.save(options.out_dir + "/figures/" + c.name, &error)) {
      err << "uam demo: " << error << "\n";
      return exit_code::kIoError;
    }
  }
  summary << "]}\n";
  if (!write_file_atomically(options.out_dir + "/trajectories.csv", csv.str(), &error) ||
      !write_file_atomically(options.out_dir + "/summary.json", summary.str(), &error)) {
    err << "uam demo: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "results: " << options.out_dir << "/summary.json, " << options.out_dir
      << "/trajectories.csv; figures: " << options.out_dir << "/figures/*.png, *.svg\n";
  return 0;
}

}  // namespace uam
