// The plain-line reader of `uam eval` (eval/eval_case.hpp) changes no answer: on the
// golden cases, on random lines of every method written in many JSON spellings, and on those
// lines damaged at random, eval_line equals the JSON reader's answer byte for byte, and the
// plain reader does take the documented form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <uam/eval.hpp>
#include <vector>

#include "comparison/catalog.hpp"
#include "eval/eval_case.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

void expect_same_answer(const std::string& line) {
  bool invalid = false, exists = false, invalid_json = false, exists_json = false;
  const std::string fast = eval_line(line, &invalid, &exists);
  const std::string reference = eval_line_by_json_reader(line, &invalid_json, &exists_json);
  ASSERT_EQ(fast, reference) << line;
  EXPECT_EQ(invalid, invalid_json) << line;
  EXPECT_EQ(exists, exists_json) << line;
}

TEST(EvalPlainReader, GoldenCasesAreReadPlainlyAndAnsweredAsByTheJsonReader) {
  std::ifstream in(std::string(UAM_GOLDEN_DIR) + "/cases.jsonl");
  std::string line;
  int lines = 0, plain = 0;
  while (std::getline(in, line)) {
    ++lines;
    plain += read_plain_case(line).has_value();
    expect_same_answer(line);
  }
  EXPECT_GT(lines, 50);
  EXPECT_EQ(plain, lines);  // extra fields ("category", "dim") are skipped, not declined
}

// Random lines: a method with its pose count, poses in general position written with varied
// number spellings (integers, exponents, signs, 17 digits, -0), ids of every kind, extra fields
// and whitespace.
class LineWriter {
 public:
  explicit LineWriter(unsigned seed) : rng_(seed) {}

  std::string line() {
    const auto& kinds = motion_kinds();
    const MotionKind& kind = kinds[pick(kinds.size())];
    const bool matfun = kind.closed_form && pick(4) == 0;
    const int d = matfun ? 1 + static_cast<int>(pick(4)) : 2 + static_cast<int>(pick(2));
    const int poses =
        kind.max_poses < 0 ? kind.min_poses + static_cast<int>(pick(3)) : kind.min_poses;
    std::vector<std::string> fields;
    fields.push_back(key("method") + quoted(kind.name));
    if (matfun) fields.push_back(key("solver") + quoted("matfun"));
    if (pick(3) > 0) fields.push_back(key("id") + id());
    std::ostringstream p;
    std::normal_distribution<double> n(0.0, 1.0);
    p << '[';
    for (int k = 0; k < poses; ++k) {
      p << (k ? "," : "") << space() << '[';
      for (int i = 0; i <= d; ++i) {
        p << (i ? "," : "") << '[';
        for (int c = 0; c < d; ++c) {
          const double unit = (i == c + 1) ? 1.0 : 0.0;
          p << (c ? "," : "") << space() << number(unit + 0.3 * n(rng_) + 0.2 * k);
        }
        p << ']';
      }
      p << ']';
    }
    p << ']';
    fields.push_back(key("poses") + p.str());
    std::ostringstream t;
    t << '[';
    const int times = static_cast<int>(pick(5));
    for (int i = 0; i < times; ++i) t << (i ? "," : "") << number(pick(2) ? i / 4.0 : -0.5 + i);
    t << ']';
    fields.push_back(key("times") + t.str());
    if (pick(2)) fields.push_back(key("category") + quoted("generic"));
    if (pick(3) == 0)
      fields.push_back(key("note") + R"({"a": [1, 2.5e3, true, null], "b": "x\ty"})");
    std::shuffle(fields.begin(), fields.end(), rng_);
    std::ostringstream out;
    out << space() << '{';
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << space() << fields[i];
    out << space() << '}' << space();
    return out.str();
  }

  std::size_t pick(std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
  }

  std::string number(double x) {
    std::ostringstream s;
    switch (pick(6)) {
      case 0:
        s.precision(17);
        s << x;
        break;
      case 1:
        s << std::scientific << x;
        break;
      case 2:
        s << static_cast<long long>(std::round(x * 4));  // an integer token
        break;
      case 3:
        s.precision(3);
        s << x * 1e-7;
        break;
      case 4:
        s << (x == 0.0 ? "-0" : "-0.0");
        break;
      default:
        s.precision(6);
        s << std::fixed << x;
    }
    return s.str();
  }

 private:
  std::string space() {
    static const char* kSpaces[] = {"", "", " ", "  ", "\t", "\r\n "};
    return kSpaces[pick(6)];
  }
  static std::string quoted(const std::string& text) {
    std::string q(1, '"');
    q.append(text).push_back('"');
    return q;
  }
  std::string key(const std::string& k) {
    std::ostringstream s;
    s << quoted(k) << space() << ':' << space();
    return s.str();
  }
  std::string id() {
    switch (pick(6)) {
      case 0:
        return std::to_string(pick(1000000));
      case 1:
        return std::to_string(-1 - static_cast<long long>(pick(1000)));
      case 2:
        return quoted(std::to_string(pick(1000)));
      case 3:
        return "\"with \\\"escapes\\\"\"";
      case 4:
        return "1.5";
      default:
        return "12345678901234567890123";
    }
  }

  std::mt19937_64 rng_;
};

// UAM_PLAIN_READER_LINES sets the number of random lines of the two tests below (default 3000).
int random_lines() { return testing::sample_count("UAM_PLAIN_READER_LINES", 3000); }

TEST(EvalPlainReader, RandomLinesOfEveryMethodAreAnsweredAsByTheJsonReader) {
  LineWriter w(testing::test_seed() + 81);
  int plain = 0;
  const int lines = random_lines();
  for (int i = 0; i < lines; ++i) {
    const std::string line = w.line();
    plain += read_plain_case(line).has_value();
    expect_same_answer(line);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // Most random lines are in the plain form (the exceptions: escaped, float and 23-digit ids).
  EXPECT_GT(plain, lines / 2);
}

// A line with "key_times" is the JSON reader's to check and word (eval/eval.cpp).
TEST(EvalPlainReader, DeclinesKeyTimes) {
  LineWriter w(testing::test_seed() + 83);
  for (int i = 0; i < 20; ++i) {
    std::string line = w.line();
    line.insert(line.rfind('}'), R"(, "key_times": [0, 0.5, 1])");
    EXPECT_FALSE(read_plain_case(line).has_value()) << line;
    expect_same_answer(line);
  }
}

TEST(EvalPlainReader, DamagedLinesAreAnsweredAsByTheJsonReader) {
  LineWriter w(testing::test_seed() + 82);
  const std::string alphabet = "{}[]\",:-+.eE0123456789 \\\"a\x01\x7f\xc3";
  for (int i = 0, lines = random_lines(); i < lines; ++i) {
    std::string line = w.line();
    for (int edits = 1 + static_cast<int>(w.pick(3)); edits > 0 && !line.empty(); --edits) {
      const std::size_t at = w.pick(line.size());
      switch (w.pick(4)) {
        case 0:
          line.erase(at, 1 + w.pick(3));
          break;
        case 1:
          line.insert(at, 1, alphabet[w.pick(alphabet.size())]);
          break;
        case 2:
          line[at] = alphabet[w.pick(alphabet.size())];
          break;
        default:  // a key given twice
          line.insert(line.find('{') + 1, R"("times": [0.5], )");
      }
    }
    expect_same_answer(line);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace uam
