#include "experiments/key_time_map.hpp"

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <sstream>
#include <vector>

#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "reference/least_squares.hpp"
#include "solver/key_times.hpp"
#include "solver/pose.hpp"

namespace uam {

namespace {

// Which of the two found a UAM at a cell, and whether they found the same one (K and V within
// 1e-8 of their size, the acceptance bar of the Ceres comparison).
enum class Verdict { kBothAgree, kBothOtherBranch, kNewtonOnly, kCeresOnly, kNeither };
constexpr int kVerdicts = 5;
const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::kBothAgree:
      return "both-agree";
    case Verdict::kBothOtherBranch:
      return "both-other-branch";
    case Verdict::kNewtonOnly:
      return "newton-only";
    case Verdict::kCeresOnly:
      return "ceres-only";
    case Verdict::kNeither:
      return "neither";
  }
  return "?";
}
Colour verdict_colour(Verdict v) {
  switch (v) {
    case Verdict::kBothAgree:
      return colours::kGreen;
    case Verdict::kBothOtherBranch:
      return colours::kBlue;
    case Verdict::kNewtonOnly:
      return Colour{0.6, 0.85, 0.6};
    case Verdict::kCeresOnly:
      return colours::kRed;
    case Verdict::kNeither:
      return colours::kLightGrey;
  }
  return colours::kBlack;
}

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// The family of the header comment at theta (radians).
std::vector<Vertices<2>> family(double theta) {
  Vertices<2> p0;
  p0 << 0.0, 1.0, 0.2, 0.0, 0.0, 0.9;
  const Eigen::Matrix2d axis = rotation(std::numbers::pi / 6);
  auto stretch = [&](double f) {
    return Eigen::Matrix2d(axis * Eigen::Vector2d(f, 1.0).asDiagonal() * axis.transpose());
  };
  auto moved = [&](const Eigen::Matrix2d& m, const Eigen::Vector2d& shift) {
    Vertices<2> p = m * p0;
    p.colwise() += shift;
    return p;
  };
  return {p0, moved(rotation(theta / 2) * stretch(std::sqrt(1.3)), {1.0, 1.2}),
          moved(rotation(theta) * stretch(1.3), {2.0, 0.5})};
}

struct Cell {
  double tau, theta_degrees;
  Verdict verdict;
  std::string why;  // the Newton solve's reason where it found none
};

}  // namespace

int run_key_time_map(const KeyTimeMapOptions& o, std::ostream& out, std::ostream& err) {
  std::vector<Cell> cells;
  std::array<int, kVerdicts> counts{};
  for (int j = 0; j < o.ny; ++j) {
    const double degrees = 360.0 * (j + 0.5) / o.ny;
    const auto poses = family(degrees * std::numbers::pi / 180.0);
    for (int i = 0; i < o.nx; ++i) {
      const double tau = (i + 0.5) / o.nx;
      const auto newton = solve_uam_at_tau<2>(poses, tau);
      const auto fit = reference::fit_at_key_time<2>(poses, tau);
      Cell c{tau, degrees, Verdict::kNeither, newton ? "" : reason_name(newton.failure().reason)};
      if (newton && fit) {
        const Hom<2>&k = newton->local_acceleration(), &v = newton->initial_velocity();
        const double gap =
            std::max((fit->k - k).cwiseAbs().maxCoeff() / (1 + k.cwiseAbs().maxCoeff()),
                     (fit->v - v).cwiseAbs().maxCoeff() / (1 + v.cwiseAbs().maxCoeff()));
        c.verdict = gap <= 1e-8 ? Verdict::kBothAgree : Verdict::kBothOtherBranch;
      } else if (newton) {
        c.verdict = Verdict::kNewtonOnly;
      } else if (fit) {
        c.verdict = Verdict::kCeresOnly;
      }
      ++counts[static_cast<std::size_t>(c.verdict)];
      cells.push_back(c);
    }
  }

  std::ostringstream csv;
  csv << "tau,theta_degrees,verdict,newton_reason\n";
  for (const Cell& c : cells)
    csv << c.tau << ',' << c.theta_degrees << ',' << verdict_name(c.verdict) << ',' << c.why
        << '\n';
  nlohmann::json summary = {{"grid", {o.nx, o.ny}}, {"family", "header of key_time_map.hpp"}};
  out << "key-time map over (tau, theta), " << o.nx << " x " << o.ny << " cells:\n";
  for (int v = 0; v < kVerdicts; ++v) {
    summary["counts"][verdict_name(static_cast<Verdict>(v))] = counts[static_cast<std::size_t>(v)];
    out << "  " << verdict_name(static_cast<Verdict>(v)) << ": "
        << counts[static_cast<std::size_t>(v)] << "\n";
  }

  const double left = 70, top = 50, w = 520, h = 390;
  Canvas canvas(left + w + 220, top + h + 70);
  canvas.text({left, 24},
              "uam-mid at key times (0, tau, 1): where a UAM is found, by Newton (solver) and "
              "Ceres (reference)",
              13);
  const Axes ax(left, top, w, h, 0.0, 1.0, 0.0, 360.0);
  const double cw = 1.0 / o.nx, ch = 360.0 / o.ny;
  for (const Cell& c : cells) {
    const Pt a = ax(c.tau - cw / 2, c.theta_degrees + ch / 2),
             b = ax(c.tau + cw / 2, c.theta_degrees - ch / 2);
    canvas.fill_rect(a.x, a.y, b.x - a.x + 0.3, b.y - a.y + 0.3, verdict_colour(c.verdict));
  }
  ax.draw_frame(canvas, "tau = (t1 - t0) / (t2 - t0)", "theta (degrees)");
  for (int v = 0; v < kVerdicts; ++v) {
    const double y = top + 20 + 22 * v;
    canvas.fill_rect(left + w + 20, y - 10, 14, 12, verdict_colour(static_cast<Verdict>(v)));
    canvas.text({left + w + 40, y},
                std::string(verdict_name(static_cast<Verdict>(v))) + " (" +
                    std::to_string(counts[static_cast<std::size_t>(v)]) + ")",
                12);
  }
  std::string error;
  if (!write_file_atomically(o.out_dir + "/key-time-map.csv", csv.str(), &error) ||
      !write_file_atomically(o.out_dir + "/key-time-map.json", summary.dump(2) + "\n", &error) ||
      !canvas.save(o.out_dir + "/key-time-map", &error)) {
    err << "uam key-times: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "wrote " << o.out_dir << "/key-time-map.csv, .json, .png, .svg\n";
  return 0;
}

}  // namespace uam
