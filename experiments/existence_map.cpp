#include "experiments/existence_map.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <random>
#include <sstream>
#include <stdexcept>

#include "analysis/existence_criteria.hpp"
#include "comparison/catalog.hpp"
#include "io/output.hpp"
#include "parallel/parallel_for.hpp"
#include "plotting/canvas.hpp"
#include "reference/least_squares.hpp"
#include "reference/matfun.hpp"
#include "reference/ode.hpp"
#include "solver/pose.hpp"
#include "solver/solve.hpp"
#include "testing/sampling.hpp"

namespace uam {

// The Wilson score interval for k successes in n trials at 95% (z = 1.96).
std::pair<double, double> wilson_interval(std::int64_t k, std::int64_t n) {
  const double nn = static_cast<double>(n);
  const double z = 1.959963984540054, p = static_cast<double>(k) / nn, z2n = z * z / nn;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2n / (4.0 * nn)) / (1 + z2n);
  return {centre - half, centre + half};
}
namespace {

using json = nlohmann::json;
constexpr double kPi = std::numbers::pi;

// A reference confirms an existing SAM when the ODE, integrated from Eigen's log, reaches G1
// within this (relative to |G1|): RKF78 at 1e-13 leaves ~1e-12.
constexpr double kOdeConfirms = 1e-8;
// Bisection steps locating the boundary on an edge of the fine grid (2^-30 of a fine cell).
constexpr int kBoundaryBisections = 30;

// The unit triangle moved by [[e, t], [0, 1]]: vertices t, t + e_1, t + e_2.
Vertices<2> pose(const Eigen::Matrix2d& e, Eigen::Vector2d t) {
  Vertices<2> v;
  v.col(0) = t;
  v.col(1) = t + e.col(0);
  v.col(2) = t + e.col(1);
  return v;
}

const Vertices<2> kUnit = pose(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());

struct Slice {
  std::string name, description, xlabel, ylabel;
  double x0, x1, y0, y1;
  std::vector<std::string> methods;
  std::function<std::vector<Vertices<2>>(double, double)> poses;  // P0, Pm, P1
};

const std::vector<Slice>& slices() {
  static const std::vector<Slice> s = {
      {"turn-stretch",
       "G1 = R(theta) diag(s, 1) (and Pm = R(theta/2) at (0.75, 0.6)): where the turn and the "
       "stretch give G1 negative real eigenvalues",
       "rotation angle theta of G1 (rad)",
       "log2 s (stretch of G1)",
       -kPi,
       kPi,
       -3,
       3,
       {"sam", "uam-rest", "uam-mid", "bisam"},
       [](double x, double y) -> std::vector<Vertices<2>> {
         const Eigen::Matrix2d e1 =
             plane_rotation(x) * Eigen::Vector2d(std::exp2(y), 1).asDiagonal();
         return {kUnit, pose(plane_rotation(x / 2), {0.75, 0.6}), pose(e1, {1.5, 0.5})};
       }},
      {"shear-turn",
       "G1 = R(theta) [[1, h], [0, 1]] (and Pm = R(theta/2) [[1, h/2], [0, 1]] at (0.75, 0.6))",
       "rotation angle theta of G1 (rad)",
       "shear h of G1",
       -kPi,
       kPi,
       -3,
       3,
       {"sam", "uam-rest", "uam-mid", "bisam"},
       [](double x, double y) -> std::vector<Vertices<2>> {
         Eigen::Matrix2d shear, half;
         shear << 1, y, 0, 1;
         half << 1, y / 2, 0, 1;
         return {kUnit, pose(plane_rotation(x / 2) * half, {0.75, 0.6}),
                 pose(plane_rotation(x) * shear, {1.5, 0.5})};
       }},
      {"midpoint-turn-stretch",
       "P1 = P0 turned by pi/2 about (1.5, 0.5); the intermediate pose Pm = R(phi) diag(s, 1) "
       "at (0.75, 0.6)",
       "rotation angle phi of Pm (rad)",
       "log2 s (stretch of Pm)",
       -kPi,
       kPi,
       -3,
       3,
       {"uam-mid", "bisam"},
       [](double x, double y) -> std::vector<Vertices<2>> {
         const Eigen::Matrix2d em =
             plane_rotation(x) * Eigen::Vector2d(std::exp2(y), 1).asDiagonal();
         return {kUnit, pose(em, {0.75, 0.6}), pose(plane_rotation(kPi / 2), {1.5, 0.5})};
       }},
      {"uniform-scale",
       "P1 = P0 scaled by a about (1.5, 0.5): G1 = a I, a multiple of the identity; Pm = P0 "
       "scaled by 2^y about (0.75, 0.6), so that c = (1 + a) / 2^(y + 1) I. Below the principal "
       "region (G1 or c below -1) the spirals of another branch exist (docs/math.md, \"Every "
       "real UAM\")",
       "scale a of G1",
       "log2 of the scale of Pm",
       -4,
       3,
       -2,
       2,
       {"uam-rest", "uam-mid"},
       [](double x, double y) -> std::vector<Vertices<2>> {
         const Eigen::Vector2d c1(1.5, 0.5), cm(0.75, 0.6);
         const Eigen::Matrix2d a = x * Eigen::Matrix2d::Identity(),
                               m = std::exp2(y) * Eigen::Matrix2d::Identity();
         return {kUnit, pose(m, cm - m * cm), pose(a, c1 - a * c1)};
       }},
      {"midpoint-vertex",
       "P1 = P0 shifted by (3, 0); the intermediate pose has vertices (1.5, 0), (2.5, 0) and "
       "(x, y): its third vertex moves over the plane (degenerate on y = 0)",
       "x of the third vertex of Pm",
       "y of the third vertex of Pm",
       -1,
       5,
       -3,
       3,
       {"uam-mid", "bisam"},
       [](double x, double y) -> std::vector<Vertices<2>> {
         Vertices<2> pm;
         pm << 1.5, 2.5, x, 0, 0, y;
         return {kUnit, pm, pose(Eigen::Matrix2d::Identity(), {3, 0})};
       }},
  };
  return s;
}

std::vector<Vertices<2>> method_poses(const std::string& method,
                                      const std::vector<Vertices<2>>& p) {
  if (method == "sam" || method == "uam-rest") return {p[0], p[2]};
  return p;
}

// The solver's class: where it answers a motion off the principal branch (solve's fallback to
// the least-measure real UAM, solver/solve.hpp), kOtherBranch.
CellClass solver_class(const std::string& method, const std::vector<Vertices<2>>& poses) {
  const auto m = make_motion<2>(method, poses);
  if (m) {
    if (method == "uam-rest" || method == "uam-mid") {
      const auto principal =
          solve_principal<2>(method == "uam-rest" ? Method::kUamRest : Method::kUamMid, poses);
      if (!principal && principal.failure().reason == Reason::kNoRealSolution)
        return CellClass::kOtherBranch;
    }
    return CellClass::kExists;
  }
  return m.failure().reason == Reason::kDegeneratePose ? CellClass::kDegenerate
                                                       : CellClass::kNoRealSolution;
}

struct Cell {
  double x, y;
  CellClass solver, analytic, shown;
  double branch_distance;
  bool boundary, judged, agrees;
};

enum class Confirmation { kConfirmed, kInconclusive, kContradicted };

// An independent reference's verdict on one cell (none for bisam).
Confirmation confirm_cell(const std::string& method, const std::vector<Vertices<2>>& poses,
                          bool exists, std::string* note) {
  if (method == "sam") {
    std::vector<reference::DynamicMatrix> dyn(poses.begin(), poses.end());
    const auto m = reference::matfun_solve(Method::kSam, dyn);
    if (!m) {
      *note = std::string("matfun: ") + reason_name(m.failure().reason);
      // A declined answer (it missed its own poses) says nothing about existence.
      if (m.failure().reason == Reason::kIllConditioned) return Confirmation::kInconclusive;
      return exists ? Confirmation::kContradicted : Confirmation::kConfirmed;
    }
    if (!exists) {
      *note = "matfun found a real log";
      return Confirmation::kContradicted;
    }
    const Hom<2> l = m->theta.real();
    const auto a1 = reference::integrate_motion<2>(l * l, l, {1.0}, reference::OdeOptions{});
    const Hom<2> g1 = relative_motion<2>(*world_from_local<2>(poses[0], "P0"),
                                         *world_from_local<2>(poses[1], "P1"));
    const double misfit = (a1[0] - g1).norm() / g1.norm();
    *note = "odeint misfit " + std::to_string(misfit);
    return misfit < kOdeConfirms ? Confirmation::kConfirmed : Confirmation::kInconclusive;
  }
  const auto fit =
      reference::fit_motion<2>(method == "uam-rest" ? Method::kUamRest : Method::kUamMid, poses);
  *note = fit ? "ceres converged, misfit " + std::to_string(fit->misfit)
              : "ceres: " + fit.failure().message;
  if (fit) return exists ? Confirmation::kConfirmed : Confirmation::kContradicted;
  return exists ? Confirmation::kInconclusive : Confirmation::kConfirmed;
}

struct Segment {
  double x0, y0, x1, y1;
};

// The boundary of the criterion's classes: on a grid twice as fine as the map, each edge whose
// ends differ is bisected to the crossing; the crossings of a square are joined in pairs.
std::vector<Segment> boundary_segments(const Slice& s, const std::string& method, int nx, int ny) {
  const int fx = 2 * nx, fy = 2 * ny;
  const double dx = (s.x1 - s.x0) / fx, dy = (s.y1 - s.y0) / fy;
  auto cls = [&](double x, double y) {
    return analytic_existence(method, method_poses(method, s.poses(x, y))).cls;
  };
  std::vector<CellClass> grid((fx + 1) * (fy + 1));
  for (int j = 0; j <= fy; ++j)
    for (int i = 0; i <= fx; ++i) grid[j * (fx + 1) + i] = cls(s.x0 + i * dx, s.y0 + j * dy);
  auto crossing = [&](double xa, double ya, double xb, double yb, CellClass ca) {
    for (int k = 0; k < kBoundaryBisections; ++k) {
      const double xm = 0.5 * (xa + xb), ym = 0.5 * (ya + yb);
      if (cls(xm, ym) == ca)
        xa = xm, ya = ym;
      else
        xb = xm, yb = ym;
    }
    return std::pair<double, double>(0.5 * (xa + xb), 0.5 * (ya + yb));
  };
  std::vector<Segment> out;
  for (int j = 0; j < fy; ++j)
    for (int i = 0; i < fx; ++i) {
      const double x = s.x0 + i * dx, y = s.y0 + j * dy;
      const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      std::vector<std::pair<double, double>> pts;
      for (int e = 0; e < 4; ++e) {
        const auto* a = corner[e];
        const auto* b = corner[(e + 1) % 4];
        const CellClass ca = grid[(j + a[1]) * (fx + 1) + i + a[0]];
        const CellClass cb = grid[(j + b[1]) * (fx + 1) + i + b[0]];
        if (ca != cb)
          pts.push_back(crossing(x + a[0] * dx, y + a[1] * dy, x + b[0] * dx, y + b[1] * dy, ca));
      }
      for (std::size_t k = 0; k + 1 < pts.size(); k += 2)
        out.push_back({pts[k].first, pts[k].second, pts[k + 1].first, pts[k + 1].second});
    }
  return out;
}

Colour class_colour(CellClass c) {
  switch (c) {
    case CellClass::kExists:
      return {0.74, 0.89, 0.72};
    case CellClass::kNoRealSolution:
      return {0.96, 0.69, 0.66};
    case CellClass::kDegenerate:
      return {0.62, 0.62, 0.62};
    case CellClass::kNearBranchPoint:
      return {0.99, 0.85, 0.3};
    case CellClass::kOtherBranch:
      return {0.55, 0.75, 0.93};
  }
  return colours::kLightGrey;
}

struct MethodMap {
  std::string method;
  std::vector<Cell> cells;
  std::vector<Segment> boundary;
  std::vector<std::pair<int, Confirmation>> confirmed;  // cell index, verdict
  std::vector<std::string> notes;
  bool exact = true;
};

void draw_slice(const Slice& s, const std::vector<MethodMap>& maps, int nx, int ny,
                const std::string& stem, std::string* error, bool* ok) {
  const double panel = 300, gap = 70, left = 70, top = 50;
  const double w = left + static_cast<double>(maps.size()) * (panel + gap),
               h = top + panel * 0.8 + 120;
  Canvas c(w, h);
  c.text({left, 24},
         "existence map: " + s.name + "  (" + std::to_string(nx) + " x " + std::to_string(ny) +
             " cells; black: analytic boundary, docs/math.md)",
         14);
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const MethodMap& m = maps[k];
    const Axes ax(left + static_cast<double>(k) * (panel + gap), top + 10, panel, panel * 0.8, s.x0,
                  s.x1, s.y0, s.y1);
    const double cw = (s.x1 - s.x0) / nx, ch = (s.y1 - s.y0) / ny;
    for (const Cell& cell : m.cells) {
      const Pt a = ax(cell.x - cw / 2, cell.y + ch / 2), b = ax(cell.x + cw / 2, cell.y - ch / 2);
      c.fill_rect(a.x, a.y, b.x - a.x + 0.3, b.y - a.y + 0.3, class_colour(cell.shown));
    }
    for (const Segment& g : m.boundary)
      c.line(ax(g.x0, g.y0), ax(g.x1, g.y1), colours::kBlack, 1.2, !m.exact);
    for (const Cell& cell : m.cells)
      if (cell.judged && !cell.agrees) c.circle(ax(cell.x, cell.y), 2.0, colours::kBlack);
    for (const auto& [i, verdict] : m.confirmed) {
      const Pt p = ax(m.cells[i].x, m.cells[i].y);
      const Colour col = verdict == Confirmation::kConfirmed      ? colours::kBlue
                         : verdict == Confirmation::kInconclusive ? colours::kGrey
                                                                  : colours::kRed;
      c.circle(p, 3.2, colours::kBlack);
      c.circle(p, 2.3, col);
    }
    ax.draw_frame(c, s.xlabel, k == 0 ? s.ylabel : "");
    c.text({ax.left() + panel / 2, ax.top() - 6}, m.method + (m.exact ? "" : " (necessary only)"),
           13, 0.5);
  }
  // Legend.
  // Legend: the classes on one row, the reference marker on the next.
  double lx = left;
  const double ly = h - 36;
  for (CellClass cls : {CellClass::kExists, CellClass::kOtherBranch, CellClass::kNoRealSolution,
                        CellClass::kDegenerate, CellClass::kNearBranchPoint}) {
    c.fill_rect(lx, ly - 10, 14, 12, class_colour(cls));
    c.text({lx + 18, ly}, cell_class_name(cls), 11);
    lx += 130;
  }
  c.circle({left + 6, ly + 14}, 3.2, colours::kBlack);
  c.circle({left + 6, ly + 14}, 2.3, colours::kBlue);
  c.text({left + 14, ly + 18},
         "confirmed by a reference (Ceres / log + ODE); grey: inconclusive; another-branch: no "
         "principal motion, a real UAM on another branch",
         11);
  *ok = c.save(stem, error);
}

// "what: done / n" on err about once a second, or nothing when quiet (parallel_for's progress).
std::function<void(std::int64_t)> progress_lines(const std::string& what, std::int64_t n,
                                                 bool quiet, std::ostream& err) {
  if (quiet) return nullptr;
  return [&err, what, n](std::int64_t done) {
    err << what << ": " << done << " / " << n << "\n" << std::flush;
  };
}

}  // namespace

std::vector<std::pair<std::string, std::string>> map_slices() {
  std::vector<std::pair<std::string, std::string>> v;
  for (const auto& s : slices()) v.emplace_back(s.name, s.description);
  return v;
}

int run_map(const MapOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<const Slice*> chosen;
  for (const auto& name : o.slices) {
    const Slice* found = nullptr;
    for (const auto& s : slices())
      if (s.name == name) found = &s;
    if (!found) {
      err << "uam map: unknown slice '" << name << "' (known:";
      for (const auto& s : slices()) err << ' ' << s.name;
      err << ")\n";
      return 2;
    }
    chosen.push_back(found);
  }
  if (chosen.empty())
    for (const auto& s : slices()) chosen.push_back(&s);
  json summary = {{"grid", {o.nx, o.ny}},
                  {"near_branch_point", kNearBranchPoint},
                  {"seed", o.seed},
                  {"slices", json::array()}};
  // A shard maps the slices it owns, dealt round-robin in the order chosen.
  if (o.shard.sharded()) {
    if (o.shard.count > static_cast<std::int64_t>(chosen.size())) {
      err << "uam map: --shard " << o.shard.name() << ": " << chosen.size()
          << " slices to map, so at most " << chosen.size() << " shards\n";
      return 2;
    }
    json order = json::array();
    for (const Slice* s : chosen) order.push_back(s->name);
    summary["shard"] = {{"index", o.shard.index}, {"count", o.shard.count}, {"slice_order", order}};
    std::vector<const Slice*> owned;
    for (std::size_t k = 0; k < chosen.size(); ++k)
      if (o.shard.owns(static_cast<std::int64_t>(k))) owned.push_back(chosen[k]);
    chosen = owned;
  }
  bool failed = false;
  for (const Slice* s : chosen) {
    std::vector<MethodMap> maps;
    std::ostringstream csv;
    csv.precision(17);
    csv << "slice,method,x,y,class,solver,analytic,branch_distance,boundary,judged,agrees\n";
    json slice_json = {
        {"slice", s->name}, {"description", s->description}, {"methods", json::array()}};
    for (const std::string& method : s->methods) {
      MethodMap m;
      m.method = method;
      m.cells.resize(static_cast<std::size_t>(o.nx) * o.ny);
      const double cw = (s->x1 - s->x0) / o.nx, ch = (s->y1 - s->y0) / o.ny;
      parallel_for(
          o.ny, o.threads,
          [&](std::int64_t row, int) {
            const int j = static_cast<int>(row);
            for (int i = 0; i < o.nx; ++i) {
              Cell& c = m.cells[j * o.nx + i];
              c.x = s->x0 + (i + 0.5) * cw;
              c.y = s->y0 + (j + 0.5) * ch;
              const auto poses = method_poses(method, s->poses(c.x, c.y));
              const Criterion crit = analytic_existence(method, poses);
              c.solver = solver_class(method, poses);
              c.analytic = crit.cls;
              c.branch_distance = crit.branch_distance;
              c.boundary = false;
              for (double sx : {-0.5, 0.5})
                for (double sy : {-0.5, 0.5})
                  if (analytic_existence(
                          method, method_poses(method, s->poses(c.x + sx * cw, c.y + sy * ch)))
                          .cls != crit.cls)
                    c.boundary = true;
              const bool near = crit.branch_distance < kNearBranchPoint;
              c.shown = near ? CellClass::kNearBranchPoint : c.solver;
              // bisam's criterion is necessary only: judged where it says no.
              c.judged = !c.boundary && !near && (crit.exact || crit.cls != CellClass::kExists);
              c.agrees = c.solver == c.analytic;
              if (!crit.exact) m.exact = false;
            }
          },
          progress_lines("uam map " + s->name + " " + method + ": rows", o.ny, o.quiet, err));
      m.boundary = boundary_segments(*s, method, o.nx, o.ny);
      // A sample of judged cells, half where the solver finds a motion and half where not.
      if (method != "bisam") {
        std::mt19937_64 rng(o.seed);
        std::vector<int> yes, no;
        for (int i = 0; i < static_cast<int>(m.cells.size()); ++i)
          if (m.cells[i].judged && m.cells[i].solver != CellClass::kDegenerate)
            (m.cells[i].solver == CellClass::kExists || m.cells[i].solver == CellClass::kOtherBranch
                 ? yes
                 : no)
                .push_back(i);
        for (auto* pool : {&yes, &no}) {
          std::shuffle(pool->begin(), pool->end(), rng);
          const int take = std::min<int>(static_cast<int>(pool->size()),
                                         pool == &yes ? (o.confirm + 1) / 2 : o.confirm / 2);
          for (int k = 0; k < take; ++k) {
            const Cell& c = m.cells[(*pool)[k]];
            std::string note;
            const Confirmation v = confirm_cell(
                method, method_poses(method, s->poses(c.x, c.y)),
                c.solver == CellClass::kExists || c.solver == CellClass::kOtherBranch, &note);
            m.confirmed.emplace_back((*pool)[k], v);
            m.notes.push_back(note);
          }
        }
      }
      std::map<std::string, long> counts;
      long judged = 0, disagree = 0;
      json first_disagreements = json::array();
      for (const Cell& c : m.cells) {
        ++counts[cell_class_name(c.shown)];
        csv << s->name << ',' << method << ',' << c.x << ',' << c.y << ','
            << cell_class_name(c.shown) << ',' << cell_class_name(c.solver) << ','
            << cell_class_name(c.analytic) << ',' << c.branch_distance << ',' << c.boundary << ','
            << c.judged << ',' << c.agrees << '\n';
        if (!c.judged) continue;
        ++judged;
        if (!c.agrees) {
          ++disagree;
          if (first_disagreements.size() < 10)
            first_disagreements.push_back({{"x", c.x},
                                           {"y", c.y},
                                           {"solver", cell_class_name(c.solver)},
                                           {"analytic", cell_class_name(c.analytic)}});
        }
      }
      int confirmed = 0, inconclusive = 0, contradicted = 0;
      json refs = json::array();
      for (std::size_t k = 0; k < m.confirmed.size(); ++k) {
        const auto& [i, v] = m.confirmed[k];
        confirmed += v == Confirmation::kConfirmed;
        inconclusive += v == Confirmation::kInconclusive;
        contradicted += v == Confirmation::kContradicted;
        refs.push_back({{"x", m.cells[i].x},
                        {"y", m.cells[i].y},
                        {"solver", cell_class_name(m.cells[i].solver)},
                        {"verdict", v == Confirmation::kConfirmed      ? "confirmed"
                                    : v == Confirmation::kInconclusive ? "inconclusive"
                                                                       : "contradicted"},
                        {"reference", m.notes[k]}});
      }
      failed = failed || disagree > 0 || contradicted > 0;
      slice_json["methods"].push_back({{"method", method},
                                       {"criterion_exact", m.exact},
                                       {"classes", counts},
                                       {"judged_cells", judged},
                                       {"disagreements", disagree},
                                       {"first_disagreements", first_disagreements},
                                       {"boundary_segments", m.boundary.size()},
                                       {"references",
                                        {{"confirmed", confirmed},
                                         {"inconclusive", inconclusive},
                                         {"contradicted", contradicted},
                                         {"cells", refs}}}});
      char line[256];
      std::snprintf(line, sizeof line,
                    "%-22s %-9s exists %6ld  another branch %5ld  none %6ld  degenerate %5ld  "
                    "near-branch %4ld | judged %6ld, disagree %ld | references %d/%zu "
                    "confirmed, %d contradicted\n",
                    s->name.c_str(), method.c_str(), counts["exists"], counts["another-branch"],
                    counts["no-real-solution"], counts["degenerate"], counts["near-branch-point"],
                    judged, disagree, confirmed, m.confirmed.size(), contradicted);
      out << line << std::flush;
      maps.push_back(std::move(m));
    }
    std::string error;
    bool ok = write_file_atomically(o.out_dir + "/map-" + s->name + ".csv", csv.str(), &error);
    if (ok) draw_slice(*s, maps, o.nx, o.ny, o.out_dir + "/map-" + s->name, &error, &ok);
    if (!ok) {
      err << "uam map: " << error << "\n";
      return exit_code::kIoError;
    }
    summary["slices"].push_back(slice_json);
  }
  std::string error;
  if (!write_file_atomically(o.out_dir + "/map.json", summary.dump(2) + "\n", &error)) {
    err << "uam map: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "wrote " << o.out_dir << "/map-*.csv, map-*.png, map-*.svg, map.json"
      << (failed ? "; FAILED: a judged cell disagrees with the criterion or a reference "
                   "contradicts the solver\n"
                 : "\n");
  return failed ? 1 : 0;
}

int merge_map(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
              std::ostream& out, std::ostream& err) {
  json merged, order;
  std::map<std::string, std::pair<json, std::string>> by_name;  // slice -> (summary, shard dir)
  std::vector<std::string> paths;
  for (const std::string& dir : shard_dirs) paths.push_back(dir + "/map.json");
  const std::int64_t shards = read_every_shard(
      paths,
      [&](const json& doc, std::size_t k) {
        if (merged.is_null()) {
          order = doc["shard"]["slice_order"];
          merged = doc;
          merged.erase("shard");
          merged["slices"] = json::array();
        }
        if (doc["grid"] != merged["grid"] || doc["seed"] != merged["seed"] ||
            doc["near_branch_point"] != merged["near_branch_point"] ||
            doc["shard"]["slice_order"] != order)
          throw std::runtime_error("comes from another run (grid, seed or slices differ)");
        for (const json& slice : doc["slices"])
          by_name[slice["slice"].get<std::string>()] = {slice, shard_dirs[k]};
      },
      err);
  if (shards == 0) return exit_code::kBadInput;
  std::string error;
  bool failed = false;
  for (const json& name : order) {
    const auto it = by_name.find(name.get<std::string>());
    if (it == by_name.end()) {
      err << "uam merge: no shard holds slice " << name << "\n";
      return exit_code::kBadInput;
    }
    const auto& [slice, dir] = it->second;
    for (const json& m : slice["methods"])
      failed = failed || m["disagreements"].get<long>() > 0 ||
               m["references"]["contradicted"].get<long>() > 0;
    merged["slices"].push_back(slice);
    for (const char* ext : {".csv", ".png", ".svg"}) {
      const std::string file = "/map-" + it->first + ext;
      std::ifstream in(dir + file, std::ios::binary);
      std::ostringstream bytes;
      bytes << in.rdbuf();
      if (!in || !write_file_atomically(out_dir + file, bytes.str(), &error)) {
        err << "uam merge: " << (error.empty() ? dir + file + " cannot be read" : error) << "\n";
        return exit_code::kIoError;
      }
    }
  }
  if (!write_file_atomically(out_dir + "/map.json", merged.dump(2) + "\n", &error)) {
    err << "uam merge: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "merged " << shards << " map shards (" << order.size() << " slices); wrote " << out_dir
      << "/map-*.csv, map-*.png, map-*.svg, map.json"
      << (failed ? "; FAILED: a judged cell disagrees with the criterion or a reference "
                   "contradicts the solver\n"
                 : "\n");
  return failed ? 1 : 0;
}

// ---------------------------------------------------------------------------------------------
// Monte-Carlo existence frequencies.

std::vector<std::pair<std::string, std::string>> monte_carlo_distributions() {
  return {{"uniform-vertices",
           "every vertex of every pose uniform in [-1, 1]^D, independently (the poses of a pair "
           "or triple are unrelated)"},
          {"near-rigid",
           "P0 uniform as above; each next pose is the previous one moved by a uniformly random "
           "rotation (angle in [-pi, pi]), a stretch exp(0.3 N) per axis and a translation "
           "N(0, 1)"}};
}

namespace {

template <int D>
std::vector<Vertices<D>> draw_configuration(const std::string& dist, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  auto uniform_pose = [&] {
    Vertices<D> v;
    for (int i = 0; i < v.size(); ++i) v.data()[i] = u(rng);
    return v;
  };
  std::vector<Vertices<D>> p{uniform_pose()};
  for (int k = 1; k < 3; ++k) {
    if (dist == "uniform-vertices") {
      p.push_back(uniform_pose());
      continue;
    }
    sampling::ConfigurationSampler<D> s(static_cast<unsigned>(rng()));
    Lin<D> stretch = Lin<D>::Zero();
    for (int i = 0; i < D; ++i) stretch(i, i) = std::exp(0.3 * n(rng));
    Eigen::Matrix<double, D, 1> t;
    for (int i = 0; i < D; ++i) t(i) = n(rng);
    const Hom<D> g = sampling::affine<D>(s.rotation(s.uniform(-kPi, kPi)) * stretch, t);
    p.push_back(sampling::transformed<D>(g, p.back()));
  }
  return p;  // P0, Pm, P1 (sam, uam-rest: P0 and P1 = p[2])
}

// The configurations of a run, in chunks that are seeded on their own: a shard draws the chunks
// it owns, so N shards together draw what one run draws. Chunks of at most 2^22 configurations
// (a few seconds each), and at least 256 so that threads share the work evenly.
std::int64_t chunk_count(std::int64_t samples) {
  constexpr std::int64_t kMinChunks = 256, kMaxChunkSize = std::int64_t{1} << 22;
  return std::max(kMinChunks, (samples + kMaxChunkSize - 1) / kMaxChunkSize);
}

// Per method: configurations where a motion exists, has no real solution, or is degenerate.
struct MonteCarloCount {
  int dimension;
  std::string method;
  std::int64_t samples = 0, exists = 0, none = 0, degenerate = 0;
};

template <int D>
void monte_carlo(const MonteCarloOptions& o, const std::vector<std::string>& methods,
                 std::vector<MonteCarloCount>* counts, std::ostream& err) {
  const std::int64_t chunks = chunk_count(o.samples);
  const std::int64_t per_chunk = (o.samples + chunks - 1) / chunks;
  std::vector<std::int64_t> owned;
  for (std::int64_t c = 0; c < chunks; ++c)
    if (o.shard.owns(c)) owned.push_back(c);
  std::vector<std::vector<std::array<std::int64_t, 3>>> tally(
      owned.size(), std::vector<std::array<std::int64_t, 3>>(methods.size()));
  std::vector<std::int64_t> drawn(owned.size(), 0);
  parallel_for(
      static_cast<std::int64_t>(owned.size()), o.threads,
      [&](std::int64_t k, int) {
        const std::int64_t c = owned[k];
        std::mt19937_64 rng(o.seed * 1000003u + static_cast<unsigned>(c) * 7919u + D);
        const std::int64_t lo = c * per_chunk,
                           hi = std::min<std::int64_t>(o.samples, lo + per_chunk);
        drawn[k] = std::max<std::int64_t>(0, hi - lo);
        for (std::int64_t i = lo; i < hi; ++i) {
          const auto p = draw_configuration<D>(o.distribution, rng);
          for (std::size_t m = 0; m < methods.size(); ++m) {
            const std::vector<Vertices<D>> poses = methods[m] == "sam" || methods[m] == "uam-rest"
                                                       ? std::vector<Vertices<D>>{p[0], p[2]}
                                                       : p;
            const auto r = make_motion<D>(methods[m], poses);
            const int slot = r ? 0 : r.failure().reason == Reason::kDegeneratePose ? 2 : 1;
            ++tally[k][m][slot];
          }
        }
      },
      progress_lines("uam map --monte-carlo " + std::to_string(D) + "D: chunks",
                     static_cast<std::int64_t>(owned.size()), o.quiet, err));
  std::int64_t samples = 0;
  for (std::int64_t d : drawn) samples += d;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    MonteCarloCount count{D, methods[m], samples};
    for (const auto& t : tally)
      count.exists += t[m][0], count.none += t[m][1], count.degenerate += t[m][2];
    counts->push_back(count);
  }
}

// monte-carlo.csv and .json in out_dir, and a line per count on `out`: the fraction of
// non-degenerate configurations without a real solution, with its 95% Wilson interval.
int write_monte_carlo(const std::string& distribution, unsigned seed, const Shard& shard,
                      const std::vector<MonteCarloCount>& counts, const std::string& out_dir,
                      std::ostream& out, std::ostream& err) {
  json results = json::array();
  std::ostringstream csv;
  csv.precision(17);
  csv << "dimension,method,samples,exists,no_real_solution,degenerate,nonexistence_fraction,"
         "ci95_low,ci95_high\n";
  for (const MonteCarloCount& c : counts) {
    const std::int64_t valid = c.exists + c.none;
    const auto [lo, hi] = wilson_interval(c.none, std::max<std::int64_t>(1, valid));
    const double frac = valid ? static_cast<double>(c.none) / static_cast<double>(valid) : 0.0;
    results.push_back({{"dimension", c.dimension},
                       {"method", c.method},
                       {"samples", c.samples},
                       {"exists", c.exists},
                       {"no_real_solution", c.none},
                       {"degenerate", c.degenerate},
                       {"nonexistence_fraction", frac},
                       {"nonexistence_ci95", {lo, hi}}});
    csv << c.dimension << ',' << c.method << ',' << c.samples << ',' << c.exists << ',' << c.none
        << ',' << c.degenerate << ',' << frac << ',' << lo << ',' << hi << '\n';
    char line[200];
    std::snprintf(line, sizeof line,
                  "%dD %-9s no real solution in %6.3f%% of non-degenerate configurations "
                  "(95%% CI %.3f%% .. %.3f%%), degenerate %lld\n",
                  c.dimension, c.method.c_str(), 100 * frac, 100 * lo, 100 * hi,
                  static_cast<long long>(c.degenerate));
    out << line << std::flush;
  }
  json doc = {{"distribution", distribution},
              {"seed", seed},
              {"confidence", "95% Wilson score interval"},
              {"results", results}};
  if (shard.sharded()) doc["shard"] = {{"index", shard.index}, {"count", shard.count}};
  std::string error;
  if (!write_file_atomically(out_dir + "/monte-carlo.csv", csv.str(), &error) ||
      !write_file_atomically(out_dir + "/monte-carlo.json", doc.dump(2) + "\n", &error)) {
    err << "uam: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "wrote " << out_dir << "/monte-carlo.csv, monte-carlo.json\n";
  return 0;
}

}  // namespace

int run_monte_carlo(const MonteCarloOptions& o, std::ostream& out, std::ostream& err) {
  bool known = false;
  for (const auto& [name, _] : monte_carlo_distributions()) known = known || name == o.distribution;
  if (!known) {
    err << "uam map: unknown distribution '" << o.distribution << "' (known:";
    for (const auto& [name, _] : monte_carlo_distributions()) err << ' ' << name;
    err << ")\n";
    return 2;
  }
  if (o.shard.count > chunk_count(o.samples)) {
    err << "uam map: --shard " << o.shard.name() << ": " << o.samples << " configurations come in "
        << chunk_count(o.samples) << " chunks, so at most " << chunk_count(o.samples)
        << " shards\n";
    return 2;
  }
  const std::vector<std::string> methods = {"sam", "uam-rest", "uam-mid", "bisam"};
  out << "Monte-Carlo: " << o.samples << " configurations per dimension, distribution "
      << o.distribution << ", seed " << o.seed
      << (o.shard.sharded() ? ", shard " + o.shard.name() : std::string()) << "\n";
  std::vector<MonteCarloCount> counts;
  monte_carlo<2>(o, methods, &counts, err);
  monte_carlo<3>(o, methods, &counts, err);
  return write_monte_carlo(o.distribution, o.seed, o.shard, counts, o.out_dir, out, err);
}

int merge_monte_carlo(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                      std::ostream& out, std::ostream& err) {
  std::vector<MonteCarloCount> total;
  std::string distribution;
  unsigned seed = 0;
  std::vector<std::string> paths;
  for (const std::string& dir : shard_dirs) paths.push_back(dir + "/monte-carlo.json");
  const std::int64_t shards = read_every_shard(
      paths,
      [&](const json& doc, std::size_t) {
        const auto& results = doc["results"];
        if (total.empty()) {
          distribution = doc["distribution"].get<std::string>();
          seed = doc["seed"].get<unsigned>();
          for (const auto& r : results)
            total.push_back({r["dimension"].get<int>(), r["method"].get<std::string>()});
        }
        if (doc["distribution"] != distribution || doc["seed"] != seed ||
            results.size() != total.size())
          throw std::runtime_error("comes from another run (distribution, seed or methods differ)");
        for (std::size_t k = 0; k < total.size(); ++k) {
          const auto& r = results[k];
          if (r["dimension"] != total[k].dimension || r["method"] != total[k].method)
            throw std::runtime_error("lists other methods");
          total[k].samples += r["samples"].get<std::int64_t>();
          total[k].exists += r["exists"].get<std::int64_t>();
          total[k].none += r["no_real_solution"].get<std::int64_t>();
          total[k].degenerate += r["degenerate"].get<std::int64_t>();
        }
      },
      err);
  if (shards == 0) return exit_code::kBadInput;
  out << "Monte-Carlo: merged " << shards << " shards, distribution " << distribution << ", seed "
      << seed << "\n";
  return write_monte_carlo(distribution, seed, Shard{}, total, out_dir, out, err);
}

}  // namespace uam
