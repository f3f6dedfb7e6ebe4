#include "viewer/api.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <uam/engine.hpp>
#include <uam/eval.hpp>
#include <uam/measures.hpp>
#include <uam/shape.hpp>
#include <vector>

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
  EvalRequest line;
  json fields;
};

std::optional<Request> read_request(const std::string& body, ApiAnswer* invalid) {
  std::string id, error;
  auto r = read_eval_request(body, &id, &error);
  if (!r) {
    *invalid = failure_answer(id, "invalid-input", error);
    return std::nullopt;
  }
  if (r->problem.solver != Solver::kClosedForm) {
    *invalid = failure_answer(r->id, "invalid-input",
                              "this endpoint takes the closed-form solver; /api/eval takes matfun");
    return std::nullopt;
  }
  return Request{std::move(*r), json::parse(body)};
}

json points(const Eigen::MatrixXd& v) {
  json out = json::array();
  for (Eigen::Index p = 0; p < v.cols(); ++p) {
    json point = json::array();
    for (Eigen::Index k = 0; k < v.rows(); ++k) point.push_back(v(k, p));
    out.push_back(point);
  }
  return out;
}

json matrix(const Eigen::MatrixXd& m) {
  json out = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index k = 0; k < m.cols(); ++k) row.push_back(m(r, k));
    out.push_back(row);
  }
  return out;
}

ApiAnswer state_of(const Request& r, Clock::time_point deadline) {
  const Result<SolvedMotion> motion = solve(r.line.problem);
  if (!motion)
    return failure_answer(r.line.id, reason_name(motion.failure().reason),
                          motion.failure().message);
  json states = json::array();
  for (std::size_t i = 0; i < r.line.times.size(); ++i) {
    if (Clock::now() > deadline)
      return timeout_answer("after " + std::to_string(i) + " of its times");
    const double t = r.line.times[i];
    if (!(t >= motion->t_min() && t <= motion->t_max()))
      return failure_answer(r.line.id, "invalid-input",
                            "times[" + std::to_string(i) + "]: the comparison motion " +
                                motion->method() + " is defined on [0, 1] only");
    const std::optional<FrameState> s = motion->state(t);
    const Eigen::MatrixXd local = s->frame.inverse() * s->acceleration;  // K(t) = F^-1 F''
    if (!s->frame.allFinite() || !s->velocity.allFinite() || !s->acceleration.allFinite() ||
        !local.allFinite()) {
      std::ostringstream msg;
      msg.precision(17);
      msg << motion->method() << " has no finite pose, velocity and acceleration at t = " << t;
      return failure_answer(r.line.id, "no-real-solution", msg.str());
    }
    states.push_back({{"t", t},
                      {"vertices", points(frame_vertices(s->frame))},
                      {"velocities", points(frame_vertices(s->velocity))},
                      {"accelerations", points(frame_vertices(s->acceleration))},
                      {"local_acceleration", matrix(local)}});
  }
  json out = {{"exists", true}, {"method", motion->method()}, {"states", states}};
  out["id"] = json::parse(r.line.id);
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

Eigen::VectorXd vector_field(const json& j, int d, const std::string& where) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(d))
    throw std::invalid_argument(where + " must be a list of " + std::to_string(d) + " numbers");
  Eigen::VectorXd v(d);
  for (int k = 0; k < d; ++k) v(k) = finite_field(j, static_cast<std::size_t>(k), where);
  return v;
}

// The reasons an existence cell can have, in the order of the answer's "legend": a cell's value
// is its batch status (include/uam/engine.hpp).
constexpr const char* kLegend[] = {"exists",        "no-real-solution", "degenerate-pose",
                                   "invalid-input", "ill-conditioned",  "not-found"};

// Rows of the existence grid solved between two looks at the deadline.
constexpr int kExistenceRowsPerDeadlineCheck = 8;

ApiAnswer existence_of(const Request& r, Clock::time_point deadline) {
  const json& f = r.fields;
  const Problem& problem = r.line.problem;
  const int d = static_cast<int>(problem.poses.front().rows());
  int pose = 0, vertex = 0, nx = 0, ny = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  Eigen::VectorXd origin = Eigen::VectorXd::Zero(d);
  Eigen::VectorXd u = Eigen::VectorXd::Unit(d, 0);
  Eigen::VectorXd v = Eigen::VectorXd::Unit(d, 1);
  try {
    if (!f.contains("drag") || !f["drag"].is_object())
      throw std::invalid_argument("field \"drag\" ({\"pose\": i, \"vertex\": j}) is missing");
    pose = integer_field(f["drag"], "pose", 0, static_cast<int>(problem.poses.size()) - 1, "drag");
    vertex = integer_field(f["drag"], "vertex", 0, d, "drag");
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
      origin = vector_field(p.value("origin", json()), d, "plane.origin");
      u = vector_field(p.value("u", json()), d, "plane.u");
      v = vector_field(p.value("v", json()), d, "plane.v");
    } else if (d == 3) {
      throw std::invalid_argument(
          "field \"plane\" ({\"origin\", \"u\", \"v\"}: where the grid lies) is missing; 3D "
          "poses need it");
    }
  } catch (const std::invalid_argument& e) {
    return failure_answer(r.line.id, "invalid-input", e.what());
  }
  // The poses of every cell of a block of rows, laid out as a PoseBatch, the dragged vertex at
  // the cell's centre.
  const int n = static_cast<int>(problem.poses.size());
  const std::size_t per_pose = static_cast<std::size_t>(d) * (d + 1);
  std::vector<double> base(per_pose * n);
  for (int k = 0; k < n; ++k)
    std::copy(problem.poses[k].data(), problem.poses[k].data() + per_pose,
              base.begin() + static_cast<std::ptrdiff_t>(per_pose * k));
  std::vector<int> cells;
  cells.reserve(static_cast<std::size_t>(nx) * ny);
  std::vector<double> points;
  for (int row0 = 0; row0 < ny; row0 += kExistenceRowsPerDeadlineCheck) {
    if (Clock::now() > deadline) return timeout_answer("before every row of the grid was solved");
    const int rows = std::min(kExistenceRowsPerDeadlineCheck, ny - row0);
    points.clear();
    for (int row = row0; row < row0 + rows; ++row) {
      const double b = y0 + (static_cast<double>(row) + 0.5) * (y1 - y0) / ny;
      for (int col = 0; col < nx; ++col) {
        const double a = x0 + (col + 0.5) * (x1 - x0) / nx;
        const std::size_t at = points.size();
        points.insert(points.end(), base.begin(), base.end());
        Eigen::Map<Eigen::VectorXd>(points.data() + at + per_pose * pose + d * vertex, d) =
            origin + a * u + b * v;
      }
    }
    PoseBatch batch{problem.method,
                    problem.solver,
                    problem.key_times,
                    d,
                    n,
                    points.data(),
                    static_cast<std::int64_t>(rows) * nx,
                    problem.order};
    for (const Result<SolvedMotion>& m : solve_each(batch))
      cells.push_back(m ? kBatchExists : batch_status(m.failure().reason));
  }
  int existing = 0;
  for (int c : cells) existing += c == kBatchExists;
  json out = {{"method", problem.method},
              {"drag", {{"pose", pose}, {"vertex", vertex}}},
              {"grid", {{"x", {x0, x1}}, {"y", {y0, y1}}, {"nx", nx}, {"ny", ny}}},
              {"legend", kLegend},
              {"cells", cells},
              {"existing", existing}};
  out["id"] = json::parse(r.line.id);
  return {200, "application/json", out.dump()};
}

ApiAnswer measures_of(const Request& r) {
  int samples = kDefaultSamplesPerPiece;
  if (r.fields.contains("samples")) {
    try {
      samples = integer_field(r.fields, "samples", 8, kMaxMeasureSamples, "the request");
    } catch (const std::invalid_argument& e) {
      return failure_answer(r.line.id, "invalid-input", e.what());
    }
  }
  const Result<SolvedMotion> motion = solve(r.line.problem);
  if (!motion)
    return failure_answer(r.line.id, reason_name(motion.failure().reason),
                          motion.failure().message);
  const Result<MotionMeasures> measures = measure(*motion, samples);
  if (!measures)
    return failure_answer(r.line.id, reason_name(measures.failure().reason),
                          measures.failure().message);
  json out = json::parse(measures_to_json(*measures));
  out["id"] = json::parse(r.line.id);
  out["method"] = motion->method();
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
  return state_of(*r, deadline);
}

ApiAnswer answer_existence(const std::string& body, Clock::time_point deadline) {
  ApiAnswer invalid;
  const auto r = read_request(body, &invalid);
  if (!r) return invalid;
  return existence_of(*r, deadline);
}

ApiAnswer answer_measures(const std::string& body, Clock::time_point deadline) {
  ApiAnswer invalid;
  const auto r = read_request(body, &invalid);
  if (!r) return invalid;
  if (Clock::now() > deadline) return timeout_answer("before the motion was measured");
  return measures_of(*r);
}

ApiAnswer answer_methods() {
  json kinds = json::array();
  for (const MethodInfo& k : methods())
    kinds.push_back({{"name", k.name},
                     {"min_poses", k.min_poses},
                     {"max_poses", k.max_poses},
                     {"closed_form", k.closed_form},
                     {"takes_key_times", k.takes_key_times},
                     {"takes_branches", k.takes_branches},
                     {"takes_order", k.takes_order},
                     {"unit_interval", k.unit_interval},
                     {"summary", k.summary}});
  return {200, "application/json", json{{"methods", kinds}}.dump()};
}

ApiAnswer answer_shape(const std::string& text, const std::string& name) {
  const Result<shape::Shape> read = shape::read_shape_text(text, name);
  if (!read) return failure_answer("null", "invalid-input", read.failure().message);
  json out = {{"name", name}, {"dimension", read->dimension}};
  if (read->dimension == 3) {
    json vertices = json::array(), triangles = json::array();
    for (const auto& v : read->mesh.vertices) vertices.push_back({v.x(), v.y(), v.z()});
    for (const auto& t : read->mesh.triangles) triangles.push_back({t[0], t[1], t[2]});
    out["vertices"] = std::move(vertices);
    out["triangles"] = std::move(triangles);
  } else {
    static constexpr const char* kOps[] = {"M", "L", "Q", "C", "Z"};
    json paths = json::array();
    for (const auto& path : read->paths) {
      json commands = json::array();
      for (const auto& c : path) {
        json command = json::array({kOps[static_cast<int>(c.kind)]});
        for (int k = 0; k < c.point_count(); ++k) {
          command.push_back(c.points[k].x());
          command.push_back(c.points[k].y());
        }
        commands.push_back(std::move(command));
      }
      paths.push_back(std::move(commands));
    }
    out["paths"] = std::move(paths);
  }
  return {200, "application/json", out.dump(-1, ' ', false, json::error_handler_t::replace)};
}

}  // namespace uam::viewer
