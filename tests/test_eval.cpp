// The `uam eval` contract (include/uam/eval.hpp), through the real command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "tests/process.hpp"

namespace uam {
namespace {

using nlohmann::json;

const char* kTriangle = "[[0,0],[1,0],[0.2,0.9]]";
const char* kMoved = "[[0.5,0.1],[1.4,0.6],[0.1,1.0]]";
const char* kMid = "[[0.2,0.0],[1.2,0.3],[0.1,0.95]]";

std::vector<json> answers(const std::string& out) { return testing::json_lines(out); }

std::string case_line(const std::string& id, const std::string& method, const std::string& poses,
                      const std::string& times = "[0, 0.5, 1]") {
  return R"({"id": ")" + id + R"(", "method": ")" + method + R"(", "poses": )" + poses +
         R"(, "times": )" + times + "}\n";
}

TEST(Eval, AnswersEveryLineInOrderWithFramesAtTheRequestedTimes) {
  const std::string in =
      case_line("a", "sam", std::string("[") + kTriangle + "," + kMoved + "]") +
      case_line("b", "uam-rest", std::string("[") + kTriangle + "," + kMoved + "]",
                "[0, 1, 2.5, -1]") +
      case_line("c", "uam-mid", std::string("[") + kTriangle + "," + kMid + "," + kMoved + "]");
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 0);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0]["id"], "a");
  EXPECT_EQ(a[1]["id"], "b");
  EXPECT_EQ(a[2]["id"], "c");
  for (const auto& x : a) ASSERT_TRUE(x["exists"].get<bool>()) << x.dump();
  EXPECT_EQ(a[1]["frames"].size(), 4u);
  // Boundary poses, as printed: t = 0 gives P0, t = 1 gives P1, uam-mid's t = 1/2 gives Pm.
  const json p0 = json::parse(kTriangle), p1 = json::parse(kMoved), pm = json::parse(kMid);
  for (int v = 0; v < 3; ++v)
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(a[0]["frames"][0][v][k].get<double>(), p0[v][k].get<double>(), 1e-15);
      EXPECT_NEAR(a[0]["frames"][2][v][k].get<double>(), p1[v][k].get<double>(), 1e-14);
      EXPECT_NEAR(a[2]["frames"][1][v][k].get<double>(), pm[v][k].get<double>(), 1e-14);
    }
}

TEST(Eval, PrintsSeventeenSignificantDigits) {
  const auto r = testing::run_process(
      testing::uam_binary() + " eval",
      case_line("d", "sam", std::string("[") + kTriangle + "," + kMoved + "]", "[0.3]"));
  // A generic coordinate printed to 17 digits has a mantissa of 17 digits.
  const std::size_t at = r.out.find("[[[") + 3;
  const std::string number = r.out.substr(at, r.out.find_first_of(",]", at) - at);
  std::size_t digits = 0;
  for (char ch : number.substr(0, number.find('e'))) digits += std::isdigit(ch) != 0;
  EXPECT_GE(digits, 16u) << number;  // 17 significant digits (a leading "0." adds one)
}

TEST(Eval, ReportsNonExistenceWithItsReason) {
  // A half turn composed with the stretch diag(2, 1/2): eigenvalues -2 and -0.5 of G1, each
  // with one eigenvector, so no real K on any branch (docs/math.md, "Every real UAM").
  const std::string in = case_line("stretched-half-turn", "uam-rest",
                                   R"([[[0,0],[1,0],[0,1]],[[0,0],[-2,0],[0,-0.5]]])") +
                         case_line("flat", "sam", R"([[[0,0],[1,0],[0,1]],[[0,0],[1,1],[2,2]]])");
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 0);  // valid lines, motions that do not exist
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_FALSE(a[0]["exists"].get<bool>());
  EXPECT_EQ(a[0]["reason"], "no-real-solution");
  EXPECT_NE(a[0]["message"].get<std::string>().find("eigenvalue -2"), std::string::npos);
  EXPECT_EQ(a[1]["reason"], "degenerate-pose");
  EXPECT_NE(a[1]["message"].get<std::string>().find("collinear"), std::string::npos);
}

// A half turn about (1/2, 1/2) has G1 = -I: no principal arccosh (-1 is the branch point), but
// every eigenvalue -1 takes theta = i pi: K = -pi^2 I, A(t) = cos(pi t) I about the centre
// (through it at t = 1/2), the least-measure real UAM, which the answer now is. With
// "branches": "all" the other turns follow as families (two eigenvectors for -1).
TEST(Eval, AHalfTurnFromRestPassesThroughItsCentre) {
  const std::string poses = R"([[[0,0],[1,0],[0,1]],[[1,1],[0,1],[1,0]]])";
  const std::string in = R"({"id": 1, "method": "uam-rest", "poses": )" + poses +
                         R"(, "times": [0.5, 0.25]})"
                         "\n" +
                         R"({"id": 2, "method": "uam-rest", "poses": )" + poses +
                         R"(, "times": [0.5], "branches": "all"})"
                         "\n";
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 0);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_TRUE(a[0]["exists"].get<bool>()) << r.out;
  const double c = std::cos(std::numbers::pi / 4);
  for (int p = 0; p < 3; ++p) {
    const double x0 = p == 1 ? 1.0 : 0.0, y0 = p == 2 ? 1.0 : 0.0;
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(a[0]["frames"][0][p][k].get<double>(), 0.5, 1e-12);  // every vertex at the centre
      EXPECT_NEAR(a[0]["frames"][1][p][k].get<double>(), 0.5 + c * ((k ? y0 : x0) - 0.5), 1e-12);
    }
  }
  const auto& motions = a[1]["motions"];
  ASSERT_GE(motions.size(), 2u);
  EXPECT_TRUE(motions[0]["default"].get<bool>());
  EXPECT_FALSE(motions[0].contains("family"));
  EXPECT_EQ(motions[0]["frames"][0], a[0]["frames"][0]);
  for (std::size_t i = 1; i < motions.size(); ++i) {
    EXPECT_FALSE(motions[i]["default"].get<bool>());
    EXPECT_GE(motions[i]["measure"].get<double>(), motions[i - 1]["measure"].get<double>());
  }
  EXPECT_TRUE(std::any_of(motions.begin(), motions.end(), [](const json& m) {
    return m.contains("family") && m["family"]["parameters"] == 2;
  }));
}

// "branches": "all" lists the turns of a rotation by 100 degrees from rest: the principal one
// (default, the same bytes as without "branches") and arccosh + 2 pi i k for k = +-1, +-2.
TEST(Eval, AllBranchesListEveryTurnWithThePrincipalAsDefault) {
  const double a = 100.0 * std::numbers::pi / 180.0, ca = std::cos(a), sa = std::sin(a);
  std::ostringstream poses;
  poses.precision(17);
  poses << "[[[0,0],[1,0],[0,1]],[[0,0],[" << ca << "," << sa << "],[" << -sa << "," << ca << "]]]";
  const std::string in = R"({"id": 1, "method": "uam-rest", "poses": )" + poses.str() +
                         R"(, "times": [0.3, 1.7]})"
                         "\n" +
                         R"({"id": 2, "method": "uam-rest", "poses": )" + poses.str() +
                         R"(, "times": [0.3, 1.7], "branches": "all"})"
                         "\n" +
                         R"({"id": 3, "method": "uam-rest", "poses": )" + poses.str() +
                         R"(, "times": [0.3], "branches": "all", "bound": 0})"
                         "\n" +
                         R"({"id": 4, "method": "sam", "poses": )" + poses.str() +
                         R"(, "times": [0.3], "branches": "all"})"
                         "\n" +
                         R"({"id": 5, "method": "uam-rest", "poses": )" + poses.str() +
                         R"(, "times": [0.3], "branches": "all", "bound": -1})"
                         "\n";
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 2);  // lines 4 and 5 are invalid
  const auto ans = answers(r.out);
  ASSERT_EQ(ans.size(), 5u);
  const auto& motions = ans[1]["motions"];
  ASSERT_EQ(motions.size(), 5u) << r.out;
  std::vector<int> ks;
  for (const auto& m : motions) ks.push_back(m["branch"]["index"][0].get<int>());
  std::sort(ks.begin(), ks.end());
  EXPECT_EQ(ks, (std::vector<int>{-2, -1, 0, 1, 2}));
  EXPECT_TRUE(motions[0]["default"].get<bool>());
  EXPECT_EQ(motions[0]["branch"]["index"][0], 0);
  EXPECT_EQ(motions[0]["frames"], ans[0]["frames"]);  // byte for byte, as numbers
  EXPECT_EQ(ans[2]["motions"].size(), 1u);
  EXPECT_EQ(ans[3]["reason"], "invalid-input");
  EXPECT_EQ(ans[4]["reason"], "invalid-input");
}

// "branches": "all" for order-3: every motion Newton reaches, each through the four poses, the
// default the same bytes as without "branches", complete false (no enumeration proves the list
// whole); "bound" is not taken.
TEST(Eval, AllOrderThreeMotionsMeetThePosesWithTheDefaultAmongThem) {
  const std::string poses =
      "[[[0,0],[1,0],[0.2,0.9]],[[0.1,0.0],[1.1,0.15],[0.15,0.92]],[[0.2,0.0],[1.2,0.3],[0.1,0.95]]"
      ","
      "[[0.5,0.1],[1.4,0.6],[0.1,1.0]]]";
  const std::string times = R"(, "times": [0, 0.3333333333333333, 0.6666666666666666, 1])";
  const std::string in = R"({"id": 1, "method": "order-3", "poses": )" + poses + times + "}\n" +
                         R"({"id": 2, "method": "order-3", "poses": )" + poses + times +
                         R"(, "branches": "all"})" + "\n" +
                         R"({"id": 3, "method": "order-3", "poses": )" + poses + times +
                         R"(, "branches": "all", "bound": 1})" + "\n";
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 2);  // line 3 is invalid
  const auto ans = answers(r.out);
  ASSERT_EQ(ans.size(), 3u);
  ASSERT_TRUE(ans[0]["exists"].get<bool>()) << r.out;
  ASSERT_TRUE(ans[1]["exists"].get<bool>()) << r.out;
  EXPECT_FALSE(ans[1]["complete"].get<bool>());
  EXPECT_NE(ans[1]["searched"].get<std::string>().find("no proof"), std::string::npos);
  const json p = json::parse(poses);
  int defaults = 0;
  for (const auto& m : ans[1]["motions"]) {
    if (m["default"].get<bool>()) {
      ++defaults;
      EXPECT_EQ(m["frames"], ans[0]["frames"]);
    }
    for (int k = 0; k < 4; ++k)
      for (int v = 0; v < 3; ++v)
        for (int c = 0; c < 2; ++c)
          EXPECT_NEAR(m["frames"][k][v][c].get<double>(), p[k][v][c].get<double>(), 1e-12);
  }
  EXPECT_EQ(defaults, 1);
  EXPECT_EQ(ans[2]["reason"], "invalid-input");
  EXPECT_NE(ans[2]["message"].get<std::string>().find("not taken by order-3"), std::string::npos);
}

// Every malformed line is answered with invalid-input and a message naming the problem; the
// valid lines around it are still answered; the exit status is 2.
TEST(Eval, MalformedLinesGetInvalidInputAndTheRestIsAnswered) {
  const std::string good =
      case_line("ok", "sam", std::string("[") + kTriangle + "," + kMoved + "]");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{not json", "not valid JSON"},
      {R"({"id": "big", "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1e999]]], "times": [0]})",
       "out of the range"},
      {"[1, 2]", "not a JSON object"},
      {R"({"id": "m", "method": "spline", "poses": [], "times": []})", "unknown method"},
      {R"({"id": "n", "method": "uam-mid", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]], "times": [0]})",
       "takes 3 poses"},
      {R"({"id": "p", "method": "sam", "poses": [[[0,0],[1,0]],[[0,0],[1,0]]], "times": [0]})",
       "has 2 points"},
      {R"({"id": "q", "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0,0],[1,0,0],[0,1,0],[0,0,1]]], "times": [0]})",
       "mixed dimensions"},
      {R"({"id": "r", "method": "sam", "poses": [[[0,0],[1,0],[0,"x"]],[[0,0],[1,0],[0,1]]], "times": [0]})",
       "not a number"},
      {R"({"id": "s", "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]], "times": [0, null]})",
       "times[1]"},
      {R"({"id": "t", "poses": [], "times": []})", "\"method\""},
      {R"({"id": "u", "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]]})",
       "\"times\""},
      {R"({"id": "v", "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0,5],[0,1]]], "times": [0]})",
       "point 1"},
      {R"({"id": "w", "method": "polyuam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]], "times": [0]})",
       "at least 4 poses"},
      {R"({"id": "x", "method": "lerp", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]], "times": [1.5]})",
       "defined on [0, 1]"},
      {R"({"id": "y", "method": "bisam", "solver": "matfun", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]],[[0,0],[1,0],[0,1]]], "times": [0]})",
       "matfun solver takes"},
      {"", "not valid JSON"},
      // Found by the eval_line fuzzer: invalid UTF-8 echoed in the parser's message made the
      // JSON writer throw and `uam eval` abort.
      {"{\"id\": \"\xff\", \"method\": \xff}", "not valid JSON"},
  };
  std::string in = good;
  for (const auto& [line, _] : bad) in += line + "\n" + good;
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 2);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 2 * bad.size() + 1);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_TRUE(a[2 * i]["exists"].get<bool>());
    const json& x = a[2 * i + 1];
    EXPECT_FALSE(x["exists"].get<bool>()) << bad[i].first;
    EXPECT_EQ(x["reason"], "invalid-input") << bad[i].first;
    EXPECT_NE(x["message"].get<std::string>().find(bad[i].second), std::string::npos)
        << bad[i].first << " -> " << x["message"];
  }
  EXPECT_TRUE(a.back()["exists"].get<bool>());
  EXPECT_EQ(a[2 * 3 + 1]["id"], "m");  // ids are echoed when they can be read
}

TEST(Eval, UnknownFieldsAreIgnoredAndIdsOfAnyTypeAreEchoed) {
  const auto r = testing::run_process(
      testing::uam_binary() + " eval",
      R"({"id": 42, "category": "x", "dim": 2, "method": "sam", "poses": [[[0,0],[1,0],[0,1]],[[0,0],[2,0],[0,2]]], "times": [0.5]})"
      "\n");
  EXPECT_EQ(r.exit_status, 0);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0]["id"], 42);
  EXPECT_TRUE(a[0]["exists"].get<bool>());
  EXPECT_NEAR(a[0]["frames"][0][1][0].get<double>(), std::sqrt(2.0), 1e-15);  // 2^(1/2)
}

// "key_times" declares when uam-mid meets its poses (solver/key_times.hpp). At (0, 1/2, 1) the
// answer is the one without it, byte for byte; elsewhere the frames at the key times are the
// poses, in the key times' own units.
TEST(Eval, KeyTimesPlaceThePosesAndAtOneHalfChangeNothing) {
  const std::string poses = std::string("[") + kTriangle + "," + kMid + "," + kMoved + "]";
  const std::string plain = case_line("k", "uam-mid", poses, "[-0.5, 0, 0.25, 0.5, 1, 1.5]");
  std::string keyed = plain;
  keyed.insert(keyed.rfind('}'), R"(, "key_times": [0, 0.5, 1])");
  std::string shifted = case_line("s", "uam-mid", poses, "[2, 2.6, 4]");
  shifted.insert(shifted.rfind('}'), R"(, "key_times": [2, 2.6, 4])");
  const auto r = testing::run_process(testing::uam_binary() + " eval", plain + keyed + shifted);
  EXPECT_EQ(r.exit_status, 0);
  std::istringstream lines(r.out);
  std::string first, second, third;
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  EXPECT_EQ(first, second);
  const json a = json::parse(third);
  ASSERT_TRUE(a["exists"].get<bool>()) << third;
  const json p[] = {json::parse(kTriangle), json::parse(kMid), json::parse(kMoved)};
  for (int f = 0; f < 3; ++f)
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(a["frames"][f][v][k].get<double>(), p[f][v][k].get<double>(), 1e-13);
}

TEST(Eval, BadKeyTimesAreInvalidInputWithAMessage) {
  const std::string poses = std::string("[") + kTriangle + "," + kMid + "," + kMoved + "]";
  const std::pair<std::string, std::string> cases[] = {
      {R"([0, 0.5])", "has 2 times; it takes one per pose (3)"},
      {R"([0, 0.5, 1, 2])", "has 4 times"},
      {R"([0, 0, 1])", "must increase: key_times[1] = 0 is not above key_times[0] = 0"},
      {R"([0, 1, 0.5])", "must increase"},
      {R"([0, "a", 1])", "key_times[1] is not a number"},
      {R"([0, 0.5, 1e999])", "out of the range of double"},
      {R"({"a": 1})", "is not a list"},
  };
  for (const auto& [keys, message] : cases) {
    std::string line = case_line("x", "uam-mid", poses);
    line.insert(line.rfind('}'), R"(, "key_times": )" + keys);
    const auto r = testing::run_process(testing::uam_binary() + " eval", line);
    EXPECT_EQ(r.exit_status, 2) << keys;
    const auto a = answers(r.out);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0]["reason"], "invalid-input") << keys;
    EXPECT_NE(a[0]["message"].get<std::string>().find(message), std::string::npos)
        << keys << ": " << a[0]["message"];
  }
  std::string sam = case_line("y", "sam", std::string("[") + kTriangle + "," + kMoved + "]");
  sam.insert(sam.rfind('}'), R"(, "key_times": [0, 1])");
  const auto r = testing::run_process(testing::uam_binary() + " eval", sam);
  EXPECT_NE(r.out.find("is taken by uam-mid, uam-spline and order-3 only"), std::string::npos)
      << r.out;
  // uam-spline takes the same checks, for any number of poses.
  const std::string four =
      std::string("[") + kTriangle + "," + kMid + "," + kMoved + "," + kTriangle + "]";
  for (const auto& [keys, message] : std::vector<std::pair<std::string, std::string>>{
           {R"([0, 0.5, 1])", "has 3 times; it takes one per pose (4)"},
           {R"([0, 0.5, 0.5, 1])", "must increase"},
           {R"([0, 1, 2, 1e999])", "out of the range of double"}}) {
    std::string line = case_line("z", "uam-spline", four);
    line.insert(line.rfind('}'), R"(, "key_times": )" + keys);
    const auto bad = testing::run_process(testing::uam_binary() + " eval", line);
    EXPECT_EQ(bad.exit_status, 2) << keys;
    EXPECT_NE(bad.out.find(message), std::string::npos) << keys << ": " << bad.out;
  }
}

// uam-spline meets its poses at its key times (default: uniform over [0, 1]), and extends past
// its ends; its two-pose spline is the SAM, byte for byte.
TEST(Eval, UamSplineMeetsItsPosesAtItsKeyTimes) {
  const std::string four =
      std::string("[") + kTriangle + "," + kMid + "," + kMoved + "," + kTriangle + "]";
  std::string keyed = case_line("k", "uam-spline", four, "[-1, 0, 0.5, 2, 3, 4]");
  keyed.insert(keyed.rfind('}'), R"(, "key_times": [0, 0.5, 2, 3])");
  const std::string uniform =
      case_line("u", "uam-spline", four, "[0, 0.3333333333333333, 0.6666666666666666, 1]");
  const std::string two = std::string("[") + kTriangle + "," + kMoved + "]";
  const std::string in = keyed + uniform + case_line("s", "uam-spline", two, "[-0.5, 0.3, 1.2]") +
                         case_line("s", "sam", two, "[-0.5, 0.3, 1.2]");
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 0) << r.out;
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 4u);
  const json p[] = {json::parse(kTriangle), json::parse(kMid), json::parse(kMoved),
                    json::parse(kTriangle)};
  for (int line = 0; line < 2; ++line) {
    ASSERT_TRUE(a[line]["exists"].get<bool>()) << a[line];
    for (int f = 0; f < 4; ++f)
      for (int v = 0; v < 3; ++v)
        for (int k = 0; k < 2; ++k)
          EXPECT_NEAR(a[line]["frames"][line == 0 ? f + 1 : f][v][k].get<double>(),
                      p[f][v][k].get<double>(), 1e-13)
              << line << " " << f;
  }
  EXPECT_EQ(a[2]["frames"], a[3]["frames"]);
}

// "solver": "matfun" routes a case through Eigen's general matrix functions (any dimension);
// in 2D it agrees with the closed form, in 4D it meets its poses.
TEST(Eval, MatfunSolverAgreesInTwoDimensionsAndRunsInFour) {
  const std::string poses = std::string("[") + kTriangle + "," + kMid + "," + kMoved + "]";
  const std::string in =
      case_line("closed", "uam-mid", poses, "[0.3, 0.8]") +
      R"({"id": "general", "solver": "matfun", "method": "uam-mid", "poses": )" + poses +
      R"(, "times": [0.3, 0.8]})"
      "\n" +
      R"({"id": "4d", "solver": "matfun", "method": "sam", "poses": [[[0,0,0,0],[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], [[1,0,0,0],[1,1,0,0],[0,1,0.2,0],[1,0,1,0],[1,0,0,1.5]]], "times": [0, 1]})"
      "\n"
      R"({"id": "bad", "solver": "schur", "method": "sam", "poses": [], "times": []})"
      "\n";
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 2);  // the last line is invalid
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_TRUE(a[0]["exists"].get<bool>());
  ASSERT_TRUE(a[1]["exists"].get<bool>()) << a[1].dump();
  for (int t = 0; t < 2; ++t)
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 2; ++k)
        EXPECT_NEAR(a[0]["frames"][t][v][k].get<double>(), a[1]["frames"][t][v][k].get<double>(),
                    1e-11);
  ASSERT_TRUE(a[2]["exists"].get<bool>()) << a[2].dump();
  EXPECT_EQ(a[2]["frames"][1].size(), 5u);
  EXPECT_NEAR(a[2]["frames"][1][4][3].get<double>(), 1.5, 1e-12);  // P1 reached in 4D
  EXPECT_EQ(a[3]["reason"], "invalid-input");
  EXPECT_NE(a[3]["message"].get<std::string>().find("\"solver\""), std::string::npos);
}

// Every comparison motion is a method of `uam eval`: its frames are the motion's poses.
TEST(Eval, ComparisonMotionsAnswerThroughTheSameContract) {
  const std::string four =
      "[[[0,0],[1,0],[0,1]], [[1,0.5],[1.5,1.2],[0.4,1.1]], [[2,2],[2,3],[1,2]], "
      "[[3,1],[4,1],[3,2]]]";
  const std::string in =
      case_line("a", "polyuam", four, "[0, 0.5, 1]") +
      case_line("b", "lerp", "[[[0,0],[1,0],[0,1]], [[2,0],[4,0],[2,2]]]", "[0.5]") +
      case_line("c", "polar", "[[[0,0],[1,0],[0,1]], [[0,0],[-1,0],[0,1]]]");
  const auto r = testing::run_process(testing::uam_binary() + " eval", in);
  EXPECT_EQ(r.exit_status, 0);
  const auto a = answers(r.out);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_TRUE(a[0]["exists"].get<bool>());
  EXPECT_NEAR(a[0]["frames"][2][1][0].get<double>(), 4.0, 1e-12);  // P3 at t = 1
  ASSERT_TRUE(a[1]["exists"].get<bool>());
  EXPECT_EQ(a[1]["frames"][0][1][0].get<double>(), 2.5);  // (1 + 4) / 2
  EXPECT_FALSE(a[2]["exists"].get<bool>());               // a mirror image
  EXPECT_EQ(a[2]["reason"], "no-real-solution");
}

TEST(Eval, BadCommandLineIsAnErrorWithHelp) {
  const auto r = testing::run_process(testing::uam_binary() + " eval --no-such-flag 2>&1", "");
  EXPECT_NE(r.exit_status, 0);
  const auto h = testing::run_process(testing::uam_binary() + " --help", "");
  EXPECT_EQ(h.exit_status, 0);
  EXPECT_NE(h.out.find("eval"), std::string::npos);
  EXPECT_NE(h.out.find("demo"), std::string::npos);
}

}  // namespace
}  // namespace uam
