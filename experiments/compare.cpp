#include "experiments/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string_view>

#include "analysis/measures.hpp"
#include "analysis/named_configurations.hpp"
#include "comparison/catalog.hpp"
#include "engine/measures_json.hpp"
#include "io/output.hpp"
#include "plotting/canvas.hpp"
#include "plotting/motion_drawing.hpp"
#include "testing/sampling.hpp"

namespace uam {
namespace {

using json = nlohmann::json;

struct Row {
  std::string method;
  bool exists = false, applicable = true;
  std::string reason;
  MotionMeasures m;
  double boundary_error = 0.0;
};

// compare.csv: one row per configuration and motion.
constexpr std::string_view kCsvHeader =
    "configuration,dimension,method,exists,boundary_error,local_acceleration_deviation_rel,"
    "local_acceleration_deviation_integral,unsteadiness_max,unsteadiness_integral,"
    "arc_length_total,peak_speed,max_curvature,cusps,volume_sign_changes,"
    "volume_zero_touches,min_signed_volume,rigidity_deviation,similarity_deviation";

template <int D>
bool compare_one(const NamedConfiguration<D>& c, const CompareOptions& o, std::ostringstream& csv,
                 json& doc, std::ostream& out, std::string* error) {
  std::vector<Row> rows;
  std::vector<std::shared_ptr<const AnyMotion<D>>> motions;
  for (const MotionKind& kind : motion_kinds()) {
    Row r;
    r.method = kind.name;
    const auto poses = poses_for_method<D>(kind.name, c);
    std::shared_ptr<const AnyMotion<D>> motion;
    if (poses.empty()) {
      r.applicable = false;
      r.reason = "needs " + std::to_string(kind.min_poses) + " poses";
    } else if (const auto m = make_motion<D>(kind.name, poses); !m) {
      r.reason = m.failure().message;
    } else {
      motion = *m;
      r.exists = true;
      r.m = measure_motion<D>(*motion, o.samples);
      const double scale = sampling::scale_of<D>(poses);
      for (std::size_t i = 0; i < poses.size(); ++i)
        r.boundary_error = std::max(
            r.boundary_error, (vertices_of<D>(motion->pose(static_cast<double>(i) /
                                                           static_cast<double>(poses.size() - 1))) -
                               poses[i])
                                      .cwiseAbs()
                                      .maxCoeff() /
                                  scale);
    }
    rows.push_back(r);
    motions.push_back(motion);
  }

  out << "\n" << c.name << " (" << D << "D): " << c.description << "\n";
  char line[400];
  std::snprintf(line, sizeof line, "  %-19s %10s %10s %10s %9s %9s %10s %5s %5s %6s %10s\n",
                "method", "|dK|max/K", "int|W'|", "arc len", "peak v", "max curv", "min vol/V0",
                "cusps", "flips", "zeros", "rigidity");
  out << line;
  json motions_json = json::array();
  for (const Row& r : rows) {
    if (!r.exists) {
      std::snprintf(line, sizeof line, "  %-19s %s\n", r.method.c_str(),
                    (r.applicable ? "no motion: " + r.reason : "n/a: " + r.reason).c_str());
      out << line;
      motions_json.push_back({{"method", r.method},
                              {"exists", false},
                              {"applicable", r.applicable},
                              {"reason", r.reason}});
      // The measures' fields stay empty: as many as the header has after the first four.
      csv << c.name << ',' << D << ',' << r.method << ",false"
          << std::string(std::count(kCsvHeader.begin(), kCsvHeader.end(), ',') - 3, ',') << "\n";
      continue;
    }
    double arc = 0, peak = 0, curv = 0;
    int cusps = 0;
    for (const auto& v : r.m.vertices)
      arc += v.arc_length, peak = std::max(peak, v.peak_speed),
                           curv = std::max(curv, v.max_curvature), cusps += v.cusps;
    const double v0 =
        r.m.min_signed_volume == r.m.max_signed_volume
            ? 1.0
            : r.m.min_signed_volume / std::max(std::abs(r.m.max_signed_volume), 1e-300);
    const double accel = r.m.accel_deviation_max / std::max(1.0, r.m.accel_mean_norm);
    std::snprintf(line, sizeof line,
                  "  %-19s %10.2e %10.3g %10.4g %9.4g %9.4g %10.3g %5d %5d %6d %10.3g\n",
                  r.method.c_str(), accel, r.m.unsteadiness_integral, arc, peak, curv, v0, cusps,
                  r.m.volume_sign_changes, r.m.volume_zero_touches, r.m.rigidity_deviation);
    out << line;
    csv << c.name << ',' << D << ',' << r.method << ",true," << r.boundary_error << ',' << accel
        << ',' << r.m.accel_deviation_integral << ',' << r.m.unsteadiness_max << ','
        << r.m.unsteadiness_integral << ',' << arc << ',' << peak << ',' << curv << ',' << cusps
        << ',' << r.m.volume_sign_changes << ',' << r.m.volume_zero_touches << ','
        << r.m.min_signed_volume << ',' << r.m.rigidity_deviation << ',' << r.m.similarity_deviation
        << '\n';
    json motion = measures_json(r.m);
    motion["method"] = r.method;
    motion["exists"] = true;
    motion["boundary_error"] = r.boundary_error;
    motions_json.push_back(std::move(motion));
  }
  doc.push_back({{"configuration", c.name},
                 {"dimension", D},
                 {"description", c.description},
                 {"motions", motions_json}});

  // The figure: one panel per motion, the same view box in all.
  std::vector<const AnyMotion<D>*> present;
  for (const auto& m : motions)
    if (m) present.push_back(m.get());
  const auto box = view_bounds<D>(present, {c.p0, c.pm, c.p1});
  const int cols = 6, rows_n = (static_cast<int>(rows.size()) + cols - 1) / cols;
  const double pw = 250, ph = 220;
  Canvas canvas(cols * pw + 20, rows_n * (ph + 40) + 60);
  canvas.text({12, 24},
              "uam compare: " + c.name + " (" + std::to_string(D) + "D) — " + c.description, 13);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double left = 10 + static_cast<double>(k % cols) * pw,
                 top = 50 + static_cast<double>(k / cols) * (ph + 40);
    const Axes ax =
        Axes::equal(left + 5, top + 18, pw - 10, ph - 10, box[0], box[1], box[2], box[3]);
    canvas.stroke_rect(left + 2, top, pw - 4, ph + 30, colours::kLightGrey, 1.0);
    canvas.text({left + pw / 2, top + 14}, rows[k].method, 13, 0.5);
    const auto poses = poses_for_method<D>(rows[k].method, c);
    if (!motions[k]) {
      canvas.text({left + pw / 2, top + ph / 2}, rows[k].applicable ? "no motion" : "n/a", 13, 0.5,
                  colours::kRed);
      continue;
    }
    DrawStyle style;
    style.snapshots = 6;
    draw_motion<D>(canvas, ax, *motions[k], colours::series(static_cast<int>(k)), style);
    for (std::size_t i = 0; i < poses.size(); ++i)
      draw_pose<D>(canvas, ax, poses[i], colours::kBlack, "", 1.6);
    double arc = 0;
    for (const auto& v : rows[k].m.vertices) arc += v.arc_length;
    char caption[120];
    std::snprintf(caption, sizeof caption, "arc %.3g, int|W'| %.3g, cusps %d", arc,
                  rows[k].m.unsteadiness_integral, [&] {
                    int n = 0;
                    for (const auto& v : rows[k].m.vertices) n += v.cusps;
                    return n;
                  }());
    canvas.text({left + pw / 2, top + ph + 24}, caption, 10, 0.5, colours::kGrey);
  }
  return canvas.save(o.out_dir + "/compare-" + c.name, error);
}

}  // namespace

std::vector<std::string> compare_configuration_names() {
  std::vector<std::string> v;
  for (const auto& c : named_configurations_2d()) v.push_back(c.name);
  for (const auto& c : named_configurations_3d()) v.push_back(c.name);
  return v;
}

int run_compare(const CompareOptions& o, std::ostream& out, std::ostream& err) {
  const auto names = compare_configuration_names();
  for (const auto& n : o.configurations)
    if (std::find(names.begin(), names.end(), n) == names.end()) {
      err << "uam compare: unknown configuration '" << n << "' (known:";
      for (const auto& k : names) err << ' ' << k;
      err << ")\n";
      return 2;
    }
  auto wanted = [&](const std::string& n) {
    return o.configurations.empty() ||
           std::find(o.configurations.begin(), o.configurations.end(), n) != o.configurations.end();
  };
  std::ostringstream csv;
  csv.precision(17);
  csv << kCsvHeader << "\n";
  json doc = json::array();
  std::string error;
  out << "columns: |dK|max/K = worst deviation of the local acceleration from its mean over "
         "max(1, |mean K|); int|W'| = unsteadiness; arc len = summed vertex arc lengths; min "
         "vol/V0 = smallest over largest signed area/volume; zeros = near-zero area minima\n";
  for (const auto& c : named_configurations_2d())
    if (wanted(c.name) && !compare_one<2>(c, o, csv, doc, out, &error)) {
      err << "uam compare: " << error << "\n";
      return exit_code::kIoError;
    }
  for (const auto& c : named_configurations_3d())
    if (wanted(c.name) && !compare_one<3>(c, o, csv, doc, out, &error)) {
      err << "uam compare: " << error << "\n";
      return exit_code::kIoError;
    }
  if (!write_file_atomically(o.out_dir + "/compare.csv", csv.str(), &error) ||
      !write_file_atomically(o.out_dir + "/compare.json", doc.dump(2) + "\n", &error)) {
    err << "uam compare: " << error << "\n";
    return exit_code::kIoError;
  }
  out << "\nwrote " << o.out_dir
      << "/compare.csv, compare.json, compare-<configuration>.png/.svg\n";
  return 0;
}

}  // namespace uam
