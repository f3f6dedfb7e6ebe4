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
#include <uam/eval.hpp>

#include "eval/eval_case.hpp"
#include "io/number_text.hpp"
#include "parallel/parallel_for.hpp"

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
// The closed form takes D = 2 or 3, the general solver 1 <= D <= kMaxMatfunDimension.
int pose_dimension(const json& pose, const std::string& where, bool general) {
  if (!pose.is_array() || pose.empty()) throw InputError{where + " is not a list of points"};
  const int d = static_cast<int>(pose.size()) - 1;
  if (!general && d != 2 && d != 3)
    throw InputError{where + " has " + std::to_string(pose.size()) +
                     " points; a pose has 3 (2D triangle) or 4 (3D tetrahedron)"};
  if (general && (d < 1 || d > kMaxMatfunDimension))
    throw InputError{where + " has " + std::to_string(pose.size()) +
                     " points; the matfun solver takes 2 to " +
                     std::to_string(kMaxMatfunDimension + 1)};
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

// `out` followed by a motion's frames: its vertices (a D x (D+1) matrix per time) to 17
// digits; a time outside where the motion is defined, or a pose that is not finite there, gives
// the failure instead (invalid-input thrown as InputError, else returned).
std::optional<Failure> append_frames(std::string* out, const std::vector<double>& times,
                                     const SolvedMotion& motion) {
  const int d = motion.dimension();
  const auto per = static_cast<std::size_t>(d * (d + 1));
  double v[(kMaxMatfunDimension + 1) * kMaxMatfunDimension];
  // A number takes at most 24 characters and its separator; a frame adds 2 per point.
  out->reserve(out->size() + times.size() * (25 * per + 2 * static_cast<std::size_t>(d + 1) + 3) +
               2);
  *out += '[';
  for (std::size_t i = 0; i < times.size(); ++i) {
    motion.vertices(times[i], v);
    for (std::size_t k = 0; k < per; ++k)
      if (!std::isfinite(v[k])) {
        Failure f = motion.undefined_at(times[i]);
        if (f.reason == Reason::kInvalidInput) throw InputError{f.message};
        return f;
      }
    *out += i ? ",[" : "[";
    for (int p = 0; p <= d; ++p) {
      *out += p ? ",[" : "[";
      for (int k = 0; k < d; ++k) {
        if (k) *out += ',';
        append_number(*out, v[p * d + k]);
      }
      *out += ']';
    }
    *out += ']';
  }
  *out += ']';
  return std::nullopt;
}

// The failure line of a failed solve; invalid input (poses outside what double precision can
// relate) is thrown, to be answered as invalid input (exit status 2).
std::string failure_answer(const std::string& id, const Failure& f) {
  if (f.reason == Reason::kInvalidInput) throw InputError{f.message};
  return failure_line(id, reason_name(f.reason), f.message);
}

// The answer of one motion: {"id", "exists": true, "frames"}.
std::string motion_answer(const EvalRequest& c, bool* exists) {
  const MethodInfo& method = *find_method(c.problem.method);
  if (method.unit_interval)
    for (std::size_t i = 0; i < c.times.size(); ++i)
      if (!(c.times[i] >= 0.0 && c.times[i] <= 1.0))
        throw InputError{"times[" + std::to_string(i) + "]: the comparison motion " + method.name +
                         " is defined on [0, 1] only"};
  const Result<SolvedMotion> motion = solve(c.problem);
  if (!motion) return failure_answer(c.id, motion.failure());
  std::string out = "{\"id\":" + c.id + ",\"exists\":true,\"frames\":";
  if (auto f = append_frames(&out, c.times, *motion)) return failure_answer(c.id, *f);
  *exists = true;  // only once every frame is in range
  return out + "}";
}

// [[re, im], ...] of complex numbers, to 17 digits.
void append_complex_list(std::string& out, const std::vector<std::complex<double>>& values) {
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

// The answer with every real UAM (uam::solve_all): {"id", "exists": true, "motions":
// [{"frames", "branch", "measure", "default", ("family")}, ...], "complete", "searched"}, the
// motions in increasing measure; "branch" gives the arccosh index and value at each eigenvalue
// of G1 or c (none at key times off 1/2).
std::string all_branches_answer(const EvalRequest& c, bool* exists) {
  const Result<SolvedBranches> all = solve_all(c.problem);
  if (!all) return failure_answer(c.id, all.failure());
  std::string out = "{\"id\":" + c.id + ",\"exists\":true,\"motions\":[";
  for (std::size_t i = 0; i < all->motions.size(); ++i) {
    const SolvedBranch& b = all->motions[i];
    out += i ? ",{\"frames\":" : "{\"frames\":";
    if (auto f = append_frames(&out, c.times, b.motion)) return failure_answer(c.id, *f);
    if (!b.index.empty()) {
      out += ",\"branch\":{\"index\":[";
      for (std::size_t j = 0; j < b.index.size(); ++j) {
        if (j) out += ',';
        out += std::to_string(b.index[j]);
      }
      out += "],\"eigenvalue\":";
      append_complex_list(out, b.eigenvalue);
      out += ",\"arccosh\":";
      append_complex_list(out, b.arccosh);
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
  out += std::string("],\"complete\":") + (all->complete ? "true" : "false") +
         ",\"searched\":" + dump_text(all->searched) + "}";
  *exists = true;
  return out;
}

}  // namespace

namespace {

// The case of any line, read by nlohmann::json, or the InputError that words what is wrong with
// it, checked in the order the contract documents; *id is set as soon as the line gives one.
EvalRequest read_json_case(const std::string& line, std::string* id) {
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
  EvalRequest c;
  Problem& p = c.problem;
  if (in.contains("id")) *id = c.id = in["id"].dump(-1, ' ', false, json::error_handler_t::replace);
  if (!in.contains("method") || !in["method"].is_string())
    throw InputError{"field \"method\" is missing or not a string"};
  p.method = in["method"].get<std::string>();
  if (auto f = check_method(p.method, Solver::kClosedForm)) throw InputError{f->message};
  const MethodInfo& method = *find_method(p.method);
  if (in.contains("solver")) {  // "closed-form" (the default) or "matfun"
    const std::optional<Solver> solver =
        in["solver"].is_string() ? parse_solver(in["solver"].get<std::string>()) : std::nullopt;
    if (!solver) throw InputError{"field \"solver\" must be \"closed-form\" or \"matfun\""};
    p.solver = *solver;
    if (auto f = check_method(p.method, p.solver)) throw InputError{f->message};
  }
  const bool general = p.solver == Solver::kMatfun;
  if (!in.contains("poses") || !in["poses"].is_array())
    throw InputError{"field \"poses\" is missing or not a list"};
  const json& poses = in["poses"];
  if (poses.size() > kMaxPoses)
    throw InputError{"field \"poses\" has " + std::to_string(poses.size()) +
                     " poses, more than the " + std::to_string(kMaxPoses) + " a line may have"};
  if (auto fail = check_pose_count(method, poses.size())) throw InputError{fail->message};
  const int dimension = pose_dimension(poses[0], "pose 0", general);
  for (std::size_t k = 1; k < poses.size(); ++k)
    if (pose_dimension(poses[k], "pose " + std::to_string(k), general) != dimension)
      throw InputError{"pose " + std::to_string(k) + " is not " + std::to_string(dimension) +
                       "D like pose 0 (mixed dimensions)"};
  if (!in.contains("times") || !in["times"].is_array())
    throw InputError{"field \"times\" is missing or not a list"};
  if (in["times"].size() > kMaxTimes)
    throw InputError{"field \"times\" has " + std::to_string(in["times"].size()) +
                     " times, more than the " + std::to_string(kMaxTimes) + " a line may have"};
  for (std::size_t i = 0; i < in["times"].size(); ++i)
    c.times.push_back(finite_number(in["times"][i], "times[" + std::to_string(i) + "]"));
  for (std::size_t k = 0; k < poses.size(); ++k)
    p.poses.push_back(read_pose(poses[k], dimension, "pose " + std::to_string(k)));
  if (in.contains("key_times")) {  // one increasing time per pose (docs/math.md, "Key times")
    const json& keys = in["key_times"];
    // The method and solver are checked before the list (check_key_times words both).
    if (!method.takes_key_times || general)
      throw InputError{check_key_times(method, p.solver, {}, poses.size())->message};
    if (!keys.is_array()) throw InputError{"field \"key_times\" is not a list"};
    for (std::size_t i = 0; i < keys.size(); ++i)
      p.key_times.push_back(finite_number(keys[i], "key_times[" + std::to_string(i) + "]"));
    if (auto f = check_key_times(method, p.solver, p.key_times, poses.size()))
      throw InputError{f->message};
  }
  if (in.contains("order")) {  // order-n-rest's n (docs/math.md, "Order-n motions from rest")
    const json& order = in["order"];
    if (!order.is_number_integer())
      throw InputError{"field \"order\" must be an integer from 1 to 6"};
    const auto n = order.get<std::int64_t>();
    p.order = n >= kMinMotionOrder && n <= kMaxMotionOrder ? static_cast<int>(n) : -1;
    if (p.order < 0) throw InputError{"field \"order\" must be an integer from 1 to 6"};
  }
  if (auto f = check_order(method, p.order)) throw InputError{f->message};
  if (in.contains("branches")) {  // "all" (uam::solve_all) or "default"
    if (!in["branches"].is_string() || (in["branches"] != "all" && in["branches"] != "default"))
      throw InputError{"field \"branches\" must be \"all\" or \"default\""};
    c.all_branches = in["branches"] == "all";
  }
  if (in.contains("bound")) {  // |Im arccosh| <= pi + bound (with "branches": "all")
    if (!c.all_branches)
      throw InputError{"field \"bound\" is taken with \"branches\": \"all\" only"};
    if (!p.key_times.empty())
      throw InputError{
          "field \"bound\" is not taken with \"key_times\" (the default bound is used)"};
    p.bound = finite_number(in["bound"], "bound");
  }
  if (c.all_branches)
    if (auto f = check_branch_options(method, p.solver, !p.key_times.empty(), p.bound))
      throw InputError{f->message};
  return c;
}

// The answer to a request, whichever reader made it; throws InputError for what the solve finds
// out of range.
std::string answer_request(const EvalRequest& c, bool* exists) {
  return c.all_branches ? all_branches_answer(c, exists) : motion_answer(c, exists);
}

// The answer to a line: through the plain-line reader when `plain_first` and the line is plain,
// else through the JSON reader.
std::string answer_line(const std::string& line, bool plain_first, bool* invalid, bool* exists) {
  *invalid = false;
  *exists = false;
  std::string id = "null";
  try {
    std::optional<EvalRequest> plain;
    if (plain_first) plain = read_plain_case(line);
    const EvalRequest c = plain ? std::move(*plain) : read_json_case(line, &id);
    id = c.id;
    return answer_request(c, exists);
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

std::optional<EvalRequest> read_eval_request(const std::string& line, std::string* id,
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
