#include "viewer/api.hpp"

#include <atomic>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "analysis/measures.hpp"
#include "comparison/catalog.hpp"
#include "experiments/eval.hpp"
#include "experiments/eval_case.hpp"
#include "experiments/measures_json.hpp"
#include "parallel/parallel_for.hpp"
#include "solver/key_times.hpp"
#include "solver/pose.hpp"
#include "solver/uam_spline.hpp"

namespace uam::viewer {
namespace {

using json = nlohmann::json;

// An answer in the shape of a `uam eval` failure line: {"id", "exists": false, "reason",
// "message"}; status 400 for invalid input, 200 for a motion that does not exist.
ApiAnswer failure_answer(const std::string& id, const std::string& reason,
                         const std::string& message) {
  json j = {{"exists", false}, {"reason", reason}, {"message", message}};
  j["id"] = json::parse(id);
  return {reason == "invalid-input" ? 400 : 200, "application/json",
          j.dump(-1, ' ', false, json::error_handler_t::replace)};
}

ApiAnswer timeout_answer(const std::string& what) {
  return {
      503, "application/json",
      json{{"exists", false},
           {"reason", "timeout"},
           {"message", "the request ran past its time limit (uam view --request-seconds) " + what}}
          .dump()};
}

// The request's line and its parsed JSON (for the endpoint's own fields), or why it is invalid.
struct Request {
  EvalCase c;
  json fields;
};

std::optional<Request> read_request(const std::string& body, ApiAnswer* invalid) {
  std::string id, error;
  auto c = read_eval_case(body, &id, &error);
  if (!c) {
    *invalid = failure_answer(id, "invalid-input", error);
    return std::nullopt;
  }
  if (c->general) {
    *invalid = failure_answer(c->id, "invalid-input",
                              "this endpoint takes the closed-form solver; /api/eval takes matfun");
    return std::nullopt;
  }
  if (!c->key_times.empty() && c->kind->name == "uam-mid" &&
      (c->key_times.front() != 0.0 || c->key_times.back() != 1.0)) {
    *invalid = failure_answer(c->id, "invalid-input",
                              "this endpoint takes uam-mid's \"key_times\" from 0 to 1 only; "
                              "/api/eval answers any");
    return std::nullopt;
  }
  return Request{std::move(*c), json::parse(body)};
}

// The line's motion: make_motion (comparison/catalog.hpp), or at its key times uam-spline, or
// uam-mid through its middle pose at tau (key times 0, tau, 1: solver/key_times.hpp).
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> motion_of(const EvalCase& c,
                                                      const std::vector<Vertices<D>>& poses) {
  if (c.key_times.empty()) return make_motion<D>(c.kind->name, poses);
  if (c.kind->name == "uam-mid") {
    auto uam = solve_uam_at_tau<D>(poses, c.key_times[1]);
    if (!uam) return uam.failure();
    return std::shared_ptr<const AnyMotion<D>>(
        std::make_shared<NamedClosedForm<D>>("uam-mid", std::move(*uam)));
  }
  auto spline = solve_uam_spline<D>(poses, c.key_times);
  if (!spline) return spline.failure();
  return std::shared_ptr<const AnyMotion<D>>(std::make_shared<NamedUamSpline<D>>(*spline));
}

// The comparison motions are defined on [0, 1] only (as `uam eval` answers them).
bool defined_at(const EvalCase& c, double t) {
  return c.kind->closed_form || c.kind->name == "uam-spline" || (t >= 0.0 && t <= 1.0);
}

template <int D>
json points(const Vertices<D>& v) {
  json out = json::array();
  for (int p = 0; p <= D; ++p) {
    json point = json::array();
    for (int k = 0; k < D; ++k) point.push_back(v(k, p));
    out.push_back(point);
  }
  return out;
}

template <int D>
json matrix(const Hom<D>& m) {
  json out = json::array();
  for (int r = 0; r <= D; ++r) {
    json row = json::array();
    for (int k = 0; k <= D; ++k) row.push_back(m(r, k));
    out.push_back(row);
  }
  return out;
}

template <int D>
ApiAnswer state_of(const Request& r, Clock::time_point deadline) {
  const auto motion = motion_of<D>(r.c, fixed_poses<D>(r.c));
  if (!motion)
    return failure_answer(r.c.id, reason_name(motion.failure().reason), motion.failure().message);
  json states = json::array();
  for (std::size_t i = 0; i < r.c.times.size(); ++i) {
    if (Clock::now() > deadline)
      return timeout_answer("after " + std::to_string(i) + " of its times");
    const double t = r.c.times[i];
    if (!defined_at(r.c, t))
      return failure_answer(r.c.id, "invalid-input",
                            "times[" + std::to_string(i) + "]: the comparison motion " +
                                r.c.kind->name + " is defined on [0, 1] only");
    const MotionState<D> s = world_state<D>(**motion, t);
    const Hom<D> local = s.pose.inverse() * s.acceleration;  // K(t) = F^-1 F''
    if (!s.pose.allFinite() || !s.velocity.allFinite() || !s.acceleration.allFinite() ||
        !local.allFinite()) {
      std::ostringstream msg;
      msg.precision(17);
      msg << r.c.kind->name << " has no finite pose, velocity and acceleration at t = " << t;
      return failure_answer(r.c.id, "no-real-solution", msg.str());
    }
    states.push_back({{"t", t},
                      {"vertices", points<D>(vertices_of<D>(s.pose))},
                      {"velocities", points<D>(vertices_of<D>(s.velocity))},
                      {"accelerations", points<D>(vertices_of<D>(s.acceleration))},
                      {"local_acceleration", matrix<D>(local)}});
  }
  json out = {{"exists", true}, {"method", r.c.kind->name}, {"states", states}};
  out["id"] = json::parse(r.c.id);
  return {200, "application/json", out.dump()};
}

// A field of the request that must be an integer in [lo, hi].
int integer_field(const json& j, const char* name, int lo, int hi, const std::string& where) {
  if (!j.contains(name) || !j[name].is_number_integer() || j[name].get<long long>() < lo ||
      j[name].get<long long>() > hi)
    throw std::invalid_argument(where + "." + name + " must be an integer from " +
                                std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(j[name].get<long long>());
}

double finite_field(const json& j, std::size_t k, const std::string& where) {
  if (!j.is_array() || j.size() <= k || !j[k].is_number() || !std::isfinite(j[k].get<double>()))
    throw std::invalid_argument(where + " must be a list of finite numbers");
  return j[k].get<double>();
}

template <int D>
Eigen::Matrix<double, D, 1> vector_field(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != D)
    throw std::invalid_argument(where + " must be a list of " + std::to_string(D) + " numbers");
  Eigen::Matrix<double, D, 1> v;
  for (int k = 0; k < D; ++k) v(k) = finite_field(j, static_cast<std::size_t>(k), where);
  return v;
}

// The reasons an existence cell can have, in the order of the answer's "legend".
constexpr const char* kLegend[] = {"exists",        "no-real-solution", "degenerate-pose",
                                   "invalid-input", "ill-conditioned",  "not-found"};

int legend_index(const Failure& f) {
  switch (f.reason) {
    case Reason::kNoRealSolution:
      return 1;
    case Reason::kDegeneratePose:
      return 2;
    case Reason::kInvalidInput:
      return 3;
    case Reason::kIllConditioned:
      return 4;
    case Reason::kNotFound:
      return 5;
  }
  return 3;
}

template <int D>
ApiAnswer existence_of(const Request& r, Clock::time_point deadline) {
  const json& f = r.fields;
  const std::vector<Vertices<D>> poses = fixed_poses<D>(r.c);
  int pose = 0, vertex = 0, nx = 0, ny = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  Eigen::Matrix<double, D, 1> origin = Eigen::Matrix<double, D, 1>::Zero();
  Eigen::Matrix<double, D, 1> u = Eigen::Matrix<double, D, 1>::Unit(0);
  Eigen::Matrix<double, D, 1> v = Eigen::Matrix<double, D, 1>::Unit(1);
  try {
    if (!f.contains("drag") || !f["drag"].is_object())
      throw std::invalid_argument("field \"drag\" ({\"pose\": i, \"vertex\": j}) is missing");
    pose = integer_field(f["drag"], "pose", 0, static_cast<int>(poses.size()) - 1, "drag");
    vertex = integer_field(f["drag"], "vertex", 0, D, "drag");
    if (!f.contains("grid") || !f["grid"].is_object())
      throw std::invalid_argument(
          "field \"grid\" ({\"x\": [lo, hi], \"y\": [lo, hi], \"nx\": n, \"ny\": m}) is missing");
    const json& g = f["grid"];
    nx = integer_field(g, "nx", 1, kMaxGridCells, "grid");
    ny = integer_field(g, "ny", 1, kMaxGridCells, "grid");
    x0 = finite_field(g.value("x", json()), 0, "grid.x"), x1 = finite_field(g["x"], 1, "grid.x");
    y0 = finite_field(g.value("y", json()), 0, "grid.y"), y1 = finite_field(g["y"], 1, "grid.y");
    if (!(x1 > x0) || !(y1 > y0))
      throw std::invalid_argument("grid.x and grid.y must each be [lo, hi] with lo < hi");
    if (f.contains("plane")) {
      const json& p = f["plane"];
      if (!p.is_object()) throw std::invalid_argument("field \"plane\" is not an object");
      origin = vector_field<D>(p.value("origin", json()), "plane.origin");
      u = vector_field<D>(p.value("u", json()), "plane.u");
      v = vector_field<D>(p.value("v", json()), "plane.v");
    } else if (D == 3) {
      throw std::invalid_argument(
          "field \"plane\" ({\"origin\", \"u\", \"v\"}: where the grid lies) is missing; 3D "
          "poses need it");
    }
  } catch (const std::invalid_argument& e) {
    return failure_answer(r.c.id, "invalid-input", e.what());
  }
  std::vector<int> cells(static_cast<std::size_t>(nx) * ny, 0);
  std::atomic<bool> late{false};
  parallel_for(ny, 0, [&](std::int64_t row, int) {
    if (late || Clock::now() > deadline) {
      late = true;
      return;
    }
    std::vector<Vertices<D>> moved = poses;
    const double b = y0 + (static_cast<double>(row) + 0.5) * (y1 - y0) / ny;
    for (int col = 0; col < nx; ++col) {
      const double a = x0 + (col + 0.5) * (x1 - x0) / nx;
      moved[static_cast<std::size_t>(pose)].col(vertex) = origin + a * u + b * v;
      const auto m = make_motion<D>(r.c.kind->name, moved);
      cells[static_cast<std::size_t>(row) * nx + col] = m ? 0 : legend_index(m.failure());
    }
  });
  if (late) return timeout_answer("before every row of the grid was solved");
  int existing = 0;
  for (int c : cells) existing += c == 0;
  json out = {{"method", r.c.kind->name},
              {"drag", {{"pose", pose}, {"vertex", vertex}}},
              {"grid", {{"x", {x0, x1}}, {"y", {y0, y1}}, {"nx", nx}, {"ny", ny}}},
              {"legend", kLegend},
              {"cells", cells},
              {"existing", existing}};
  out["id"] = json::parse(r.c.id);
  return {200, "application/json", out.dump()};
}

template <int D>
ApiAnswer measures_of(const Request& r) {
  int samples = kDefaultSamplesPerPiece;
  if (r.fields.contains("samples")) {
    try {
      samples = integer_field(r.fields, "samples", 8, kMaxMeasureSamples, "the request");
    } catch (const std::invalid_argument& e) {
      return failure_answer(r.c.id, "invalid-input", e.what());
    }
  }
  const auto motion = motion_of<D>(r.c, fixed_poses<D>(r.c));
  if (!motion)
    return failure_answer(r.c.id, reason_name(motion.failure().reason), motion.failure().message);
  json out = measures_json(measure_motion<D>(**motion, samples));
  out["id"] = json::parse(r.c.id);
  out["method"] = r.c.kind->name;
  out["exists"] = true;
  out["samples"] = samples;
  return {200, "application/json", out.dump(-1, ' ', false, json::error_handler_t::replace)};
}

}  // namespace

ApiAnswer answer_eval(const std::string& body, Clock::time_point deadline) {
  // The lines are answered by run_eval itself, a few at a time: the bytes are `uam eval`'s, and
  // the deadline is looked at between the groups.
  std::string answers;
  std::size_t begin = 0, lines = 0;
  while (begin < body.size()) {
    if (Clock::now() > deadline)
      return timeout_answer("after answering " + std::to_string(lines) + " lines");
    std::size_t end = begin;
    for (std::size_t k = 0; k < kEvalLinesPerDeadlineCheck && end < body.size(); ++k) {
      const std::size_t newline = body.find('\n', end);
      end = newline == std::string::npos ? body.size() : newline + 1;
    }
    std::istringstream in(body.substr(begin, end - begin));
    std::ostringstream out;
    lines += static_cast<std::size_t>(run_eval(in, out).lines);
    answers += out.str();
    begin = end;
  }
  return {200, "application/x-ndjson", answers};
}

ApiAnswer answer_state(const std::string& body, Clock::time_point deadline) {
  ApiAnswer invalid;
  const auto r = read_request(body, &invalid);
  if (!r) return invalid;
  return r->c.dimension == 2 ? state_of<2>(*r, deadline) : state_of<3>(*r, deadline);
}

ApiAnswer answer_existence(const std::string& body, Clock::time_point deadline) {
  ApiAnswer invalid;
  const auto r = read_request(body, &invalid);
  if (!r) return invalid;
  if (!r->c.key_times.empty())
    return failure_answer(r->c.id, "invalid-input", "/api/existence takes no \"key_times\"");
  return r->c.dimension == 2 ? existence_of<2>(*r, deadline) : existence_of<3>(*r, deadline);
}

ApiAnswer answer_measures(const std::string& body, Clock::time_point deadline) {
  ApiAnswer invalid;
  const auto r = read_request(body, &invalid);
  if (!r) return invalid;
  if (Clock::now() > deadline) return timeout_answer("before the motion was measured");
  return r->c.dimension == 2 ? measures_of<2>(*r) : measures_of<3>(*r);
}

ApiAnswer answer_methods() {
  json kinds = json::array();
  for (const MotionKind& k : motion_kinds())
    kinds.push_back({{"name", k.name},
                     {"min_poses", k.min_poses},
                     {"max_poses", k.max_poses},
                     {"closed_form", k.closed_form},
                     {"summary", k.summary}});
  return {200, "application/json", json{{"methods", kinds}}.dump()};
}

}  // namespace uam::viewer
