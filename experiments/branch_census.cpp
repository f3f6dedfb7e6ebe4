#include "experiments/branch_census.hpp"

#include <array>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <ostream>
#include <sstream>
#include <vector>

#include "experiments/existence_map.hpp"
#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "solver/branches.hpp"
#include "solver/pose.hpp"
#include "testing/sampling.hpp"

namespace uam {

namespace {

using json = nlohmann::json;
constexpr double kPi = std::numbers::pi;
constexpr const char* kDistributions[] = {"uniform", "near-rigid"};

// A rotation by `angle` about a random axis (2D: the plane's) and a random translation, applied to
// p, each vertex then moved by N(0, 0.05^2).
template <int D>
Vertices<D> near_rigid(sampling::ConfigurationSampler<D>& s, const Vertices<D>& p, double angle) {
  Lin<D> r = Lin<D>::Identity();
  if constexpr (D == 2) {
    r << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  } else {
    Eigen::Vector3d axis(s.normal(), s.normal(), s.normal());
    r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  }
  Eigen::Matrix<double, D, 1> shift;
  for (int k = 0; k < D; ++k) shift(k) = s.uniform(-1.0, 1.0);
  Vertices<D> out = (r * p).colwise() + shift;
  for (int i = 0; i <= D; ++i)
    for (int k = 0; k < D; ++k) out(k, i) += 0.05 * s.normal();
  return out;
}

struct Tally {
  std::map<int, std::int64_t> histogram;  // real UAMs listed -> configurations
  std::int64_t valid = 0, principal_fails = 0, other_exists = 0, families = 0, incomplete = 0;
};

template <int D>
void census(const BranchCensusOptions& o, int distribution, Method method, Tally* t,
            std::ostringstream& csv) {
  sampling::ConfigurationSampler<D> s(o.seed + 97u * D + 13u * distribution +
                                      (method == Method::kUamMid ? 5u : 0u));
  for (std::int64_t i = 0; i < o.configurations; ++i) {
    std::vector<Vertices<D>> poses;
    const Vertices<D> p0 = s.random_pose();
    poses.push_back(p0);
    const int count = method == Method::kUamMid ? 3 : 2;
    const double angle = s.uniform(0.0, 2.0 * kPi);
    for (int k = 1; k < count; ++k)
      poses.push_back(distribution == 0 ? s.random_pose()
                                        : near_rigid<D>(s, p0, angle * k / (count - 1)));
    const auto all = solve_all_closed_form<D>(method, poses);
    if (!all && all.failure().reason == Reason::kDegeneratePose) continue;
    ++t->valid;
    const bool principal = all && std::any_of(all->motions.begin(), all->motions.end(),
                                              [](const auto& b) { return on_principal_branch(b); });
    const int n = all ? static_cast<int>(all->motions.size()) : 0;
    int families = 0;
    if (all)
      for (const auto& b : all->motions) families += b.family_parameters > 0;
    ++t->histogram[n];
    t->principal_fails += !principal;
    t->other_exists += !principal && n > 0;
    t->families += families > 0;
    t->incomplete += all && !all->complete;
    csv << D << "," << kDistributions[distribution] << "," << method_name(method) << "," << i << ","
        << n << "," << (principal ? 1 : 0) << "," << families << ","
        << (all ? (all->complete ? "1" : "0") : "1") << ","
        << (all ? "" : reason_name(all.failure().reason)) << "\n";
  }
}

// Several UAMs through one 2D configuration: P0, Pm (a turn of 150 degrees halfway) and P1 (a
// turn of 300 degrees), each motion's vertex trails over [0, 1] in its own colour.
bool several_uams_figure(const std::string& stem, std::string* error, int* drawn) {
  Vertices<2> p0;
  p0 << 0.0, 1.0, 0.2, 0.0, 0.0, 0.8;
  auto turned = [&](double degrees, double scale) {
    const double a = degrees * kPi / 180.0;
    Lin<2> r;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return Vertices<2>((scale * r * p0).colwise() + Eigen::Vector2d(0.3, 0.1));
  };
  const std::vector<Vertices<2>> poses = {p0, turned(150.0, 1.2), turned(300.0, 0.9)};
  const auto all = solve_all_closed_form<2>(Method::kUamMid, poses);
  if (!all) {
    *error = "the figure's configuration has no real UAM: " + all.failure().message;
    return false;
  }
  const int shown = std::min<int>(5, static_cast<int>(all->motions.size()));
  *drawn = shown;
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  std::vector<std::vector<std::vector<Pt>>> trails;
  for (int m = 0; m < shown; ++m) {
    std::vector<std::vector<Pt>> v(3);
    for (int i = 0; i <= 300; ++i) {
      const Vertices<2> x = all->motions[static_cast<std::size_t>(m)].motion.vertices(i / 300.0);
      for (int k = 0; k < 3; ++k) {
        v[static_cast<std::size_t>(k)].push_back({x(0, k), x(1, k)});
        lo_x = std::min(lo_x, x(0, k)), hi_x = std::max(hi_x, x(0, k));
        lo_y = std::min(lo_y, x(1, k)), hi_y = std::max(hi_y, x(1, k));
      }
    }
    trails.push_back(std::move(v));
  }
  Canvas canvas(900, 600);
  canvas.fill_rect(0, 0, 900, 600, {1, 1, 1});
  canvas.text({20, 24},
              "uam-mid: the " + std::to_string(shown) +
                  " least-measure real UAMs through P0, Pm, P1 "
                  "(vertex trails over [0, 1])",
              13);
  const double pad = 0.1 * std::max(hi_x - lo_x, hi_y - lo_y);
  const Axes ax = Axes::equal(40, 40, 520, 520, lo_x - pad, hi_x + pad, lo_y - pad, hi_y + pad);
  for (int m = 0; m < shown; ++m) {
    const Colour c = colours::series(m);
    for (const auto& trail : trails[static_cast<std::size_t>(m)]) {
      std::vector<Pt> screen;
      for (const Pt& p : trail) screen.push_back(ax(p.x, p.y));
      canvas.polyline(screen, c, m == 0 ? 2.0 : 1.0);
    }
    const auto& b = all->motions[static_cast<std::size_t>(m)];
    std::ostringstream label;
    label.precision(4);
    label << (b.is_default ? "default " : "") << "branch (";
    for (std::size_t j = 0; j < b.index.size(); ++j) label << (j ? ", " : "") << b.index[j];
    label << "), measure " << b.measure;
    canvas.text({575, 60.0 + 20.0 * m}, label.str(), 11, 0.0, c);
  }
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::vector<Pt> tri;
    for (int i = 0; i < 3; ++i) tri.push_back(ax(poses[k](0, i), poses[k](1, i)));
    canvas.polygon(tri, colours::kBlack, {0, 0, 0, 0.08}, 2.0);
    canvas.text(tri[0], k == 0 ? " P0" : k == 1 ? " Pm" : " P1", 12);
  }
  return canvas.save(stem, error);
}

}  // namespace

int run_branch_census(const BranchCensusOptions& o, std::ostream& out, std::ostream& err) {
  std::ostringstream csv;
  csv << "dimension,distribution,method,configuration,real_uams,principal_exists,families,"
         "complete,reason\n";
  json summary = json::array();
  out << "real UAMs through the same poses (|Im arccosh| <= pi + 4 pi), " << o.configurations
      << " configurations each:\n";
  for (int d : {2, 3})
    for (int distribution = 0; distribution < 2; ++distribution)
      for (Method m : {Method::kUamRest, Method::kUamMid}) {
        Tally t;
        if (d == 2)
          census<2>(o, distribution, m, &t, csv);
        else
          census<3>(o, distribution, m, &t, csv);
        auto [lo, hi] = wilson_interval(t.other_exists, std::max<std::int64_t>(1, t.valid));
        lo = std::max(0.0, lo) < 1e-12 ? 0.0 : lo;  // the interval's rounding at k = 0
        json histogram = json::object();
        double mean = 0.0;
        for (const auto& [n, c] : t.histogram) {
          histogram[std::to_string(n)] = c;
          mean += double(n) * double(c);
        }
        mean /= double(std::max<std::int64_t>(1, t.valid));
        summary.push_back({{"dimension", d},
                           {"distribution", kDistributions[distribution]},
                           {"method", method_name(m)},
                           {"configurations", t.valid},
                           {"histogram", histogram},
                           {"mean_real_uams", mean},
                           {"principal_fails", t.principal_fails},
                           {"principal_fails_other_exists", t.other_exists},
                           {"principal_fails_other_exists_fraction",
                            double(t.other_exists) / double(std::max<std::int64_t>(1, t.valid))},
                           {"wilson95", {lo, hi}},
                           {"with_families", t.families},
                           {"incomplete", t.incomplete}});
        std::ostringstream line;
        line.precision(3);
        line << "  " << d << "D " << kDistributions[distribution] << " " << method_name(m)
             << ": mean " << mean << " real UAMs; principal fails in " << t.principal_fails
             << ", another exists in " << t.other_exists << " (" << lo << " to " << hi
             << " of all, 95%); " << t.incomplete << " incomplete\n";
        out << line.str();
      }
  std::string error;
  int drawn = 0;
  if (!write_file_atomically(o.out_dir + "/census.csv", csv.str(), &error) ||
      !write_file_atomically(o.out_dir + "/census.json", summary.dump(2) + "\n", &error) ||
      !several_uams_figure(o.out_dir + "/several-uams", &error, &drawn)) {
    err << "uam experiments (branches): " << error << "\n";
    return exit_code::kIoError;
  }
  out << "wrote " << o.out_dir << "/census.csv, census.json, several-uams.png / .svg (" << drawn
      << " UAMs through one configuration)\n";
  return 0;
}

}  // namespace uam
