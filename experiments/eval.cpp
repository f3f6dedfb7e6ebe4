#include "experiments/eval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <istream>
#include <memory>
#include <new>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <system_error>

#include "comparison/catalog.hpp"
#include "experiments/eval_case.hpp"
#include "io/number_text.hpp"
#include "parallel/parallel_for.hpp"
#include "reference/matfun.hpp"
#include "solver/branches.hpp"
#include "solver/key_times.hpp"
#include "solver/solve.hpp"
#include "solver/uam_spline.hpp"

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
  char buf[kNumberTextRoom];
  out.append(buf, write_17_digits(buf, x));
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

// The D x (D + 1) matrix of a pose whose shape pose_dimension() has checked.
Eigen::MatrixXd read_pose(const json& pose, int d, const std::string& where) {
  Eigen::MatrixXd v(d, d + 1);
  for (int i = 0; i <= d; ++i)
    for (int k = 0; k < d; ++k)
      v(k, i) = finite_number(
          pose[i][k], where + " point " + std::to_string(i) + " coordinate " + std::to_string(k));
  return v;
}

// `out` followed by a motion's frames: its vertices (a D x (D+1) matrix per time, from
// `vertices_at`) to 17 digits; a pose beyond double range makes the line invalid input.
template <class VerticesAt>
std::string append_frames(std::string out, const std::vector<double>& times,
                          VerticesAt vertices_at) {
  out += '[';
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto v = vertices_at(times[i]);
    // A number takes at most 24 characters and its separator; a frame adds 2 per point.
    if (i == 0)
      out.reserve(out.size() +
                  times.size() * static_cast<std::size_t>(25 * v.size() + 2 * v.cols() + 3) + 2);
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
  return out + "]";
}

// The answer line of an existing motion (append_frames).
template <class VerticesAt>
std::string motion_line(const std::string& id, const std::vector<double>& times,
                        VerticesAt vertices_at) {
  return append_frames("{\"id\":" + id + ",\"exists\":true,\"frames\":", times, vertices_at) + "}";
}

// The answer of a closed-form method. With key times (t0, t1, t2), uam-mid only, the motion is
// the UAM through the poses at s = 0, tau, 1 (solver/key_times.hpp), framed at
// s = (t - t0) / (t2 - t0).
template <int D>
std::string answer(const std::string& id, Method method, const std::vector<Vertices<D>>& vs,
                   const std::vector<double>& key_times, const std::vector<double>& times,
                   bool* exists) {
  const bool keyed = !key_times.empty();
  const Result<ClosedFormMotion<D>> motion =
      keyed ? solve_uam_at_tau<D>(vs, key_time_fraction({key_times[0], key_times[1], key_times[2]}))
            : solve_closed_form<D>(method, vs);
  // Poses outside what double precision can relate are invalid input (exit status 2).
  if (!motion && motion.failure().reason == Reason::kInvalidInput)
    throw InputError{motion.failure().message};
  if (!motion)
    return failure_line(id, reason_name(motion.failure().reason), motion.failure().message);
  const double t0 = keyed ? key_times.front() : 0.0;
  const double span = keyed ? key_times.back() - t0 : 1.0;
  std::string out = motion_line(
      id, times, [&](double t) { return motion->vertices(keyed ? (t - t0) / span : t); });
  *exists = true;  // only once every frame is in range
  return out;
}

// [[re, im], ...] of complex numbers, to 17 digits.
void append_complex_list(std::string& out, const std::vector<cplx>& values) {
  out += '[';
  for (std::size_t j = 0; j < values.size(); ++j) {
    out += j ? ",[" : "[";
    append_number(out, values[j].real());
    out += ',';
    append_number(out, values[j].imag());
    out += ']';
  }
  out += ']';
}

// The answer with every real UAM (solver/branches.hpp, key_times.hpp): {"id", "exists": true,
// "motions": [{"frames", "branch", "measure", "default", ("family")}, ...], "complete",
// "searched"}, the motions in increasing measure; "branch" gives the arccosh index and value
// at each eigenvalue of G1 or c (none at key times off 1/2).
template <int D>
std::string all_branches_answer(const EvalCase& c, Method method, bool* exists) {
  const std::vector<Vertices<D>> vs = fixed_poses<D>(c);
  const bool keyed = !c.key_times.empty();
  const double tau =
      keyed ? key_time_fraction({c.key_times[0], c.key_times[1], c.key_times[2]}) : 0.5;
  // (A "bound" is refused with key times, so c.bound is the default there.)
  const Result<BranchSet<D>> all =
      keyed ? solve_all_uam_at_tau<D>(vs, tau) : solve_all_closed_form<D>(method, vs, c.bound);
  if (!all && all.failure().reason == Reason::kInvalidInput)
    throw InputError{all.failure().message};
  if (!all) return failure_line(c.id, reason_name(all.failure().reason), all.failure().message);
  const double t0 = keyed ? c.key_times.front() : 0.0;
  const double span = keyed ? c.key_times.back() - t0 : 1.0;
  std::string out = "{\"id\":" + c.id + ",\"exists\":true,\"motions\":[";
  for (std::size_t i = 0; i < all->motions.size(); ++i) {
    const BranchMotion<D>& b = all->motions[i];
    out += i ? ",{\"frames\":" : "{\"frames\":";
    out = append_frames(std::move(out), c.times,
                        [&](double t) { return b.motion.vertices(keyed ? (t - t0) / span : t); });
    if (!b.index.empty()) {
      out += ",\"branch\":{\"index\":[";
      for (std::size_t j = 0; j < b.index.size(); ++j) {
        if (j) out += ',';
        out += std::to_string(b.index[j]);
      }
      out += "],\"eigenvalue\":";
      append_complex_list(out, b.eigenvalue);
      out += ",\"arccosh\":";
      append_complex_list(out, b.root);
      out += '}';
    }
    out += ",\"measure\":";
    append_number(out, b.measure);
    out += b.is_default ? ",\"default\":true" : ",\"default\":false";
    if (b.family_parameters > 0)
      out += ",\"family\":{\"parameters\":" + std::to_string(b.family_parameters) +
             ",\"description\":" + json(b.family).dump() + "}";
    out += '}';
  }
  out += std::string("],\"complete\":") + (all->complete ? "true" : "false") + ",\"searched\":" +
         json(all->searched).dump(-1, ' ', false, json::error_handler_t::replace) + "}";
  *exists = true;
  return out;
}

// The answer of uam-spline (solver/uam_spline.hpp) at its key times (default: uniform over
// [0, 1]); its end pieces extend it to any t.
template <int D>
std::string spline_answer(const std::string& id, const std::vector<Vertices<D>>& vs,
                          const std::vector<double>& key_times, const std::vector<double>& times,
                          bool* exists) {
  const Result<UamSpline<D>> spline = solve_uam_spline<D>(vs, key_times);
  if (!spline && spline.failure().reason == Reason::kInvalidInput)
    throw InputError{spline.failure().message};
  if (!spline)
    return failure_line(id, reason_name(spline.failure().reason), spline.failure().message);
  std::string out = motion_line(id, times, [&](double t) { return spline->vertices(t); });
  *exists = true;
  return out;
}

// The answer of a comparison motion (comparison/catalog.hpp), defined on t in [0, 1].
template <int D>
std::string comparison_answer(const std::string& id, const std::string& name,
                              const std::vector<Vertices<D>>& vs, const std::vector<double>& times,
                              bool* exists) {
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
std::string general_answer(const std::string& id, Method method,
                           const std::vector<Eigen::MatrixXd>& vs, const std::vector<double>& times,
                           bool* exists) {
  const auto motion = reference::matfun_solve(method, vs);
  if (!motion)
    return failure_line(id, reason_name(motion.failure().reason), motion.failure().message);
  std::string out = motion_line(id, times, [&](double t) { return motion->vertices(t); });
  *exists = true;  // only once every frame is in range
  return out;
}

}  // namespace

namespace {

// The case of any line, read by nlohmann::json, or the InputError that words what is wrong with
// it, checked in the order the contract documents; *id is set as soon as the line gives one.
EvalCase read_json_case(const std::string& line, std::string* id) {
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
  EvalCase c;
  if (in.contains("id")) *id = c.id = in["id"].dump(-1, ' ', false, json::error_handler_t::replace);
  if (!in.contains("method") || !in["method"].is_string())
    throw InputError{"field \"method\" is missing or not a string"};
  const Result<const MotionKind*> named = kind_named(in["method"].get<std::string>());
  if (!named) throw InputError{named.failure().message};
  c.kind = *named;
  if (in.contains("solver")) {  // "closed-form" (the default) or "matfun"
    if (!in["solver"].is_string() || (in["solver"] != "closed-form" && in["solver"] != "matfun"))
      throw InputError{"field \"solver\" must be \"closed-form\" or \"matfun\""};
    c.general = in["solver"] == "matfun";
    if (c.general && !c.kind->closed_form)
      throw InputError{"the matfun solver takes sam, uam-rest and uam-mid only"};
  }
  if (!in.contains("poses") || !in["poses"].is_array())
    throw InputError{"field \"poses\" is missing or not a list"};
  const json& poses = in["poses"];
  if (poses.size() > kMaxPoses)
    throw InputError{"field \"poses\" has " + std::to_string(poses.size()) +
                     " poses, more than the " + std::to_string(kMaxPoses) + " a line may have"};
  if (auto fail = wrong_pose_count(*c.kind, poses.size())) throw InputError{fail->message};
  c.dimension = pose_dimension(poses[0], "pose 0", c.general);
  for (std::size_t p = 1; p < poses.size(); ++p)
    if (pose_dimension(poses[p], "pose " + std::to_string(p), c.general) != c.dimension)
      throw InputError{"pose " + std::to_string(p) + " is not " + std::to_string(c.dimension) +
                       "D like pose 0 (mixed dimensions)"};
  if (!in.contains("times") || !in["times"].is_array())
    throw InputError{"field \"times\" is missing or not a list"};
  if (in["times"].size() > kMaxTimes)
    throw InputError{"field \"times\" has " + std::to_string(in["times"].size()) +
                     " times, more than the " + std::to_string(kMaxTimes) + " a line may have"};
  for (std::size_t i = 0; i < in["times"].size(); ++i)
    c.times.push_back(finite_number(in["times"][i], "times[" + std::to_string(i) + "]"));
  for (std::size_t p = 0; p < poses.size(); ++p)
    c.poses.push_back(read_pose(poses[p], c.dimension, "pose " + std::to_string(p)));
  if (in.contains("key_times")) {  // one increasing time per pose (solver/key_times.hpp)
    const json& keys = in["key_times"];
    const bool spline = c.kind->name == "uam-spline";
    if (c.kind->name != "uam-mid" && !spline)
      throw InputError{"field \"key_times\" is taken by uam-mid and uam-spline only"};
    if (c.general) throw InputError{"the matfun solver takes no \"key_times\""};
    if (!keys.is_array()) throw InputError{"field \"key_times\" is not a list"};
    if (keys.size() != poses.size())
      throw InputError{"field \"key_times\" has " + std::to_string(keys.size()) +
                       " times; it takes one per pose (" + std::to_string(poses.size()) + ")"};
    for (std::size_t i = 0; i < keys.size(); ++i) {
      c.key_times.push_back(finite_number(keys[i], "key_times[" + std::to_string(i) + "]"));
      if (i > 0 && !(c.key_times[i] > c.key_times[i - 1])) {
        std::ostringstream msg;
        msg.precision(17);
        msg << "field \"key_times\" must increase: key_times[" << i << "] = " << c.key_times[i]
            << " is not above key_times[" << i - 1 << "] = " << c.key_times[i - 1];
        throw InputError{msg.str()};
      }
    }
    if (!std::isfinite(c.key_times.back() - c.key_times.front()))
      throw InputError{"field \"key_times\" spans more than double range"};
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
      // Each inner time must stay apart from its neighbours in the times each piece runs on.
      const double before = (c.key_times[i] - c.key_times[i - 1]),
                   after = (c.key_times[i + 1] - c.key_times[i]);
      const double fraction = before / (before + after);
      if (!(fraction > 0.0 && fraction < 1.0))
        throw InputError{"field \"key_times\": key_times[" + std::to_string(i) +
                         "] rounds onto a neighbour"};
    }
    if (!spline) {
      const double tau = key_time_fraction({c.key_times[0], c.key_times[1], c.key_times[2]});
      if (!(tau > 0.0 && tau < 1.0))
        throw InputError{"field \"key_times\": its middle time rounds onto an end"};
    }
  }
  c.bound = thresholds::kBranchBound;
  if (in.contains("branches")) {  // "all" (solver/branches.hpp) or "default"
    if (!in["branches"].is_string() || (in["branches"] != "all" && in["branches"] != "default"))
      throw InputError{"field \"branches\" must be \"all\" or \"default\""};
    c.all_branches = in["branches"] == "all";
    if (c.all_branches && c.kind->name != "uam-rest" && c.kind->name != "uam-mid")
      throw InputError{"\"branches\": \"all\" is taken by uam-rest and uam-mid only"};
    if (c.all_branches && c.general) throw InputError{"the matfun solver takes no \"branches\""};
  }
  if (in.contains("bound")) {  // |Im arccosh| <= pi + bound (with "branches": "all")
    if (!c.all_branches)
      throw InputError{"field \"bound\" is taken with \"branches\": \"all\" only"};
    if (!c.key_times.empty())
      throw InputError{
          "field \"bound\" is not taken with \"key_times\" (the default bound is used)"};
    c.bound = finite_number(in["bound"], "bound");
    if (!(c.bound >= 0.0 && c.bound <= thresholds::kMaxBranchBound))
      throw InputError{
          "field \"bound\" must lie in [0, 16 pi] (radians beyond the principal "
          "strip |Im arccosh| <= pi)"};
  }
  return c;
}

// The answer to a case, whichever reader made it; throws InputError for what the solve finds
// out of range.
std::string answer_case(const EvalCase& c, bool* exists) {
  const std::string& name = c.kind->name;
  if (name == "uam-spline")
    return c.dimension == 2
               ? spline_answer<2>(c.id, fixed_poses<2>(c), c.key_times, c.times, exists)
               : spline_answer<3>(c.id, fixed_poses<3>(c), c.key_times, c.times, exists);
  if (!c.kind->closed_form)
    return c.dimension == 2 ? comparison_answer<2>(c.id, name, fixed_poses<2>(c), c.times, exists)
                            : comparison_answer<3>(c.id, name, fixed_poses<3>(c), c.times, exists);
  const Method method = *parse_method(name);  // a closed-form kind is a method name
  if (c.general) return general_answer(c.id, method, c.poses, c.times, exists);
  if (c.all_branches)
    return c.dimension == 2 ? all_branches_answer<2>(c, method, exists)
                            : all_branches_answer<3>(c, method, exists);
  return c.dimension == 2
             ? answer<2>(c.id, method, fixed_poses<2>(c), c.key_times, c.times, exists)
             : answer<3>(c.id, method, fixed_poses<3>(c), c.key_times, c.times, exists);
}

// The answer to a line: through the plain-line reader when `plain_first` and the line is plain,
// else through the JSON reader.
std::string answer_line(const std::string& line, bool plain_first, bool* invalid, bool* exists) {
  *invalid = false;
  *exists = false;
  std::string id = "null";
  try {
    std::optional<EvalCase> plain;
    if (plain_first) plain = read_plain_case(line);
    const EvalCase c = plain ? std::move(*plain) : read_json_case(line, &id);
    id = c.id;
    return answer_case(c, exists);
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

}  // namespace

std::optional<EvalCase> read_eval_case(const std::string& line, std::string* id,
                                       std::string* error) {
  *id = "null";
  try {
    return read_json_case(line, id);
  } catch (const InputError& e) {
    *error = e.message;
  } catch (const json::exception& e) {
    *error = std::string("malformed input: ") + e.what();
  }
  return std::nullopt;
}

std::string eval_line(const std::string& line, bool* invalid, bool* exists) {
  return answer_line(line, true, invalid, exists);
}

std::string eval_line_by_json_reader(const std::string& line, bool* invalid, bool* exists) {
  return answer_line(line, false, invalid, exists);
}

namespace {

// The input's lines, read in blocks of what is already available (never waiting for more than
// one byte), so that lines can be taken in bulk without blocking a caller that sends one at a
// time.
class LineReader {
 public:
  explicit LineReader(std::istream& in) : in_(in) {}

  // The next line (without its newline) into *line, at most `limit` bytes of it: the rest of a
  // longer line is skipped, not stored, and *length says how long it was. False at the end.
  bool next(std::string* line, std::size_t limit, std::size_t* length) {
    line->clear();
    *length = 0;
    bool any = false;
    for (;;) {
      if (begin_ == end_ && !fill()) return any;
      any = true;
      const char* start = buffer_.data() + begin_;
      const char* stop = buffer_.data() + end_;
      const char* newline = std::find(start, stop, '\n');
      const auto n = static_cast<std::size_t>(newline - start);
      if (*length < limit) line->append(start, std::min(n, limit - *length));
      *length += n;
      begin_ += n;
      if (newline != stop) {
        ++begin_;
        return true;
      }
    }
  }

  // True when more input is waiting: in the block read, or in the stream's own buffer.
  bool waiting() const { return begin_ < end_ || in_.rdbuf()->in_avail() > 0; }

 private:
  // Reads the next block: what the stream has available, else (waiting) one byte first.
  bool fill() {
    begin_ = end_ = 0;
    std::streambuf* buf = in_.rdbuf();
    std::streamsize available = buf->in_avail();
    if (available <= 0) {
      const int c = buf->sbumpc();
      if (c == std::char_traits<char>::eof()) {
        in_.setstate(std::ios::eofbit);
        return false;
      }
      buffer_[end_++] = static_cast<char>(c);
      available = buf->in_avail();
    }
    if (available > 0) {
      const auto room = static_cast<std::streamsize>(buffer_.size() - end_);
      end_ +=
          static_cast<std::size_t>(buf->sgetn(buffer_.data() + end_, std::min(available, room)));
    }
    return true;
  }

  std::istream& in_;
  std::array<char, std::size_t{64} << 10> buffer_{};
  std::size_t begin_ = 0, end_ = 0;
};

}  // namespace

namespace {

// A batch of lines answered together, in parallel: the lines already waiting in the input
// (never waiting for more, so that a caller feeding one line at a time gets each answer), up to
// kBatchLines of them or kBatchBytes of input. One batch is answered while the next is read, so
// two are held at once; the bytes bound their answers: an answer is at most ~130 times its line
// (a time "0," answered by D (D + 1) numbers).
constexpr std::size_t kBatchLines = 1024;
constexpr std::size_t kBatchBytes = std::size_t{1} << 20;
// A line buffer larger than this is released after its batch, not kept for the next one.
constexpr std::size_t kKeptLineBytes = std::size_t{64} << 10;
// Fewer lines than this are answered on the calling thread: starting threads costs more.
constexpr std::size_t kParallelLines = 16;

struct PendingLine {
  std::string text;
  std::size_t length = 0;  // over kMaxLineBytes: only that much of it is in `text`
  std::string answer;
  bool invalid = false, exists = false;
};

void answer_pending(PendingLine* p) {
  if (p->length > kMaxLineBytes) {
    p->invalid = true;
    p->answer = failure_line("null", "invalid-input", too_long(p->length));
  } else {
    p->answer = eval_line(p->text, &p->invalid, &p->exists);
  }
}

}  // namespace

namespace {

struct Batch {
  std::vector<PendingLine> lines = std::vector<PendingLine>(kBatchLines);
  std::size_t count = 0;
};

// The next batch: one line (waiting for it if need be), then the lines already waiting.
void read_batch(LineReader* reader, Batch* b) {
  b->count = 0;
  std::size_t bytes = 0;
  while (b->count < kBatchLines && bytes < kBatchBytes && (b->count == 0 || reader->waiting())) {
    PendingLine& p = b->lines[b->count];
    if (!reader->next(&p.text, kMaxLineBytes, &p.length)) break;
    bytes += p.text.size() + 1;
    ++b->count;
  }
}

void answer_batch(Batch* b) {
  if (b->count < kParallelLines) {
    for (std::size_t i = 0; i < b->count; ++i) answer_pending(&b->lines[i]);
    return;
  }
  parallel_for(static_cast<std::int64_t>(b->count), 0, [b](std::int64_t i, int) {
    answer_pending(&b->lines[static_cast<std::size_t>(i)]);
  });
}

// Writes the batch's answers in order; false once `out` has failed.
bool write_batch(Batch* b, std::ostream& out, EvalSummary* s) {
  for (std::size_t i = 0; i < b->count && out; ++i) {
    PendingLine& p = b->lines[i];
    out << p.answer << '\n';
    ++s->lines;
    s->invalid += p.invalid;
    s->exists += p.exists;
    std::string().swap(p.answer);  // a long answer is not kept for the next batch
    if (p.text.capacity() > kKeptLineBytes) std::string().swap(p.text);
  }
  return static_cast<bool>(out);
}

}  // namespace

EvalSummary run_eval(std::istream& in, std::ostream& out) {
  EvalSummary s;
  const auto reader = std::make_unique<LineReader>(in);  // its 64 KiB block off the stack
  auto batches = std::make_unique<std::array<Batch, 2>>();
  Batch* current = &(*batches)[0];
  Batch* next = &(*batches)[1];
  read_batch(reader.get(), current);
  while (current->count > 0) {
    // The batch is answered while the next one is read, as far as input is already waiting.
    std::future<void> answering;
    try {
      if (current->count >= kParallelLines)
        answering = std::async(std::launch::async, answer_batch, current);
    } catch (const std::system_error&) {  // no thread to spare: answered below
    }
    if (!answering.valid()) answer_batch(current);
    next->count = 0;
    if (reader->waiting()) read_batch(reader.get(), next);
    if (answering.valid()) answering.get();
    if (!write_batch(current, out, &s)) break;  // nobody reads the answers: stop computing them
    if (next->count == 0) {
      out.flush();  // nothing more was waiting: the caller may be waiting for these
      read_batch(reader.get(), next);
    }
    std::swap(current, next);
  }
  out.flush();
  s.write_failed = !out;
  s.read_failed = in.bad();
  return s;
}

}  // namespace uam
