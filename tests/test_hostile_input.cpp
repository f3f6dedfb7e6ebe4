// Hostile input and I/O faults (docs/reliability.md): every defect found by trying `uam` as a
// hostile user would, each reproduced through the real command or the library entry it hit.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "comparison/catalog.hpp"
#include "solver/pose.hpp"
#include "tests/process.hpp"

namespace uam {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<json> answers(const std::string& out) { return testing::json_lines(out); }

std::string eval(const std::string& input, int* status = nullptr) {
  const auto r = testing::run_process(testing::uam_binary() + " eval 2>/dev/null", input);
  if (status) *status = r.exit_status;
  return r.out;
}

// A fresh folder for one test's files.
fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("uam-hostile-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string kUnit = "[[0,0],[1,0],[0,1]]";
const std::string kStretched = "[[0,0],[2,0],[0,1]]";
const std::string kSimple =
    R"({"id":"ok","method":"sam","poses":[)" + kUnit + "," + kStretched + R"(],"times":[1]})";

// Row 1: P1 1e110 times the size of P0 in 3D. Every method that answers meets P1.
TEST(HostileInput, HugeScaleRatioMotionsMeetTheirPoses) {
  const std::string p0 = "[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]";
  const std::string p1 =
      "[[-1.3e109,9.6e109,-7.4e109],[8e109,2.7e109,-8e108],[-8.4e109,2.9e109,6.1e109],"
      "[-3e109,4.3e109,6e108]]";
  const json target = json::parse(p1);
  for (const char* method : {"sam", "uam-rest", "polysam", "polysam-four-point"}) {
    const auto a = answers(eval(std::string(R"({"method":")") + method + R"(","poses":[)" + p0 +
                                "," + p1 + R"(],"times":[1]})" + "\n"));
    ASSERT_EQ(a.size(), 1u);
    if (!a[0]["exists"].get<bool>()) {
      EXPECT_EQ(a[0]["reason"], "ill-conditioned") << method << a[0].dump();
      continue;
    }
    for (int v = 0; v < 4; ++v)
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(a[0]["frames"][0][v][k].get<double>(), target[v][k].get<double>(), 1e104)
            << method << " vertex " << v;
  }
}

// Row 2: a mirror pair far below unit scale. det E underflows to 0 there.
TEST(HostileInput, PolarSeesTheMirrorAtEveryScale) {
  for (double s : {1.0, 1e-170, 1e-200, 1e-300, 1e200}) {
    Vertices<2> p0, p1;
    p0 << 0, s, 0, 0, 0, s;
    p1 << 0, -s, 0, 0, 0, s;
    const auto m = make_motion<2>("polar", {p0, p1});
    ASSERT_FALSE(m.ok()) << s;
    EXPECT_EQ(m.failure().reason, Reason::kNoRealSolution) << s;
    EXPECT_NE(m.failure().message.find("mirror"), std::string::npos);
  }
  // Not a mirror: P0 at 1e-100 and P1 at 1e-300 (row 13).
  Vertices<2> p0, p1;
  p0 << 0, 1e-100, 0, 0, 0, 1e-100;
  p1 << 0, 1e-300, 0, 0, 0, 1e-300;
  const auto m = make_motion<2>("polar", {p0, p1});
  ASSERT_TRUE(m.ok()) << m.failure().message;
  EXPECT_EQ(orientation_of<2>(*world_from_local<2>(p1, "P1")), 1);
}

// Every comparison motion is checked against its own poses before it is returned.
TEST(HostileInput, ComparisonMotionsMeetTheirPosesOrDecline) {
  Vertices<2> a, b, c, d;
  a << 0, 1, 0.2, 0, 0, 0.9;
  b << 0.5, 1.4, 0.1, 0.1, 0.6, 1.0;
  c << 0.2, 1.2, 0.1, 0.0, 0.3, 0.95;
  d << 0.4, 1.5, 0.3, 0.2, 0.5, 1.1;
  const std::vector<Vertices<2>> poses = {a, c, b, d};
  for (const auto& kind : motion_kinds()) {
    if (kind.closed_form) continue;
    const int n = kind.max_poses < 0 ? 4 : kind.max_poses;
    const std::vector<Vertices<2>> use(poses.begin(), poses.begin() + n);
    const auto m = make_motion<2>(kind.name, use);
    ASSERT_TRUE(m.ok()) << kind.name << ": " << m.failure().message;
    for (int i = 0; i < n; ++i)
      EXPECT_LT((vertices_of<2>((*m)->pose(double(i) / (n - 1))) - use[i]).cwiseAbs().maxCoeff(),
                1e-12)
          << kind.name << " pose " << i;
  }
}

// Row 3: 10^5 levels of nesting crashed the parser; later lines were lost.
TEST(HostileInput, DeepNestingIsRefusedAndLaterLinesAnswered) {
  const std::string deep =
      R"({"id":)" + std::string(100000, '[') + std::string(100000, ']') + R"(,"method":"sam"})";
  int status = 0;
  const auto a = answers(eval(deep + "\n" + kSimple + "\n", &status));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0]["reason"], "invalid-input");
  EXPECT_NE(a[0]["message"].get<std::string>().find("levels deep"), std::string::npos);
  EXPECT_TRUE(a[1]["exists"].get<bool>());
  EXPECT_EQ(status, 2);
}

// Row 4: limits on times, poses and line length, each answered, the next line too.
TEST(HostileInput, SizeLimitsAreInvalidInputAndLaterLinesAnswered) {
  std::string many_times =
      R"({"id":1,"method":"sam","poses":[)" + kUnit + "," + kStretched + R"(],"times":[0)";
  for (int i = 0; i < 100000; ++i) many_times += ",0.5";
  many_times += "]}";
  std::string many_poses = R"({"id":2,"method":"polysam","poses":[)" + kUnit;
  for (int i = 0; i < 1000; ++i) many_poses += "," + kUnit;
  many_poses += R"(],"times":[0.5]})";
  const std::string long_line = R"({"id":3,"pad":")" + std::string(9 << 20, 'x') + R"("})";
  const auto a =
      answers(eval(many_times + "\n" + many_poses + "\n" + long_line + "\n" + kSimple + "\n"));
  ASSERT_EQ(a.size(), 4u);
  EXPECT_NE(a[0]["message"].get<std::string>().find("times"), std::string::npos) << a[0];
  EXPECT_NE(a[1]["message"].get<std::string>().find("poses"), std::string::npos) << a[1];
  EXPECT_NE(a[2]["message"].get<std::string>().find("bytes"), std::string::npos) << a[2];
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i]["reason"], "invalid-input");
  EXPECT_TRUE(a[3]["exists"].get<bool>());
  const auto grid = testing::run_process(testing::uam_binary() + " map --grid 4000 4000 2>&1", "");
  EXPECT_EQ(grid.exit_status, 2) << grid.out;
}

// Row 5: the matfun solver on what it cannot answer, and at the ends of double range.
TEST(HostileInput, MatfunDeclinesHonestlyAndWorksAtAnyScale) {
  const auto a = answers(eval(
      R"({"method":"uam-rest","solver":"matfun","poses":[)" + kUnit + "," + kUnit +
      R"(],"times":[0]})" + "\n" +
      R"({"method":"sam","solver":"matfun","poses":[[[0,0],[1e308,0],[0,1e308]],[[0,0],[1e308,0],[0,1.5e308]]],"times":[1]})" +
      "\n" +
      R"({"method":"uam-rest","solver":"matfun","poses":[[[0,0],[1e-308,0],[0,1e-308]],[[0,0],[2e-308,0],[0,1.5e-308]]],"times":[1]})" +
      "\n"));
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0]["reason"], "ill-conditioned");
  const std::string why = a[0]["message"].get<std::string>();
  EXPECT_EQ(why.find("beyond the range"), std::string::npos) << why;
  EXPECT_NE(why.find("sqrt(X - I)"), std::string::npos) << why;
  ASSERT_TRUE(a[1]["exists"].get<bool>()) << a[1];
  EXPECT_NEAR(a[1]["frames"][0][2][1].get<double>() / 1.5e308, 1.0, 1e-12);
  ASSERT_TRUE(a[2]["exists"].get<bool>()) << a[2];
  EXPECT_NEAR(a[2]["frames"][0][1][0].get<double>() / 2e-308, 1.0, 1e-12);
}

// Row 6: a link is followed (it stays a link), a FIFO is written through.
TEST(HostileInput, OutputsNeverReplaceLinksOrFifos) {
  const fs::path dir = scratch("links");
  fs::create_symlink("target.json", dir / "link.json");
  auto r = testing::run_process(testing::uam_binary() + " check --stress 3 -q --json " +
                                    (dir / "link.json").string() + " >/dev/null 2>&1",
                                "");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_TRUE(fs::is_regular_file(dir / "target.json"));
  EXPECT_NE(read(dir / "target.json").find("configurations"), std::string::npos);

  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string through;
  std::thread reader([&] { through = read(fifo); });
  r = testing::run_process(
      testing::uam_binary() + " check --stress 3 -q --json " + fifo.string() + " >/dev/null", "");
  reader.join();
  EXPECT_EQ(r.exit_status, 0);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_NE(through.find("configurations"), std::string::npos);
}

// Rows 7 and 8: the input named as the output, a folder as the input.
TEST(HostileInput, EvalRefusesToOverwriteItsInputOrReadAFolder) {
  const fs::path dir = scratch("same");
  std::ofstream(dir / "cases.jsonl") << kSimple << "\n";
  const std::string cases = (dir / "cases.jsonl").string();
  auto r = testing::run_process(
      testing::uam_binary() + " eval --input " + cases + " --output " + cases + " 2>&1", "");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.out.find("is the input file"), std::string::npos) << r.out;
  EXPECT_EQ(read(cases), kSimple + "\n");
  r = testing::run_process(testing::uam_binary() + " eval --input " + dir.string() + " 2>&1", "");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.out.find("folder"), std::string::npos) << r.out;
  r = testing::run_process("sh -c '" + testing::uam_binary() + " eval < " + dir.string() + "' 2>&1",
                           "");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.out.find("folder"), std::string::npos) << r.out;
}

// Row 9: with SIGPIPE ignored, eval stops once nobody reads (it read stdin forever).
TEST(HostileInput, EvalStopsWhenItsReaderIsGone) {
  const fs::path dir = scratch("pipe");
  // Its exit status says whether it stopped by itself (3: the write failed) or was killed by the
  // timeout (124).
  std::ofstream(dir / "reader-gone.sh")
      << "trap '' PIPE\nL=$(cat)\n(yes \"$L\" | timeout 60 " << testing::uam_binary()
      << " eval 2>/dev/null; echo \"eval $?\" > " << (dir / "status").string()
      << ") | head -1\nwait\nsleep 1\ncat " << (dir / "status").string() << "\n";
  const auto r = testing::run_process("sh " + (dir / "reader-gone.sh").string(), kSimple + "\n");
  EXPECT_NE(r.out.find("\"exists\":true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eval 3"), std::string::npos) << r.out;
}

// Row 10: a report that cannot be written is a failed run.
TEST(HostileInput, AFullStdoutIsAnIoError) {
  for (const std::string args : {"check --stress 3 --replay 1", "check --stress 3 -q", "eval"}) {
    const auto r = testing::run_process(testing::uam_binary() + " " + args + " >/dev/full 2>&1",
                                        kSimple + "\n");
    EXPECT_EQ(r.exit_status, 3) << args;
  }
}

// Row 11: compare.csv rows have as many fields as its header, where a motion does not exist.
TEST(HostileInput, CompareCsvRowsMatchTheHeader) {
  const fs::path dir = scratch("compare");
  const auto r =
      testing::run_process(testing::uam_binary() + " compare --configuration shear --out " +
                               dir.string() + " >/dev/null 2>&1",
                           "");
  ASSERT_EQ(r.exit_status, 0);
  std::istringstream csv(read(dir / "compare.csv"));
  std::string line;
  std::getline(csv, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  int rows = 0, missing = 0;
  while (std::getline(csv, line)) {
    ++rows;
    missing += line.find(",false,") != std::string::npos;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << line;
  }
  EXPECT_GT(rows, 0);
  EXPECT_GT(missing, 0);  // the row this test is about: polyuam has no solution there
}

// Row 12: a NUL byte and garbage after a valid object.
TEST(HostileInput, NulByteMakesTheLineInvalid) {
  int status = 0;
  const auto a = answers(eval(kSimple + std::string(1, '\0') + "junk\n" + kSimple + "\n", &status));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0]["reason"], "invalid-input");
  EXPECT_NE(a[0]["message"].get<std::string>().find("NUL"), std::string::npos);
  EXPECT_TRUE(a[1]["exists"].get<bool>());
  EXPECT_EQ(status, 2);
}

// Row 13: messages that said something untrue.
TEST(HostileInput, MessagesAtTheEndsOfDoubleRangeSayWhatIsTrue) {
  const std::string tiny = "[[0,0],[1e-20,0],[0,1e-20]]";
  const std::string huge = "[[0,0],[1e308,0],[0,1e308]]";
  const std::string floor = "[[0.3e-308,0.1e-308],[1.2e-308,0.4e-308],[0.5e-308,1.1e-308]]";
  const auto a = answers(eval(R"({"method":"alexa","poses":[)" + tiny + "," + tiny +
                              R"(],"times":[0.5]})" + "\n" + R"({"method":"sam","poses":[)" +
                              kUnit + "," + tiny + R"(],"times":[0.5]})" + "\n" +
                              R"({"method":"bisam","poses":[)" + huge + "," + huge + "," + huge +
                              R"(],"times":[0.5]})" + "\n" + R"({"method":"uam-rest","poses":[)" +
                              floor + "," + floor + R"(],"times":[1]})" + "\n"));
  ASSERT_EQ(a.size(), 4u);
  EXPECT_TRUE(a[0]["exists"].get<bool>()) << a[0];  // log of 1e-20 I is real
  EXPECT_TRUE(a[1]["exists"].get<bool>()) << a[1];  // the SAM of a uniform shrink
  ASSERT_FALSE(a[2]["exists"].get<bool>());
  EXPECT_EQ(a[2]["message"].get<std::string>().find("non-finite coordinate"), std::string::npos)
      << a[2];
  EXPECT_NE(a[2]["message"].get<std::string>().find("overflow"), std::string::npos) << a[2];
  EXPECT_TRUE(a[3]["exists"].get<bool>()) << a[3];
}

// Row 14: the command line.
TEST(HostileInput, CommandLineErrorsAreUsageErrors) {
  auto r = testing::run_process(testing::uam_binary() + " nosuchcmd 2>&1", "");
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.out.find("unknown command 'nosuchcmd'"), std::string::npos) << r.out;
  r = testing::run_process(testing::uam_binary() + " check --stress 3 --replay -7 2>&1", "");
  EXPECT_EQ(r.exit_status, 2) << r.out;
  r = testing::run_process(testing::uam_binary() + " demo --out /dev/full/results 2>&1", "");
  EXPECT_EQ(r.exit_status, 3) << r.out;
}

// Row 14: a killed eval leaves the old output whole; a killed run into a folder says so.
TEST(HostileInput, KilledRunsLeaveOldFilesWholeAndSayWhatTheyLeft) {
  const fs::path dir = scratch("killed");
  std::ofstream(dir / "answers.jsonl") << "old\n";
  testing::run_process("sh -c 'timeout -s KILL 1 " + testing::uam_binary() + " eval --output " +
                           (dir / "answers.jsonl").string() + " < /dev/zero'",
                       "");
  EXPECT_EQ(read(dir / "answers.jsonl"), "old\n");

  const fs::path results = dir / "results";
  testing::run_process("timeout -s KILL 2 " + testing::uam_binary() +
                           " experiments --quiet --out " + results.string() + " >/dev/null 2>&1",
                       "");
  EXPECT_TRUE(fs::exists(results / ".uam-incomplete"));
  EXPECT_FALSE(fs::exists(results / "manifest.json"));
  const auto r = testing::run_process(
      testing::uam_binary() + " demo --out " + results.string() + " 2>&1 >/dev/null", "");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_NE(r.out.find("did not finish"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(results / ".uam-incomplete"));
  const json manifest = json::parse(read(results / "manifest.json"));
  EXPECT_NE(std::find(manifest["files"].begin(), manifest["files"].end(), "trajectories.csv"),
            manifest["files"].end())
      << manifest;
}

// Under a 2 GB address-space limit, the largest lines the limits allow are answered, and so is
// the line after them (an uncaught bad_alloc used to abort and lose the rest).
TEST(HostileInput, EvalUnderAMemoryLimitAnswersEveryLine) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space";
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space";
#endif
#endif
  const fs::path dir = scratch("memory");
  std::ostringstream line;
  line.precision(17);
  auto tetrahedra = [&](int n) {
    for (int k = 0; k < n; ++k) {
      const double a = 0.01 * k, c = std::cos(a), s = std::sin(a);
      line << (k ? "," : "") << "[[" << 0.01 * k << ",0,0],[" << c + 0.01 * k << "," << s << ",0],["
           << -s + 0.01 * k << "," << c << ",0],[" << 0.01 * k << ",0,1]]";
    }
  };
  for (const char* method : {"polysam-four-point", "polyuam"}) {
    line << R"({"id":")" << method << R"(","method":")" << method << R"(","poses":[)";
    tetrahedra(1000);
    line << R"(],"times":[0)";
    for (int i = 1; i < 100000; ++i) line << "," << i / 99999.0;
    line << "]}\n";
  }
  line << kSimple << "\n";
  std::ofstream(dir / "big.jsonl") << line.str();
  const auto r = testing::run_process("sh -c 'ulimit -v 2000000; " + testing::uam_binary() +
                                          " eval < " + (dir / "big.jsonl").string() + "'",
                                      "");
  EXPECT_EQ(r.exit_status, 0);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 3u);
  for (const auto& x : a) EXPECT_TRUE(x["exists"].get<bool>()) << x.dump().substr(0, 300);
  EXPECT_EQ(a[0]["frames"].size(), 100000u);
}

}  // namespace
}  // namespace uam
