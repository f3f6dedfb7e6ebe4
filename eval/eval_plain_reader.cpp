// The plain-line reader of `uam eval` (eval_case.hpp): a strict scanner for the documented
// form of a case, which declines (returns nothing) on anything else so that the JSON reader
// answers it. It must never accept a line the JSON reader would read differently: its
// numbers convert as nlohmann::json's do (an integer token through int64, any other through a
// correctly rounded decimal conversion), ids are kept only where their JSON text is what the
// JSON writer prints, and a key given twice declines.
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

#include "eval/eval_case.hpp"

namespace uam {

namespace {

// Nesting allowed inside an ignored field: deeper ones go to the JSON reader.
constexpr int kMaxSkippedDepth = 8;
// Longest integer token converted through int64 (10^18 < 2^63).
constexpr std::size_t kMaxIntegerDigits = 18;
// Coordinates of the largest pose: D + 1 points of D numbers.
constexpr std::size_t kMaxPoseNumbers = (kMaxMatfunDimension + 1) * kMaxMatfunDimension;

class Scanner {
 public:
  explicit Scanner(std::string_view s) : s_(s) {}

  void space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n'))
      ++i_;
  }
  bool at_end() {
    space();
    return i_ == s_.size();
  }
  bool take(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool peek(char c) {
    space();
    return i_ < s_.size() && s_[i_] == c;
  }

  // A string of printable ASCII without escapes; its text without the quotes.
  std::optional<std::string_view> plain_string() {
    if (!take('"')) return std::nullopt;
    const std::size_t start = i_;
    for (; i_ < s_.size(); ++i_) {
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') return s_.substr(start, i_++ - start);
      if (c == '\\' || c < 0x20 || c > 0x7e) return std::nullopt;
    }
    return std::nullopt;
  }

  // A JSON number token (RFC 8259 grammar), its text; *integer when it has neither fraction
  // nor exponent.
  std::optional<std::string_view> number_token(bool* integer) {
    space();
    const std::size_t start = i_;
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    if (i_ >= s_.size()) return std::nullopt;
    if (s_[i_] == '0') {
      ++i_;
    } else if (s_[i_] >= '1' && s_[i_] <= '9') {
      while (i_ < s_.size() && digit(s_[i_])) ++i_;
    } else {
      return std::nullopt;
    }
    *integer = true;
    if (i_ < s_.size() && s_[i_] == '.') {
      *integer = false;
      if (++i_ >= s_.size() || !digit(s_[i_])) return std::nullopt;
      while (i_ < s_.size() && digit(s_[i_])) ++i_;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      *integer = false;
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (i_ >= s_.size() || !digit(s_[i_])) return std::nullopt;
      while (i_ < s_.size() && digit(s_[i_])) ++i_;
    }
    return s_.substr(start, i_ - start);
  }

  // A number as nlohmann::json reads it into a double: an integer token through int64, any
  // other correctly rounded. Declines overflow, underflow and subnormals (the JSON reader
  // words or rounds those its own way).
  std::optional<double> number() {
    bool integer = false;
    const auto token = number_token(&integer);
    if (!token) return std::nullopt;
    const char* first = token->data();
    const char* last = first + token->size();
    if (integer) {
      const std::size_t digits = token->size() - (token->front() == '-' ? 1 : 0);
      if (digits > kMaxIntegerDigits) return std::nullopt;
      std::int64_t n = 0;
      if (std::from_chars(first, last, n).ec != std::errc()) return std::nullopt;
      return static_cast<double>(n);
    }
    double x = 0.0;
    const auto r = std::from_chars(first, last, x);
    if (r.ec != std::errc() || r.ptr != last) return std::nullopt;
    if (!std::isfinite(x) || (x != 0.0 && !std::isnormal(x))) return std::nullopt;
    if (x == 0.0 && !zero_token(*token)) return std::nullopt;  // an underflow to zero
    return x;
  }

  // [n, n, ...] into *out (appended).
  bool numbers(std::vector<double>* out, std::size_t limit) {
    if (!take('[')) return false;
    if (take(']')) return true;
    do {
      const auto x = number();
      if (!x || out->size() >= limit) return false;
      out->push_back(*x);
    } while (take(','));
    return take(']');
  }

  // Any JSON value of ASCII text, not kept.
  bool skip_value(int depth) {
    if (depth > kMaxSkippedDepth) return false;
    space();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '"') return skip_string();
    if (c == '[' || c == '{') {
      const char close = c == '[' ? ']' : '}';
      ++i_;
      if (take(close)) return true;
      do {
        if (c == '{' && (!skip_string_at() || !take(':'))) return false;
        if (!skip_value(depth + 1)) return false;
      } while (take(','));
      return take(close);
    }
    for (std::string_view word : {"true", "false", "null"})
      if (s_.substr(i_, word.size()) == word) {
        i_ += word.size();
        return true;
      }
    bool integer = false;
    return number_token(&integer).has_value();
  }

 private:
  static bool digit(char c) { return c >= '0' && c <= '9'; }
  // A decimal token whose value is exactly zero (all its significand digits are 0).
  static bool zero_token(std::string_view t) {
    for (char c : t) {
      if (c == 'e' || c == 'E') break;
      if (c >= '1' && c <= '9') return false;
    }
    return true;
  }
  bool skip_string_at() {
    space();
    return i_ < s_.size() && s_[i_] == '"' && skip_string();
  }
  // A string of printable ASCII with JSON's escapes but \u.
  bool skip_string() {
    ++i_;  // the opening quote
    for (; i_ < s_.size(); ++i_) {
      const unsigned char c = static_cast<unsigned char>(s_[i_]);
      if (c == '"') {
        ++i_;
        return true;
      }
      if (c < 0x20 || c > 0x7e) return false;
      if (c != '\\') continue;
      // \uXXXX declines: the JSON reader checks that surrogates pair up.
      if (++i_ >= s_.size()) return false;
      const char e = s_[i_];
      if (e != '"' && e != '\\' && e != '/' && e != 'b' && e != 'f' && e != 'n' && e != 'r' &&
          e != 't')
        return false;
    }
    return false;
  }

  std::string_view s_;
  std::size_t i_ = 0;
};

// [[x, y(, z)], ...] of D + 1 points into a D x (D + 1) matrix; D from the first pose.
// Any D up to kMaxMatfunDimension: the solver, which may come later, decides (read_plain_case).
bool read_pose(Scanner* s, int* dimension, Eigen::MatrixXd* pose) {
  std::array<double, kMaxPoseNumbers> coordinates;
  std::array<int, kMaxMatfunDimension + 2> lengths;
  std::size_t count = 0;
  int points = 0;
  if (!s->take('[')) return false;
  do {
    if (points == static_cast<int>(lengths.size()) || !s->take('[')) return false;
    const std::size_t before = count;
    if (!s->peek(']')) {
      do {
        const auto x = s->number();
        if (!x || count == coordinates.size()) return false;
        coordinates[count++] = *x;
      } while (s->take(','));
    }
    if (!s->take(']')) return false;
    lengths[static_cast<std::size_t>(points++)] = static_cast<int>(count - before);
  } while (s->take(','));
  if (!s->take(']')) return false;
  const int d = points - 1;
  if (*dimension == 0) *dimension = d;
  if (d != *dimension) return false;
  if (d < 1 || d > kMaxMatfunDimension) return false;
  for (int i = 0; i < points; ++i)
    if (lengths[static_cast<std::size_t>(i)] != d) return false;
  *pose = Eigen::Map<const Eigen::MatrixXd>(coordinates.data(), d, d + 1);
  return true;
}

}  // namespace

std::optional<EvalRequest> read_plain_case(std::string_view line) {
  if (line.size() > kMaxLineBytes) return std::nullopt;
  Scanner s(line);
  if (!s.take('{')) return std::nullopt;
  EvalRequest c;
  std::optional<std::string_view> method, solver;
  bool have_id = false, have_poses = false, have_times = false;
  // The poses may come before the solver: their dimension is checked at the end.
  int dimension = 0;
  if (!s.take('}')) {
    do {
      const auto key = s.plain_string();
      if (!key || !s.take(':')) return std::nullopt;
      if (*key == "id") {
        if (have_id) return std::nullopt;
        have_id = true;
        if (s.peek('"')) {
          const auto text = s.plain_string();
          if (!text) return std::nullopt;
          c.id.assign(1, '"').append(*text).push_back('"');
        } else {
          bool integer = false;
          const auto token = s.number_token(&integer);
          if (!token || !integer || token->size() > kMaxIntegerDigits || *token == "-0")
            return std::nullopt;
          c.id = std::string(*token);
        }
      } else if (*key == "method") {
        if (method) return std::nullopt;
        method = s.plain_string();
        if (!method) return std::nullopt;
      } else if (*key == "solver") {
        if (solver) return std::nullopt;
        solver = s.plain_string();
        if (!solver) return std::nullopt;
      } else if (*key == "poses") {
        if (have_poses) return std::nullopt;
        have_poses = true;
        if (!s.take('[')) return std::nullopt;
        c.problem.poses.reserve(3);
        if (!s.peek(']')) {
          do {
            Eigen::MatrixXd pose;
            if (c.problem.poses.size() >= kMaxPoses || !read_pose(&s, &dimension, &pose))
              return std::nullopt;
            c.problem.poses.push_back(std::move(pose));
          } while (s.take(','));
        }
        if (!s.take(']')) return std::nullopt;
      } else if (*key == "times") {
        if (have_times) return std::nullopt;
        have_times = true;
        c.times.reserve(8);
        if (!s.numbers(&c.times, kMaxTimes)) return std::nullopt;
      } else if (*key == "key_times" || *key == "branches" || *key == "bound" || *key == "order") {
        // checked and worded by the JSON reader
        return std::nullopt;
      } else if (!s.skip_value(0)) {  // other fields are ignored, as by the JSON reader
        return std::nullopt;
      }
    } while (s.take(','));
    if (!s.take('}')) return std::nullopt;
  }
  if (!s.at_end() || !method || !have_poses || !have_times) return std::nullopt;
  c.problem.method = std::string(*method);
  const std::optional<Solver> chosen = solver ? parse_solver(*solver) : Solver::kClosedForm;
  if (!chosen) return std::nullopt;
  c.problem.solver = *chosen;
  if (*chosen == Solver::kClosedForm && dimension != 2 && dimension != 3) return std::nullopt;
  if (check_method(c.problem.method, *chosen) ||
      check_pose_count(*find_method(c.problem.method), c.problem.poses.size()) ||
      check_order(*find_method(c.problem.method), 0))
    return std::nullopt;
  return c;
}

}  // namespace uam
