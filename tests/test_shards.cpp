// Sharded runs (`--shard I/N`) merged by `uam merge` equal the unsharded run: the same files,
// byte for byte (Monte-Carlo counts and intervals, map cells, summaries and figures), and the
// same stress report.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "experiments/shard.hpp"
#include "testing/seed.hpp"
#include "tests/process.hpp"

namespace uam {
namespace {

namespace fs = std::filesystem;

// (Built through a stream: GCC 12 warns falsely on "literal" + std::to_string(i).)
std::string numbered(const char* prefix, int i, const char* suffix = "") {
  std::ostringstream s;
  s << prefix << i << suffix;
  return s.str();
}

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << p;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder under the test's temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       numbered(("uam-shards-" + name + "-").c_str(), static_cast<int>(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& arguments) {
  return testing::run_process(testing::uam_binary() + " " + arguments + " >/dev/null 2>&1", "")
      .exit_status;
}

// Runs `arguments` whole into DIR/full and as 4 shards into DIR/s<i>, merges those into
// DIR/merged, and expects every file the whole run wrote (but its manifest) to be the same.
void expect_merge_equals_whole(const fs::path& dir, const std::string& arguments,
                               const std::string& output_flag) {
  ASSERT_EQ(run(arguments + " " + output_flag + " " + (dir / "full").string()), 0);
  std::string shards;
  for (int i = 0; i < 4; ++i) {
    const fs::path s = dir / numbered("s", i);
    ASSERT_EQ(run(arguments + numbered(" --shard ", i, "/4 ") + output_flag + " " + s.string()), 0)
        << "shard " << i;
    shards.append(" ").append(s.string());
  }
  ASSERT_EQ(run("merge --out " + (dir / "merged").string() + shards), 0);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "full")) {
    const std::string name = entry.path().filename().string();
    if (name == "manifest.json") continue;
    EXPECT_EQ(contents(entry.path()), contents(dir / "merged" / name)) << name;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

TEST(Shards, ParseAndDeal) {
  ASSERT_TRUE(parse_shard("3/4").has_value());
  EXPECT_EQ(parse_shard("3/4")->index, 3);
  EXPECT_EQ(parse_shard("3/4")->count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x", "", "/", "1/2000000"})
    EXPECT_FALSE(parse_shard(bad).has_value()) << bad;
  // Contiguous blocks of 10 items in 4 shards: 3, 3, 2, 2, covering 0 .. 10 once.
  std::int64_t next = 0;
  for (std::int64_t i = 0; i < 4; ++i) {
    const Shard s{i, 4};
    EXPECT_EQ(s.begin(10), next);
    EXPECT_EQ(s.end(10) - s.begin(10), i < 2 ? 3 : 2);
    next = s.end(10);
  }
  EXPECT_EQ(next, 10);
  std::string error;
  EXPECT_TRUE(covers_every_shard({{1, 3}, {0, 3}, {2, 3}}, &error));
  EXPECT_FALSE(covers_every_shard({{1, 3}, {0, 3}}, &error));
  EXPECT_NE(error.find("2/3 is missing"), std::string::npos) << error;
  EXPECT_FALSE(covers_every_shard({{1, 3}, {1, 3}, {0, 3}}, &error));
  EXPECT_FALSE(covers_every_shard({{0, 2}, {1, 3}}, &error));
}

TEST(Shards, MonteCarloMergedEqualsUnsharded) {
  expect_merge_equals_whole(scratch("monte-carlo"),
                            "map --monte-carlo 1000 --distribution near-rigid --seed 5 --quiet",
                            "--out");
}

TEST(Shards, ExistenceMapMergedEqualsUnsharded) {
  expect_merge_equals_whole(scratch("map"), "map --grid 24 18 --confirm 2 --seed 2 --quiet",
                            "--out");
}

// UAM_SHARD_STRESS_CONFIGURATIONS sets the stress run's size (default 200), dealt to 4 shards.
TEST(Shards, StressMergedEqualsUnsharded) {
  const fs::path dir = scratch("stress");
  const int configurations = testing::sample_count("UAM_SHARD_STRESS_CONFIGURATIONS", 200);
  const std::string args = "check --stress " + std::to_string(configurations) +
                           " --seed 11 --quiet --comparison-every 2";
  ASSERT_EQ(run(args + " --json " + (dir / "full.json").string()), 0);
  std::string shards;
  for (int i = 0; i < 4; ++i) {
    const fs::path s = dir / numbered("s", i);
    fs::create_directories(s);
    ASSERT_EQ(run(args + numbered(" --shard ", i, "/4 --json ") + (s / "stress.json").string()), 0);
    shards.append(" ").append(s.string());
  }
  ASSERT_EQ(run("merge --out " + (dir / "merged").string() + shards), 0);
  nlohmann::json whole = nlohmann::json::parse(contents(dir / "full.json"));
  nlohmann::json merged = nlohmann::json::parse(contents(dir / "merged" / "stress.json"));
  whole.erase("seconds");  // time taken: the one field that differs
  merged.erase("seconds");
  EXPECT_EQ(whole, merged);
  EXPECT_EQ(merged["configurations"], configurations);
  EXPECT_EQ(merged["comparison_every"], 2);
  EXPECT_GT(merged["families"][6]["comparison_motions"].get<int>(), 0);
  // Shards of runs with another density of comparison motions are not one run.
  const fs::path other = dir / "other";
  fs::create_directories(other);
  ASSERT_EQ(run("check --stress " + std::to_string(configurations) +
                " --seed 11 --quiet --comparison-every 3 --shard 1/4 --json " +
                (other / "stress.json").string()),
            0);
  EXPECT_EQ(run("merge --out " + (dir / "mixed").string() + " " + (dir / "s0").string() + " " +
                other.string() + " " + (dir / "s2").string() + " " + (dir / "s3").string()),
            2);
}

TEST(Shards, MergeRefusesAnIncompleteSplit) {
  const fs::path dir = scratch("incomplete");
  for (int i : {0, 2})
    ASSERT_EQ(run(numbered("map --monte-carlo 600 --quiet --shard ", i, "/3 --out ") +
                  (dir / numbered("s", i)).string()),
              0);
  const auto r =
      testing::run_process(testing::uam_binary() + " merge --out " + (dir / "merged").string() +
                               " " + (dir / "s0").string() + " " + (dir / "s2").string() + " 2>&1",
                           "");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.out.find("shard 1/3 is missing"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "merged" / "monte-carlo.json"));
  // A shard of a stress run needs its --json output.
  EXPECT_EQ(run("check --stress 100 --shard 0/2"), 2);
  EXPECT_EQ(run("map --monte-carlo 100 --shard 0/300 --out " + (dir / "x").string()), 2);
  // Not I/N with 0 <= I < N, or a shard of what is not sharded: usage errors, nothing run.
  for (const char* bad : {"2/2", "-1/2", "1/0", "1", "a/b"})
    EXPECT_EQ(
        run(std::string("map --monte-carlo 100 --shard ") + bad + " --out " + (dir / "y").string()),
        2)
        << bad;
  EXPECT_FALSE(fs::exists(dir / "y"));
  EXPECT_EQ(run("check --shard 0/2 --json " + (dir / "z.json").string()), 2);
}

}  // namespace
}  // namespace uam
