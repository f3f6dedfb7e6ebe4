// The outside oracle: every case of tests/golden (an independent 50-digit implementation)
// through `uam eval`, compared as golden/README.md prescribes:
//   existence agrees on every case not flagged near_boundary;
//   err(t) = max |ours - expected| / S(t), S(t) = max(d, m, m_t), and
//   max_t err(t) < 1e-12 max(1, kappa) for every case where a motion exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/process.hpp"

namespace uam {
namespace {

using nlohmann::json;

std::map<std::string, json> by_id(const std::string& text) {
  std::map<std::string, json> m;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) {
      json j = json::parse(line);
      m[j["id"].get<std::string>()] = j;
    }
  return m;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Golden, AllCasesAgreeWithTheIndependentImplementation) {
  const std::filesystem::path dir = UAM_GOLDEN_DIR;
  ASSERT_TRUE(std::filesystem::exists(dir / "cases.jsonl"))
      << "golden cases not found at " << dir << " (configure with -DUAM_GOLDEN_DIR=...)";
  const std::string cases_text = read(dir / "cases.jsonl");
  const auto cases = by_id(cases_text);
  const auto expected = by_id(read(dir / "expected.jsonl"));
  const auto cond = by_id(read(dir / "cond.jsonl"));
  const auto r = testing::run_process(testing::uam_binary() + " eval", cases_text);
  ASSERT_EQ(r.exit_status, 0);
  const auto ours = by_id(r.out);
  ASSERT_EQ(ours.size(), cases.size());
  int compared = 0;
  double worst_ratio = 0.0;
  std::string worst_id;
  for (const auto& [id, c] : cases) {
    const json& e = expected.at(id);
    const json& o = ours.at(id);
    const bool near_boundary = e["near_boundary"].get<bool>();
    if (!near_boundary) {
      ASSERT_EQ(o["exists"].get<bool>(), e["exists"].get<bool>()) << id << ": " << o.dump();
      if (!e["exists"].get<bool>()) {
        EXPECT_EQ(o["reason"], e["reason"]) << id;
      }
    }
    if (!o["exists"].get<bool>() || !e["exists"].get<bool>()) continue;
    // d: bounding-box diagonal of all input vertices; m: largest |input coordinate|.
    const int dim = static_cast<int>(c["poses"][0][0].size());
    std::vector<double> lo(dim, 1e300), hi(dim, -1e300);
    double m = 0.0;
    for (const auto& pose : c["poses"])
      for (const auto& p : pose)
        for (int k = 0; k < dim; ++k) {
          const double x = p[k].get<double>();
          lo[k] = std::min(lo[k], x), hi[k] = std::max(hi[k], x), m = std::max(m, std::abs(x));
        }
    double d2 = 0.0;
    for (int k = 0; k < dim; ++k) d2 += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    const double d = std::sqrt(d2);
    double err = 0.0;
    ASSERT_EQ(o["frames"].size(), e["frames"].size()) << id;
    for (std::size_t t = 0; t < e["frames"].size(); ++t) {
      double mt = 0.0, diff = 0.0;
      for (std::size_t v = 0; v < e["frames"][t].size(); ++v)
        for (int k = 0; k < dim; ++k) {
          const double x = e["frames"][t][v][k].get<double>();
          const double y = o["frames"][t][v][k].get<double>();
          ASSERT_TRUE(std::isfinite(y)) << id;
          mt = std::max(mt, std::abs(x));
          diff = std::max(diff, std::abs(x - y));
        }
      err = std::max(err, diff / std::max({d, m, mt}));
    }
    const json& kappa_json = cond.at(id)["cond"];
    const double kappa = kappa_json.is_number() ? kappa_json.get<double>() : 1.0;
    const double tolerance = 1e-12 * std::max(1.0, kappa);
    EXPECT_LT(err, tolerance) << id;
    if (err / tolerance > worst_ratio) worst_ratio = err / tolerance, worst_id = id;
    ++compared;
  }
  std::cout << "[golden] " << cases.size() << " cases, " << compared
            << " motions compared; worst err / tolerance = " << worst_ratio << " (" << worst_id
            << ")\n";
  EXPECT_GT(compared, 40);
}

}  // namespace
}  // namespace uam
