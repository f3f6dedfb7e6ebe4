#include "experiments/order_region.hpp"

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "solver/mittag_leffler.hpp"
#include "solver/order_n.hpp"
#include "solver/pose.hpp"

namespace uam {

namespace {

constexpr int kOrders = 4;
constexpr double kReMin = -25.0, kReMax = 8.0, kImMin = -10.0, kImMax = 10.0;

enum class Outcome { kPrincipal, kRealRoot, kNone };
constexpr int kOutcomes = 3;
const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kPrincipal:
      return "principal";
    case Outcome::kRealRoot:
      return "real-root-past-the-cut";
    case Outcome::kNone:
      return "none";
  }
  return "none";
}
Colour outcome_colour(Outcome o) {
  switch (o) {
    case Outcome::kPrincipal:
      return {0.62, 0.82, 0.94};
    case Outcome::kRealRoot:
      return colours::kOrange;
    case Outcome::kNone:
      return colours::kRed;
  }
  return colours::kRed;
}

// The poses of a cell: P0 a fixed triangle, P1 = Q W Q^T P0 + shift with W of eigenvalues
// (a +- i b) or (a, 1.2), Q a rotation by 0.6 rad: the solver's frames are not the map's axes.
std::array<Vertices<2>, 2> cell_poses(double a, double b) {
  Vertices<2> p0;
  p0 << 0.3, 1.4, 0.1, -0.2, 0.3, 1.5;
  Eigen::Matrix2d w;
  if (b == 0.0)
    w << a, 0.0, 0.0, 1.2;
  else
    w << a, -b, b, a;
  const Eigen::Matrix2d q = plane_rotation(0.6);
  Vertices<2> p1 = q * w * q.transpose() * p0;
  p1.colwise() += Eigen::Vector2d(0.7, -0.4);
  return {p0, p1};
}

struct Cell {
  double re, im;
  Outcome outcome;
  std::string reason;
};

}  // namespace

int run_order_region(const OrderRegionOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<std::vector<Cell>> cells(kOrders);
  nlohmann::json summary = {{"grid", {o.nx, o.ny}},
                            {"re", {kReMin, kReMax}},
                            {"im", {kImMin, kImMax}},
                            {"family", "header of experiments/order_region.hpp"}};
  bool agrees = true;
  std::ostringstream csv;
  csv << "order,re,im,outcome,reason\n";
  out << "order-n motions from rest over eigenvalues lambda, " << o.nx << " x " << o.ny
      << " cells:\n";
  for (int n = 1; n <= kOrders; ++n) {
    std::array<int, kOutcomes> counts{};
    // The boundary on the real axis: the largest Re lambda where the principal branch fails.
    double last_off_principal = -HUGE_VAL;
    for (int j = 0; j < o.ny; ++j) {
      // An odd ny puts the middle row on the real axis exactly.
      const double im = o.ny == 1 ? 0.0 : kImMin + (kImMax - kImMin) * j / (o.ny - 1);
      for (int i = 0; i < o.nx; ++i) {
        const double re = kReMin + (kReMax - kReMin) * (i + 0.5) / o.nx;
        const auto [p0, p1] = cell_poses(re, std::abs(im) < 1e-12 ? 0.0 : im);
        const auto motion = solve_order_n_rest<2>(n, p0, p1);
        Cell c{re, im, Outcome::kNone, motion ? "" : reason_name(motion.failure().reason)};
        if (motion) c.outcome = motion->principal() ? Outcome::kPrincipal : Outcome::kRealRoot;
        if (std::abs(im) < 1e-12 && c.outcome != Outcome::kPrincipal)
          last_off_principal = std::max(last_off_principal, re);
        ++counts[static_cast<std::size_t>(c.outcome)];
        csv << n << ',' << re << ',' << im << ',' << outcome_name(c.outcome) << ',' << c.reason
            << '\n';
        cells[n - 1].push_back(c);
      }
    }
    const double cut = mittag_leffler::first_critical_point(n).value;
    const double cell = (kReMax - kReMin) / o.nx;
    // The last failing cell centre lies within one cell left of lambda_c (or there is none,
    // when lambda_c is left of the grid).
    const bool ok = cut < kReMin ? last_off_principal == -HUGE_VAL
                                 : last_off_principal <= cut && last_off_principal > cut - cell;
    agrees = agrees && ok;
    nlohmann::json& entry = summary["orders"][std::to_string(n)];
    entry["lambda_c"] = cut;
    entry["boundary_on_grid"] = last_off_principal == -HUGE_VAL
                                    ? nlohmann::json(nullptr)
                                    : nlohmann::json(last_off_principal);
    entry["boundary_agrees"] = ok;
    out << "  n = " << n << ": lambda_c = " << cut << ", last real cell off the principal branch "
        << last_off_principal << (ok ? " (agrees)" : " (DISAGREES)") << ";";
    for (int k = 0; k < kOutcomes; ++k) {
      entry["counts"][outcome_name(static_cast<Outcome>(k))] = counts[static_cast<std::size_t>(k)];
      out << " " << outcome_name(static_cast<Outcome>(k)) << " "
          << counts[static_cast<std::size_t>(k)];
    }
    out << "\n";
  }

  // Four panels over the eigenvalue plane, the real axis drawn three cells thick so that its
  // outcomes show.
  const double pw = 330, ph = 200, left = 60, top = 50, gap = 60;
  Canvas canvas(left + 2 * pw + gap + 40, top + 2 * (ph + gap) + 40);
  canvas.text({left, 24},
              "Order-n motions from rest, A(t) = F_n(t^n M): eigenvalues lambda of G1 where a real "
              "M is found",
              13);
  for (int n = 1; n <= kOrders; ++n) {
    const double x0 = left + ((n - 1) % 2) * (pw + gap), y0 = top + ((n - 1) / 2) * (ph + gap);
    const Axes ax(x0, y0, pw, ph, kReMin, kReMax, kImMin, kImMax);
    const double cw = (kReMax - kReMin) / o.nx, ch = o.ny > 1 ? (kImMax - kImMin) / (o.ny - 1) : 1;
    for (const Cell& c : cells[n - 1]) {
      const double half = std::abs(c.im) < 1e-12 ? 1.5 * ch : 0.5 * ch;
      const Pt a = ax(c.re - cw / 2, std::min(kImMax, c.im + half)),
               b = ax(c.re + cw / 2, std::max(kImMin, c.im - half));
      canvas.fill_rect(a.x, a.y, b.x - a.x + 0.3, b.y - a.y + 0.3, outcome_colour(c.outcome));
    }
    const double cut = mittag_leffler::first_critical_point(n).value;
    if (cut >= kReMin) {
      canvas.line(ax(kReMin, 0.0), ax(cut, 0.0), colours::kBlack, 1.0, true);
      canvas.circle(ax(cut, 0.0), 3.0, colours::kBlack);
      std::ostringstream label;
      label.precision(4);
      label << "lambda_c = " << cut;
      canvas.text({ax(cut, 0.0).x, ax(cut, 0.0).y - 8}, label.str(), 10, 0.5);
    }
    ax.draw_frame(canvas, "Re lambda", "Im lambda", 5);
    canvas.text({x0 + pw / 2, y0 - 6},
                "n = " + std::to_string(n) +
                    (n == 1   ? " (sam)"
                     : n == 2 ? " (uam-rest)"
                     : n == 3 ? " (jerk-rest)"
                              : ""),
                12, 0.5);
  }
  for (int k = 0; k < kOutcomes; ++k) {
    const double x = left + 170.0 * k, y = top + 2 * (ph + gap) + 10;
    canvas.fill_rect(x, y - 10, 14, 12, outcome_colour(static_cast<Outcome>(k)));
    canvas.text({x + 20, y}, outcome_name(static_cast<Outcome>(k)), 11);
  }
  std::string error;
  if (!write_file_atomically(o.out_dir + "/order-region.csv", csv.str(), &error) ||
      !write_file_atomically(o.out_dir + "/order-region.json", summary.dump(2) + "\n", &error) ||
      !canvas.save(o.out_dir + "/order-region", &error)) {
    err << "uam order-region: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "wrote " << o.out_dir << "/order-region.csv, .json, .png, .svg\n";
  return agrees ? 0 : 1;
}

}  // namespace uam
