#include "experiments/figures.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>

#include "analysis/measures.hpp"
#include "analysis/named_configurations.hpp"
#include "comparison/catalog.hpp"
#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "plotting/motion_drawing.hpp"
#include "testing/sampling.hpp"

namespace uam {
namespace {

using Motion2 = std::shared_ptr<const AnyMotion<2>>;
constexpr double kPanel = 360;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Figure {
  std::string name, title;
  std::vector<std::string> caption;  // lines
};

// One motion to draw in a panel.
template <int D>
struct Layer {
  std::shared_ptr<const AnyMotion<D>> motion;
  Colour colour;
  DrawStyle style;
};

// A panel: layers over the same view box, key poses bold, a title above.
template <int D>
void panel(Canvas& c, double left, double top, double w, double h, const std::string& title,
           const std::vector<Layer<D>>& layers, const std::vector<Vertices<D>>& keys,
           const std::array<double, 4>* box_in = nullptr,
           const std::vector<std::string>& labels = {}) {
  std::vector<const AnyMotion<D>*> ms;
  for (const auto& l : layers) ms.push_back(l.motion.get());
  const auto box = box_in ? *box_in : view_bounds<D>(ms, keys);
  const Axes ax = Axes::equal(left, top + 20, w, h - 20, box[0], box[1], box[2], box[3]);
  c.stroke_rect(left - 4, top, w + 8, h + 6, colours::kLightGrey, 1.0);
  c.text({left + w / 2, top + 15}, title, 13, 0.5);
  for (const auto& l : layers) draw_motion<D>(c, ax, *l.motion, l.colour, l.style);
  const char* names[] = {"P0", "Pm", "P1", "P3", "P4"};
  for (std::size_t i = 0; i < keys.size(); ++i)
    draw_pose<D>(c, ax, keys[i], colours::kBlack,
                 i < labels.size()            ? labels[i]
                 : keys.size() == 2 && i == 1 ? std::string("P1")
                                              : std::string(names[std::min<std::size_t>(i, 4)]),
                 1.8);
}

// Caption lines wrapped at spaces to the canvas width (11.5 px sans: ~6.2 px per character).
std::vector<std::string> wrapped(const std::vector<std::string>& lines, double width) {
  const std::size_t max_chars = static_cast<std::size_t>((width - 28) / 6.2);
  std::vector<std::string> out;
  for (std::string rest : lines) {
    while (rest.size() > max_chars) {
      std::size_t cut = rest.rfind(' ', max_chars);
      if (cut == std::string::npos || cut == 0) cut = max_chars;
      out.push_back(rest.substr(0, cut));
      rest = rest.substr(cut + (rest[cut] == ' ' ? 1 : 0));
    }
    out.push_back(rest);
  }
  return out;
}

bool finish(Canvas& c, const Figure& f, const std::string& dir, std::string* error) {
  c.text({14, 26}, f.title, 15);
  const std::vector<std::string> lines = wrapped(f.caption, c.width());
  double y = c.height() - 14.0 * static_cast<double>(lines.size()) - 4;
  for (const auto& line : lines) {
    c.text({14, y}, line, 11.5, 0.0, {0.2, 0.2, 0.2});
    y += 14;
  }
  return c.save(dir + "/" + f.name, error);
}

Motion2 must(const std::string& method, const std::vector<Vertices<2>>& poses) {
  auto m = make_motion<2>(method, poses);
  if (!m) throw std::runtime_error(method + ": " + m.failure().message);
  return *m;
}

double total_arc(const MotionMeasures& m) {
  double a = 0;
  for (const auto& v : m.vertices) a += v.arc_length;
  return a;
}

const NamedConfiguration<2>& config(const std::string& name) {
  for (const auto& c : named_configurations_2d())
    if (c.name == name) return c;
  throw std::runtime_error("no configuration " + name);
}

DrawStyle style(int snapshots, bool dashed = false) {
  DrawStyle s;
  s.snapshots = snapshots;
  s.dashed = dashed;
  return s;
}

using FigureFn = std::function<bool(const std::string& dir, Figure* f, std::string* error)>;

bool uam_from_rest(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = config("turn-and-stretch");
  const auto m = must("uam-rest", {c.p0, c.p1});
  DrawStyle s = style(7);
  s.velocities = true;
  s.vector_scale = 0.12;
  Canvas canvas(kPanel + 240, kPanel + 130);
  panel<2>(canvas, 120, 40, kPanel, kPanel, "uam-rest", {{m, colours::kRed, s}}, {c.p0, c.p1});
  const MotionState<2> s0 = world_state<2>(*m, 0.0);
  f->caption = {
      "A(t) = cosh(t arccosh G1): A'(0) = 0, so every vertex starts at rest",
      "(green: vertex velocities at 7 times). |vertex speed| at t = 0: " +
          fmt("%.1e", vertices_of<2>(s0.velocity).colwise().norm().maxCoeff()) + "; at t = 1: " +
          fmt("%.3g",
              vertices_of<2>(world_state<2>(*m, 1.0).velocity).colwise().norm().maxCoeff())};
  return finish(canvas, *f, dir, error);
}

bool sam_is_uam_at_midpoint(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = config("turn-and-stretch");
  const auto sam = must("sam", {c.p0, c.p1});
  const Vertices<2> mid = vertices_of<2>(sam->pose(0.5));
  const auto uam = must("uam-mid", {c.p0, mid, c.p1});
  double diff = 0;
  for (int i = 0; i <= 100; ++i)
    diff = std::max(diff, (sam->pose(i / 100.0) - uam->pose(i / 100.0)).cwiseAbs().maxCoeff());
  Canvas canvas(kPanel + 240, kPanel + 130);
  panel<2>(canvas, 120, 40, kPanel, kPanel, "sam (blue) and uam-mid through SAM(1/2) (red, dashed)",
           {{sam, colours::kBlue, style(6)}, {uam, colours::kRed, style(6, true)}},
           {c.p0, mid, c.p1});
  const MotionMeasures mu = measure_motion<2>(*uam);
  f->caption = {"The UAM through the SAM's own midpoint is that SAM: largest difference over t: " +
                    fmt("%.1e", diff) + ";",
                "its local acceleration is constant (K = L^2, worst deviation " +
                    fmt("%.1e", mu.accel_deviation_max) +
                    ") and it is steady (|W'| <= " + fmt("%.1e", mu.unsteadiness_max) + ")."};
  return finish(canvas, *f, dir, error);
}

bool two_panels(const std::string& dir, Figure* f, std::string* error, const std::string& a,
                const std::string& b, const std::string& configuration,
                const std::function<std::vector<std::string>(const MotionMeasures&,
                                                             const MotionMeasures&)>& caption) {
  const auto& c = config(configuration);
  auto poses = [&](const std::string& m) { return poses_for_method<2>(m, c); };
  const auto ma = must(a, poses(a)), mb = must(b, poses(b));
  const auto box = view_bounds<2>({ma.get(), mb.get()}, {c.p0, c.pm, c.p1});
  Canvas canvas(2 * kPanel + 70, kPanel + 120);
  panel<2>(canvas, 20, 40, kPanel, kPanel, a, {{ma, colours::kBlue, style(7)}}, poses(a), &box);
  panel<2>(canvas, kPanel + 50, 40, kPanel, kPanel, b, {{mb, colours::kRed, style(7)}}, poses(b),
           &box);
  f->caption = caption(measure_motion<2>(*ma), measure_motion<2>(*mb));
  return finish(canvas, *f, dir, error);
}

bool sam_vs_uam(const std::string& dir, Figure* f, std::string* error) {
  return two_panels(
      dir, f, error, "sam", "uam-mid", "turn-and-stretch",
      [](const MotionMeasures& s, const MotionMeasures& u) {
        return std::vector<std::string>{
            "The intermediate pose gives the UAM freedom the SAM lacks: it reaches "
            "Pm at t = 1/2 at the cost of",
            "unsteadiness (integral |W'|: SAM " + fmt("%.1e", s.unsteadiness_integral) + ", UAM " +
                fmt("%.3g", u.unsteadiness_integral) + "), both with constant local acceleration."};
      });
}

bool bisam_vs_uam(const std::string& dir, Figure* f, std::string* error) {
  return two_panels(
      dir, f, error, "bisam", "uam-mid", "turn-and-stretch",
      [](const MotionMeasures& b, const MotionMeasures& u) {
        return std::vector<std::string>{
            "Both interpolate three poses; the UAM has constant local acceleration (worst "
            "deviation " +
                fmt("%.1e", u.accel_deviation_max) + "), the biSAM does not (" +
                fmt("%.3g", b.accel_deviation_max) + ").",
            "Summed vertex arc length: biSAM " + fmt("%.4g", total_arc(b)) + ", UAM " +
                fmt("%.4g", total_arc(u)) + "."};
      });
}

bool rest_vs_mid(const std::string& dir, Figure* f, std::string* error) {
  return two_panels(dir, f, error, "uam-rest", "uam-mid", "turn-and-stretch",
                    [](const MotionMeasures& r, const MotionMeasures& m) {
                      return std::vector<std::string>{
                          "Left: from rest through two poses (thesis case 1); right: through an "
                          "intermediate pose at t = 1/2 (case 2).",
                          "Peak vertex speed: " + fmt("%.3g", r.vertices[0].peak_speed) + " / " +
                              fmt("%.3g", m.vertices[0].peak_speed) + " (vertex 0)."};
                    });
}

bool footprint(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = config("turn-and-stretch");
  const auto sam = must("sam", {c.p0, c.p1}), rest = must("uam-rest", {c.p0, c.p1});
  DrawStyle s = style(2);
  Canvas canvas(kPanel + 240, kPanel + 130);
  panel<2>(canvas, 120, 40, kPanel, kPanel, "vertex trails: sam (blue), uam-rest (red)",
           {{sam, colours::kBlue, s}, {rest, colours::kRed, s}}, {c.p0, c.p1});
  const double a = total_arc(measure_motion<2>(*sam)), b = total_arc(measure_motion<2>(*rest));
  f->caption = {
      "The UAM from rest leaves a smaller footprint than the SAM: summed vertex arc "
      "length " +
      fmt("%.4g", b) + " against " + fmt("%.4g", a) + " (" + fmt("%.0f", 100 * (1 - b / a)) +
      "% shorter)."};
  return finish(canvas, *f, dir, error);
}

bool flips(const std::string& dir, Figure* f, std::string* error) {
  Vertices<2> p0;
  p0 << -0.5, 0.5, 0.0, -0.3, -0.3, 0.6;
  const double delta = 0.05, pi = std::numbers::pi;
  Eigen::Matrix2d half;
  half << -1, 0, 0, -1;
  const Vertices<2> pm = (1 + delta) * half * p0, p1 = half * pm / (1 + delta);
  const auto m = must("uam-mid", {p0, pm, p1});
  Canvas canvas(2 * kPanel + 70, kPanel + 120);
  panel<2>(canvas, 20, 40, kPanel, kPanel, "uam-mid through half turns",
           {{m, colours::kRed, style(9)}}, {p0, pm}, nullptr, {"P0 = P1", "Pm"});
  // Signed area over t.
  const MotionMeasures mm = measure_motion<2>(*m, 400);
  const Axes ax(kPanel + 110, 70, kPanel - 60, kPanel - 80, 0, 1, -0.05, 0.6);
  std::vector<Pt> area;
  for (int i = 0; i <= 400; ++i) {
    const double t = i / 400.0;
    const Hom<2> fr = m->pose(t);
    area.push_back(ax(t, fr.topLeftCorner<2, 2>().determinant() / 2));
  }
  canvas.line(ax(0, 0), ax(1, 0), colours::kGrey, 1.0, true);
  canvas.polyline(area, colours::kRed, 1.8);
  ax.draw_frame(canvas, "t", "signed area");
  canvas.text({kPanel + 110 + (kPanel - 60) / 2, 62}, "signed area of the pose", 13, 0.5);
  (void)pi;
  f->caption = {
      "Thesis fig. 3.16: each pose a half turn of the previous, the middle one grown by " +
          fmt("%.2f", delta) + ", so c = -I / (1 + delta) sits just off the branch point -1.",
      "The UAM flips the triangle through a point instead of turning it: the area touches "
      "zero " +
          std::to_string(mm.volume_zero_touches) + " times (measured) and never changes sign (" +
          std::to_string(mm.volume_sign_changes) + " sign changes)."};
  return finish(canvas, *f, dir, error);
}

bool cusp(const std::string& dir, Figure* f, std::string* error) {
  // The first generic configuration (sampler seed 3) whose uam-mid has a cusp.
  sampling::ConfigurationSampler<2> sampler(3);
  for (int i = 0; i < 2000; ++i) {
    const auto c = sampler.sample(sampling::Regime::kGeneric);
    const auto m = make_motion<2>("uam-mid", {c.p0, c.pm, c.p1});
    if (!m) continue;
    const MotionMeasures mm = measure_motion<2>(**m, 400);
    int vertex = -1;
    for (int k = 0; k < 3; ++k)
      if (mm.vertices[k].cusps > 0) vertex = k;
    if (vertex < 0) continue;
    Canvas canvas(kPanel + 240, kPanel + 130);
    const auto box = view_bounds<2>({m->get()}, {c.p0, c.pm, c.p1});
    panel<2>(canvas, 120, 40, kPanel, kPanel, "uam-mid with a cusp",
             {{*m, colours::kRed, style(5)}}, {c.p0, c.pm, c.p1}, &box);
    const Axes ax = Axes::equal(120, 60, kPanel, kPanel - 20, box[0], box[1], box[2], box[3]);
    const double tc = mm.vertices[vertex].cusp_times[0];
    const Eigen::Vector2d at = vertices_of<2>((*m)->pose(tc)).col(vertex);
    canvas.circle(ax(at.x(), at.y()), 7, {0, 0, 0, 0.25});
    canvas.circle(ax(at.x(), at.y()), 3, colours::kBlack);
    f->caption = {"Thesis fig. 3.17: the speed of vertex " + std::to_string(vertex) +
                      " passes through zero at t = " + fmt("%.3f", tc) +
                      " (circled): its trail turns back in a cusp.",
                  "Configuration: the first generic sample (seed 3) whose uam-mid has one; found "
                  "at sample " +
                      std::to_string(i) + "."};
    return finish(canvas, *f, dir, error);
  }
  *error = "no configuration with a cusp found";
  return false;
}

bool vectors(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = config("turn-and-stretch");
  const auto m = must("uam-mid", {c.p0, c.pm, c.p1});
  DrawStyle v = style(6), a = style(6);
  v.velocities = true;
  v.vector_scale = 0.08;
  a.accelerations = true;
  a.vector_scale = 0.012;
  const auto box = view_bounds<2>({m.get()}, {c.p0, c.pm, c.p1});
  Canvas canvas(2 * kPanel + 70, kPanel + 120);
  panel<2>(canvas, 20, 40, kPanel, kPanel, "vertex trails and velocities", {{m, colours::kBlue, v}},
           {c.p0, c.pm, c.p1}, &box);
  panel<2>(canvas, kPanel + 50, 40, kPanel, kPanel, "accelerations at the vertices",
           {{m, colours::kBlue, a}}, {c.p0, c.pm, c.p1}, &box);
  f->caption = {
      "Thesis figs. 4.3 and 4.4: the vertex trails of a UAM (sampled at 400 times), its "
      "vertex velocities (green, x0.08) and accelerations (red, x0.012)",
      "at 6 times. The accelerations are A(t) K applied to the vertices: constant in the "
      "local frame, not in the world."};
  return finish(canvas, *f, dir, error);
}

bool polyuam_s(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = config("s-curve");
  const auto m = must("polyuam", c.sequence);
  const auto u0 = must("uam-mid", {c.sequence[0], c.sequence[1], c.sequence[2]});
  const auto u1 = must("uam-mid", {c.sequence[1], c.sequence[2], c.sequence[3]});
  DrawStyle faint = style(1, true);
  Canvas canvas(kPanel + 240, kPanel + 130);
  panel<2>(canvas, 120, 40, kPanel, kPanel, "polyuam through four triangles",
           {{u0, {0.6, 0.6, 0.6}, faint},
            {u1, {0.6, 0.6, 0.6}, faint},
            {m, colours::kPurple, style(10)}},
           c.sequence, nullptr, {"T0", "T1", "T2", "T3"});
  const MotionMeasures mm = measure_motion<2>(*m);
  f->caption = {
      "Thesis fig. 6.2: the UAMs through (T0, T1, T2) and (T1, T2, T3) (grey, dashed), "
      "blended linearly on the middle third;",
      "the first and last thirds are UAMs, the middle is not (local acceleration varies by " +
          fmt("%.3g", mm.accel_deviation_max) + " over the motion)."};
  return finish(canvas, *f, dir, error);
}

bool side_by_side_3d(const std::string& dir, Figure* f, std::string* error) {
  const auto& c = named_configurations_3d().front();
  std::vector<std::shared_ptr<const AnyMotion<3>>> ms;
  for (const std::string name : {"sam", "uam-rest", "uam-mid"}) {
    auto m = make_motion<3>(name, poses_for_method<3>(name, c));
    if (!m) {
      *error = name + ": " + m.failure().message;
      return false;
    }
    ms.push_back(*m);
  }
  const auto box = view_bounds<3>({ms[0].get(), ms[1].get(), ms[2].get()}, {c.p0, c.pm, c.p1});
  Canvas canvas(3 * kPanel + 100, kPanel + 120);
  const char* names[] = {"sam", "uam-rest", "uam-mid"};
  for (int k = 0; k < 3; ++k) {
    std::vector<Vertices<3>> keys =
        k == 2 ? std::vector<Vertices<3>>{c.p0, c.pm, c.p1} : std::vector<Vertices<3>>{c.p0, c.p1};
    panel<3>(canvas, 20 + k * (kPanel + 30), 40, kPanel, kPanel, names[k],
             {{ms[k], colours::series(k), style(6)}}, keys, &box);
  }
  f->caption = {
      "3D, drawn in an oblique view (35 degrees about z, tilted 25 degrees): " + c.description +
          ".",
      "The SAM is the screw-like steady motion; the UAMs accelerate (from rest, or through "
      "the tipped intermediate pose)."};
  return finish(canvas, *f, dir, error);
}

struct Entry {
  std::string name, title;
  FigureFn fn;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {"fig-3.4-uam-from-rest", "UAM with zero initial velocity (thesis fig. 3.4)", uam_from_rest},
      {"fig-3.7-sam-is-uam-at-its-midpoint",
       "SAM = UAM through the SAM's midpoint (thesis fig. 3.7)", sam_is_uam_at_midpoint},
      {"fig-3.8-sam-vs-uam", "SAM and UAM (thesis fig. 3.8)", sam_vs_uam},
      {"fig-3.11-bisam-vs-uam", "biSAM and UAM with vertex trails (thesis fig. 3.11)",
       bisam_vs_uam},
      {"fig-3.14-uam-rest-and-uam-mid",
       "UAM from rest and UAM through an intermediate pose (thesis fig. 3.14)", rest_vs_mid},
      {"fig-3.15-footprint", "Trajectories of the UAM from rest and the SAM (thesis fig. 3.15)",
       footprint},
      {"fig-3.16-uam-flips", "UAM flips (thesis fig. 3.16)", flips},
      {"fig-3.17-cusp", "A cusp in a UAM trajectory (thesis fig. 3.17)", cusp},
      {"fig-4.3-4.4-trails-and-vectors",
       "Vertex trails, velocity and acceleration vectors (thesis figs. 4.3, 4.4)", vectors},
      {"fig-6.2-polyuam", "Two UAMs blended into a polyUAM (thesis fig. 6.2)", polyuam_s},
      {"sam-and-uam-3d", "SAM and UAMs of a tetrahedron, side by side", side_by_side_3d},
  };
  return e;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> figure_list() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& e : entries()) v.emplace_back(e.name, e.title);
  return v;
}

int run_figures(const FigureOptions& o, std::ostream& out, std::ostream& err) {
  for (const auto& n : o.only) {
    bool known = false;
    for (const auto& e : entries()) known = known || e.name == n;
    if (!known) {
      err << "uam figure: unknown figure '" << n << "' (known:";
      for (const auto& e : entries()) err << ' ' << e.name;
      err << ")\n";
      return 2;
    }
  }
  nlohmann::json doc = nlohmann::json::array();
  int status = 0;
  for (const auto& e : entries()) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), e.name) == o.only.end())
      continue;
    Figure f{e.name, e.title, {}};
    std::string error;
    bool ok = false;
    try {
      ok = e.fn(o.out_dir, &f, &error);
    } catch (const std::exception& ex) {
      error = ex.what();
    }
    if (!ok) {
      err << "uam figure: " << e.name << ": " << error << "\n";
      status = std::max(status, error.rfind("write", 0) == 0 ? exit_code::kIoError : 1);
      continue;
    }
    out << o.out_dir << "/" << e.name << ".png  " << e.title << "\n";
    for (const auto& line : f.caption) out << "    " << line << "\n";
    doc.push_back({{"figure", e.name},
                   {"title", e.title},
                   {"caption", f.caption},
                   {"files", {e.name + ".png", e.name + ".svg"}}});
  }
  std::string error;
  if (!write_file_atomically(o.out_dir + "/figures.json", doc.dump(2) + "\n", &error)) {
    err << "uam figure: " << error << "\n";
    return exit_code::kIoError;
  }
  return status;
}

}  // namespace uam
