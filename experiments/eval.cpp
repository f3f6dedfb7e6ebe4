#include "experiments/eval.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <istream>
#include <new>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "comparison/catalog.hpp"
#include "reference/matfun.hpp"
#include "solver/solve.hpp"

namespace uam {

namespace {

using nlohmann::json;

// Thrown for a line that does not follow the input format; its text is the message.
struct InputError {
  std::string message;
};

// A JSON string of arbitrary bytes: invalid UTF-8 (echoed from a malformed line) is replaced by
// U+FFFD instead of making the serializer throw.
std::string dump_text(const std::string& text) {
  return json(text).dump(-1, ' ', false, json::error_handler_t::replace);
}

void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

std::string failure_line(const std::string& id, const char* reason, const std::string& message) {
  return "{\"id\":" + id + ",\"exists\":false,\"reason\":\"" + reason +
         "\",\"message\":" + dump_text(message) + "}";
}

double finite_number(const json& v, const std::string& where) {
  if (!v.is_number()) throw InputError{where + " is not a number"};
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw InputError{where + " is not finite"};
  return x;
}

// The message for a line of `length` bytes, over kMaxLineBytes.
std::string too_long(std::size_t length) {
  return "the line has " + std::to_string(length) + " bytes, more than the " +
         std::to_string(kMaxLineBytes) + " a line may have";
}

// The depth of [ and { nesting outside strings, scanned before parsing: the parser and the
// value's destructor recurse once per level, so a line of 10^5 brackets would overflow the
// stack. Stops counting past kMaxNesting.
int nesting_depth(const std::string& line) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (const char c : line) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > kMaxNesting) break;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

// Largest dimension the general ("matfun") solver accepts.
constexpr int kMaxGeneralDimension = 16;

// Dimension of a pose: its number of points minus one, checked against its points' lengths.
// The closed form takes D = 2 or 3, the general solver 1 <= D <= kMaxGeneralDimension.
int pose_dimension(const json& pose, const std::string& where, bool general) {
  if (!pose.is_array() || pose.empty()) throw InputError{where + " is not a list of points"};
  const int d = static_cast<int>(pose.size()) - 1;
  if (!general && d != 2 && d != 3)
    throw InputError{where + " has " + std::to_string(pose.size()) +
                     " points; a pose has 3 (2D triangle) or 4 (3D tetrahedron)"};
  if (general && (d < 1 || d > kMaxGeneralDimension))
    throw InputError{where + " has " + std::to_string(pose.size()) +
                     " points; the matfun solver takes 2 to " +
                     std::to_string(kMaxGeneralDimension + 1)};
  for (std::size_t i = 0; i < pose.size(); ++i)
    if (!pose[i].is_array() || static_cast<int>(pose[i].size()) != d)
      throw InputError{where + " point " + std::to_string(i) + " is not a list of " +
                       std::to_string(d) + " numbers (a " + std::to_string(d) + "D pose has " +
                       std::to_string(d + 1) + " points)"};
  return d;
}

template <int D>
Vertices<D> read_pose(const json& pose, const std::string& where) {
  Vertices<D> v;
  for (int i = 0; i <= D; ++i)
    for (int k = 0; k < D; ++k)
      v(k, i) = finite_number(
          pose[i][k], where + " point " + std::to_string(i) + " coordinate " + std::to_string(k));
  return v;
}

// The answer line of an existing motion: its vertices (a D x (D+1) matrix per time, from
// `vertices_at`) to 17 digits; a pose beyond double range makes the line invalid input.
template <class VerticesAt>
std::string motion_line(const std::string& id, const std::vector<double>& times,
                        VerticesAt vertices_at) {
  std::string out = "{\"id\":" + id + ",\"exists\":true,\"frames\":[";
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto v = vertices_at(times[i]);
    if (!v.allFinite()) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "the pose at t = " << times[i] << " is beyond the range of double precision";
      throw InputError{msg.str()};
    }
    out += i ? ",[" : "[";
    for (Eigen::Index p = 0; p < v.cols(); ++p) {
      out += p ? ",[" : "[";
      for (Eigen::Index k = 0; k < v.rows(); ++k) {
        if (k) out += ',';
        append_number(out, v(k, p));
      }
      out += ']';
    }
    out += ']';
  }
  return out + "]}";
}

template <int D>
std::string answer(const std::string& id, Method method, const json& poses,
                   const std::vector<double>& times, bool* exists) {
  std::vector<Vertices<D>> vs;
  for (std::size_t p = 0; p < poses.size(); ++p)
    vs.push_back(read_pose<D>(poses[p], "pose " + std::to_string(p)));
  const Result<ClosedFormMotion<D>> motion = solve_closed_form<D>(method, vs);
  // Poses outside what double precision can relate are invalid input (exit status 2).
  if (!motion && motion.failure().reason == Reason::kInvalidInput)
    throw InputError{motion.failure().message};
  if (!motion)
    return failure_line(id, reason_name(motion.failure().reason), motion.failure().message);

  std::string out = motion_line(id, times, [&](double t) { return motion->vertices(t); });
  *exists = true;  // only once every frame is in range
  return out;
}

// The answer of a comparison motion (comparison/catalog.hpp), defined on t in [0, 1].
template <int D>
std::string comparison_answer(const std::string& id, const std::string& name, const json& poses,
                              const std::vector<double>& times, bool* exists) {
  std::vector<Vertices<D>> vs;
  for (std::size_t p = 0; p < poses.size(); ++p)
    vs.push_back(read_pose<D>(poses[p], "pose " + std::to_string(p)));
  for (std::size_t i = 0; i < times.size(); ++i)
    if (!(times[i] >= 0.0 && times[i] <= 1.0))
      throw InputError{"times[" + std::to_string(i) + "]: the comparison motion " + name +
                       " is defined on [0, 1] only"};
  const auto motion = make_motion<D>(name, vs);
  if (!motion && motion.failure().reason == Reason::kInvalidInput)
    throw InputError{motion.failure().message};
  if (!motion)
    return failure_line(id, reason_name(motion.failure().reason), motion.failure().message);
  // bisam's inner SAM is checked at sample times only (comparison/sam_splines.hpp): a time
  // between them where it does not exist gives no real pose.
  for (double t : times)
    if (!(*motion)->pose(t).allFinite()) {
      std::ostringstream msg;
      msg.precision(17);
      msg << name << " has no real pose at t = " << t
          << " (an inner SAM of its construction does not exist there)";
      return failure_line(id, "no-real-solution", msg.str());
    }
  std::string out =
      motion_line(id, times, [&](double t) { return vertices_of<D>((*motion)->pose(t)); });
  *exists = true;
  return out;
}

// The same answer through the general matrix-function path (reference/matfun.hpp), any D.
std::string general_answer(const std::string& id, Method method, const json& poses, int d,
                           const std::vector<double>& times, bool* exists) {
  std::vector<reference::DynamicMatrix> vs;
  for (std::size_t p = 0; p < poses.size(); ++p) {
    reference::DynamicMatrix v(d, d + 1);
    for (int i = 0; i <= d; ++i)
      for (int k = 0; k < d; ++k)
        v(k, i) = finite_number(poses[p][i][k], "pose " + std::to_string(p) + " point " +
                                                    std::to_string(i) + " coordinate " +
                                                    std::to_string(k));
    vs.push_back(v);
  }
  const auto motion = reference::matfun_solve(method, vs);
  if (!motion)
    return failure_line(id, reason_name(motion.failure().reason), motion.failure().message);
  std::string out = motion_line(id, times, [&](double t) { return motion->vertices(t); });
  *exists = true;  // only once every frame is in range
  return out;
}

}  // namespace

std::string eval_line(const std::string& line, bool* invalid, bool* exists) {
  *invalid = false;
  *exists = false;
  std::string id = "null";
  try {
    if (line.size() > kMaxLineBytes) throw InputError{too_long(line.size())};
    if (line.find('\0') != std::string::npos)
      throw InputError{"the line contains a NUL byte at offset " + std::to_string(line.find('\0'))};
    if (nesting_depth(line) > kMaxNesting)
      throw InputError{"the line nests lists and objects more than " + std::to_string(kMaxNesting) +
                       " levels deep"};
    json in;
    try {
      in = json::parse(line);
    } catch (const json::parse_error& e) {
      throw InputError{std::string("the line is not valid JSON: ") + e.what()};
    } catch (const json::out_of_range& e) {
      throw InputError{std::string("a number is out of the range of double: ") + e.what()};
    }
    if (!in.is_object()) throw InputError{"the line is not a JSON object"};
    if (in.contains("id")) id = in["id"].dump(-1, ' ', false, json::error_handler_t::replace);
    if (!in.contains("method") || !in["method"].is_string())
      throw InputError{"field \"method\" is missing or not a string"};
    const std::string name = in["method"].get<std::string>();
    const Result<const MotionKind*> named = kind_named(name);
    if (!named) throw InputError{named.failure().message};
    const MotionKind* kind = *named;
    const Method method = parse_method(name).value_or(Method::kSam);  // (closed forms only)
    bool general = false;  // "solver": "closed-form" (default) or "matfun"
    if (in.contains("solver")) {
      if (!in["solver"].is_string() || (in["solver"] != "closed-form" && in["solver"] != "matfun"))
        throw InputError{"field \"solver\" must be \"closed-form\" or \"matfun\""};
      general = in["solver"] == "matfun";
      if (general && !kind->closed_form)
        throw InputError{"the matfun solver takes sam, uam-rest and uam-mid only"};
    }
    if (!in.contains("poses") || !in["poses"].is_array())
      throw InputError{"field \"poses\" is missing or not a list"};
    const json& poses = in["poses"];
    if (poses.size() > kMaxPoses)
      throw InputError{"field \"poses\" has " + std::to_string(poses.size()) +
                       " poses, more than the " + std::to_string(kMaxPoses) + " a line may have"};
    if (auto fail = wrong_pose_count(*kind, poses.size())) throw InputError{fail->message};
    const int d = pose_dimension(poses[0], "pose 0", general);
    for (std::size_t p = 1; p < poses.size(); ++p)
      if (pose_dimension(poses[p], "pose " + std::to_string(p), general) != d)
        throw InputError{"pose " + std::to_string(p) + " is not " + std::to_string(d) +
                         "D like pose 0 (mixed dimensions)"};
    if (!in.contains("times") || !in["times"].is_array())
      throw InputError{"field \"times\" is missing or not a list"};
    if (in["times"].size() > kMaxTimes)
      throw InputError{"field \"times\" has " + std::to_string(in["times"].size()) +
                       " times, more than the " + std::to_string(kMaxTimes) + " a line may have"};
    std::vector<double> times;
    for (std::size_t i = 0; i < in["times"].size(); ++i)
      times.push_back(finite_number(in["times"][i], "times[" + std::to_string(i) + "]"));
    if (!kind->closed_form)
      return d == 2 ? comparison_answer<2>(id, name, poses, times, exists)
                    : comparison_answer<3>(id, name, poses, times, exists);
    std::string out = general  ? general_answer(id, method, poses, d, times, exists)
                      : d == 2 ? answer<2>(id, method, poses, times, exists)
                               : answer<3>(id, method, poses, times, exists);
    return out;
  } catch (const InputError& e) {
    *invalid = true;
    return failure_line(id, "invalid-input", e.message);
  } catch (const json::exception& e) {
    *invalid = true;
    return failure_line(id, "invalid-input", std::string("malformed input: ") + e.what());
  } catch (const std::bad_alloc&) {
    *invalid = true;
    return failure_line(id, "invalid-input",
                        "answering the line needs more memory than this process may have");
  }
}

namespace {

// Reads one line (without its newline) into *line, at most `limit` bytes of it: the rest of a
// longer line is skipped, not stored, and *length says how long it was. False at the end.
bool read_line(std::istream& in, std::string* line, std::size_t limit, std::size_t* length) {
  line->clear();
  *length = 0;
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return any;
    }
    any = true;
    if (c == '\n') return true;
    if (++*length <= limit) line->push_back(static_cast<char>(c));
  }
}

}  // namespace

EvalSummary run_eval(std::istream& in, std::ostream& out) {
  EvalSummary s;
  std::string line;
  std::size_t length = 0;
  while (read_line(in, &line, kMaxLineBytes, &length)) {
    bool invalid = false, exists = false;
    if (length > kMaxLineBytes) {
      invalid = true;
      out << failure_line("null", "invalid-input", too_long(length)) << '\n';
    } else {
      out << eval_line(line, &invalid, &exists) << '\n';
    }
    ++s.lines;
    s.invalid += invalid;
    s.exists += exists;
    if (!out) break;  // nobody reads the answers any more: stop computing them
  }
  out.flush();
  s.write_failed = !out;
  s.read_failed = in.bad();
  return s;
}

}  // namespace uam
