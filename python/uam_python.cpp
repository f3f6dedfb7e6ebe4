// The Python module `uam` (pybind11): every motion of `uam eval` from NumPy arrays, with the
// same numbers and the same failure messages, plus batch calls that run on all cores without
// the GIL. Poses are arrays of shape (N_poses, D+1, D): a pose is its D+1 points, as in
// `uam eval` lines.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <uam/engine.hpp>
#include <uam/measures.hpp>
#include <uam/version.hpp>
#include <vector>

namespace py = pybind11;

namespace uam::python {
namespace {

using DynamicMatrix = Eigen::MatrixXd;

// A failure crossing into Python: translated to uam.<reason> (see the module's registration).
struct ReasonError : std::runtime_error {
  ReasonError(Reason r, const std::string& message) : std::runtime_error(message), reason(r) {}
  Reason reason;
};
struct NoRealSolution : ReasonError {
  explicit NoRealSolution(const std::string& m) : ReasonError(Reason::kNoRealSolution, m) {}
};
struct DegeneratePose : ReasonError {
  explicit DegeneratePose(const std::string& m) : ReasonError(Reason::kDegeneratePose, m) {}
};
struct InvalidInput : ReasonError {
  explicit InvalidInput(const std::string& m) : ReasonError(Reason::kInvalidInput, m) {}
};
struct IllConditioned : ReasonError {
  explicit IllConditioned(const std::string& m) : ReasonError(Reason::kIllConditioned, m) {}
};
struct NotFound : ReasonError {
  explicit NotFound(const std::string& m) : ReasonError(Reason::kNotFound, m) {}
};

[[noreturn]] void raise(const Failure& f) {
  switch (f.reason) {
    case Reason::kNoRealSolution:
      throw NoRealSolution(f.message);
    case Reason::kDegeneratePose:
      throw DegeneratePose(f.message);
    case Reason::kIllConditioned:
      throw IllConditioned(f.message);
    case Reason::kNotFound:
      throw NotFound(f.message);
    case Reason::kInvalidInput:
      break;
  }
  throw InvalidInput(f.message);
}

constexpr int kReasons = 5;  // Reason's values, kNoRealSolution .. kNotFound

// A C-ordered float64 copy of `object`, or InvalidInput saying what is wrong with it.
py::array_t<double, py::array::c_style> as_double_array(const py::object& object,
                                                        const std::string& what) {
  py::array array = py::array::ensure(object);
  if (!array) throw InvalidInput(what + " is not an array");
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw InvalidInput(what + " must hold real numbers, not dtype " +
                       std::string(py::str(array.dtype())));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
}

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// Checks the shape (leading..., N, d+1, d) of a poses array and returns d.
int pose_dimension(const py::array& a, py::ssize_t leading, bool general) {
  const py::ssize_t nd = a.ndim();
  if (nd != leading + 3)
    throw InvalidInput("poses must have shape " +
                       std::string(leading ? "(M, N_poses, D+1, D)" : "(N_poses, D+1, D)") +
                       ", not " + shape_text(a));
  const py::ssize_t d = a.shape(nd - 1);
  if (a.shape(nd - 2) != d + 1 || d < 1 || (!general && d != 2 && d != 3))
    throw InvalidInput("a pose is D+1 points of D coordinates with D = 2 or 3" +
                       std::string(general ? " (any D >= 1 with solver=\"matfun\")" : "") +
                       "; poses has shape " + shape_text(a));
  return static_cast<int>(d);
}

Solver solver_named(const std::string& name) {
  const std::optional<Solver> s = parse_solver(name);
  if (!s) throw InvalidInput("solver must be \"closed-form\" or \"matfun\", not \"" + name + "\"");
  return *s;
}

std::vector<double> key_times_of(const std::optional<std::vector<double>>& key_times) {
  return key_times ? *key_times : std::vector<double>{};
}

// The problem of one configuration: `method` through the poses of a (N, d+1, d) array.
Problem problem_of(const std::string& method, const py::object& poses, const std::string& solver,
                   const std::optional<std::vector<double>>& key_times, int order = 0) {
  Problem p{method, {}, key_times_of(key_times), solver_named(solver)};
  p.order = order;
  const auto array = as_double_array(poses, "poses");
  const int d = pose_dimension(array, 0, p.solver == Solver::kMatfun);
  const py::ssize_t per = static_cast<py::ssize_t>(d + 1) * d;
  for (py::ssize_t k = 0; k < array.shape(0); ++k)
    p.poses.push_back(Eigen::Map<const DynamicMatrix>(array.data() + k * per, d, d + 1));
  return p;
}

// The Python-facing motion: a uam::SolvedMotion.
class PyMotion {
 public:
  explicit PyMotion(SolvedMotion m) : m_(std::move(m)) {}

  const std::string& method() const { return m_.method(); }
  int dimension() const { return m_.dimension(); }
  py::array poses() const {
    const Problem& p = m_.problem();
    const int d = dimension();
    py::array_t<double> out({static_cast<py::ssize_t>(p.poses.size()),
                             static_cast<py::ssize_t>(d + 1), static_cast<py::ssize_t>(d)});
    double* o = out.mutable_data();
    for (const DynamicMatrix& pose : p.poses)
      for (int i = 0; i <= d; ++i)
        for (int k = 0; k < d; ++k) *o++ = pose(k, i);
    return out;
  }
  std::vector<double> key_times() const { return m_.problem().key_times; }
  std::vector<double> knots() const { return m_.knots(); }
  py::tuple domain() const { return py::make_tuple(m_.t_min(), m_.t_max()); }
  std::string solver() const { return solver_name(m_.problem().solver); }

  py::array vertices(const py::object& t) const {
    return sample(t, [&](double s) { return m_.vertices(s); });
  }
  py::array velocities(const py::object& t) const {
    derivatives("velocities");
    return sample(t, [&](double s) { return frame_vertices(m_.state(s)->velocity); });
  }
  py::array accelerations(const py::object& t) const {
    derivatives("accelerations");
    return sample(t, [&](double s) { return frame_vertices(m_.state(s)->acceleration); });
  }
  py::array frame(const py::object& t) const {
    return sample(
        t, [&](double s) { return m_.frame(s); }, false);
  }
  // At t_i = i / (n - 1), both ends exact, by the engine's uniform frames (recurrences for the
  // closed forms).
  py::array frames(int n) const {
    if (n < 2) throw InvalidInput("frames(n) needs n >= 2");
    const py::ssize_t size = dimension() + 1;
    py::array_t<double> out({static_cast<py::ssize_t>(n), size, size});
    double* o = out.mutable_data();
    {
      py::gil_scoped_release unlocked;
      m_.uniform_frames(n, 0.0, 1.0, o);
    }
    for (int i = 0; i < n; ++i) {
      const double* f = o + i * size * size;
      if (!std::all_of(f, f + size * size, [](double x) { return std::isfinite(x); }))
        raise(m_.undefined_at(i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1)));
    }
    return out;
  }
  DynamicMatrix k() const {
    if (!m_.local_acceleration())
      throw InvalidInput(method() + " is not a motion of constant local acceleration");
    return *m_.local_acceleration();
  }
  DynamicMatrix m() const {
    if (!m_.local_derivative())
      throw InvalidInput(method() +
                         " is not an order-n motion from rest (order-n-rest, jerk-rest)");
    return *m_.local_derivative();
  }
  DynamicMatrix v() const {
    if (!m_.initial_velocity())
      throw InvalidInput(method() + " has no initial velocity V of the UAM form");
    return *m_.initial_velocity();
  }
  py::object measures(int samples) const {
    Result<MotionMeasures> m = measure(m_, samples);
    if (!m) raise(m.failure());
    return py::module_::import("json").attr("loads")(measures_to_json(*m));
  }
  std::string repr() const {
    const Problem& p = m_.problem();
    std::ostringstream out;
    out.precision(17);
    out << "uam.Motion(method='" << method() << "', D=" << dimension();
    if (p.solver != Solver::kClosedForm) out << ", solver='" << solver() << "'";
    out << ", poses=[";
    for (std::size_t i = 0; i < p.poses.size(); ++i) {
      out << (i ? ", " : "") << "[";
      for (Eigen::Index c = 0; c < p.poses[i].cols(); ++c) {
        out << (c ? ", " : "") << "(";
        for (Eigen::Index k = 0; k < p.poses[i].rows(); ++k)
          out << (k ? ", " : "") << p.poses[i](k, c);
        out << ")";
      }
      out << "]";
    }
    out << "]";
    if (!p.key_times.empty()) {
      out << ", key_times=[";
      for (std::size_t i = 0; i < p.key_times.size(); ++i) out << (i ? ", " : "") << p.key_times[i];
      out << "]";
    }
    return out.str() + ")";
  }

 private:
  void derivatives(const std::string& what) const {
    if (!m_.has_analytic_derivatives())
      throw InvalidInput(method() + " has no closed-form " + what +
                         " (they are those of sam, uam-rest, uam-mid and the motions with "
                         "analytic derivatives)");
  }

  // f at every time of t (a scalar or any array): shape t.shape + (points, coordinates), the
  // vertices transposed to points-by-row; frames are (D+1, D+1).
  template <class F>
  py::array sample(const py::object& t, F f, bool points = true) const {
    const auto times = as_double_array(t, "t");
    const int d = dimension();
    const py::ssize_t rows = d + 1, cols = points ? d : d + 1;
    std::vector<py::ssize_t> shape(times.shape(), times.shape() + times.ndim());
    shape.push_back(rows);
    shape.push_back(cols);
    py::array_t<double> out(shape);
    double* o = out.mutable_data();
    const double* in = times.data();
    for (py::ssize_t i = 0; i < times.size(); ++i) {
      const double s = in[i];
      if (!std::isfinite(s)) throw InvalidInput("times[" + std::to_string(i) + "] is not finite");
      if (!(s >= m_.t_min() && s <= m_.t_max()))
        throw InvalidInput("times[" + std::to_string(i) + "]: the comparison motion " + method() +
                           " is defined on [0, 1] only");
      const DynamicMatrix x = f(s);
      if (!x.allFinite()) raise(m_.undefined_at(s));
      for (py::ssize_t r = 0; r < rows; ++r)
        for (py::ssize_t c = 0; c < cols; ++c) *o++ = points ? x(c, r) : x(r, c);
    }
    return out;
  }

  SolvedMotion m_;
};

PyMotion solve_one(const std::string& method, const py::object& poses, const std::string& solver,
                   const std::optional<std::vector<double>>& key_times, int order) {
  Result<SolvedMotion> m = solve(problem_of(method, poses, solver, key_times, order));
  if (!m) raise(m.failure());
  return PyMotion(std::move(m.value()));
}

// Every real UAM through the poses (uam::solve_all): {"motions": [{"motion", "index",
// "eigenvalue", "arccosh", "measure", "default", "family_parameters", "family"}, ...],
// "complete", "searched"}.
py::dict solve_all_of(const std::string& method, const py::object& poses, double bound,
                      const std::optional<std::vector<double>>& key_times, int order) {
  const MethodInfo* info = find_method(method);
  if (!info || !info->takes_branches)
    throw InvalidInput(
        "solve_all takes uam-rest, uam-mid, order-3, order-n-rest or jerk-rest, not \"" + method +
        "\"");
  Problem p = problem_of(method, poses, "closed-form", key_times, order);
  p.bound = bound;
  const Result<SolvedBranches> all = solve_all(p);
  if (!all) raise(all.failure());
  py::list motions;
  for (const SolvedBranch& b : all->motions) {
    py::dict entry;
    entry["motion"] = py::cast(PyMotion(b.motion));
    entry["index"] = py::cast(b.index);
    entry["eigenvalue"] = py::cast(b.eigenvalue);
    entry["arccosh"] = py::cast(b.arccosh);
    entry["measure"] = b.measure;
    entry["default"] = b.is_default;
    entry["family_parameters"] = b.family_parameters;
    entry["family"] = b.family;
    motions.append(entry);
  }
  py::dict out;
  out["motions"] = motions;
  out["complete"] = all->complete;
  out["searched"] = all->searched;
  return out;
}

// The batch of a (M, N, d+1, d) array, which `array` keeps alive.
PoseBatch batch_of(const std::string& method, const py::array_t<double, py::array::c_style>& array,
                   const std::string& solver, const std::optional<std::vector<double>>& key_times,
                   int order) {
  const Solver s = solver_named(solver);
  const int d = pose_dimension(array, 1, s == Solver::kMatfun);
  return PoseBatch{method,
                   s,
                   key_times_of(key_times),
                   d,
                   static_cast<int>(array.shape(1)),
                   array.data(),
                   static_cast<std::int64_t>(array.shape(0)),
                   order};
}

py::array_t<std::int8_t> status_array(const std::vector<BatchStatus>& s) {
  py::array_t<std::int8_t> out(static_cast<py::ssize_t>(s.size()));
  std::copy(s.begin(), s.end(), out.mutable_data());
  return out;
}

py::tuple solve_many(const std::string& method, const py::object& poses, const std::string& solver,
                     int threads, const std::optional<std::vector<double>>& key_times, int order) {
  const auto array = as_double_array(poses, "poses");
  const PoseBatch batch = batch_of(method, array, solver, key_times, order);
  std::vector<Result<SolvedMotion>> solved;
  {
    py::gil_scoped_release release;
    solved = solve_each(batch, threads);
  }
  std::vector<BatchStatus> status;
  py::list motions;
  for (Result<SolvedMotion>& m : solved) {
    status.push_back(m ? kBatchExists : batch_status(m.failure().reason));
    if (m)
      motions.append(py::cast(PyMotion(std::move(m.value()))));
    else
      motions.append(py::none());
  }
  return py::make_tuple(status_array(status), motions);
}

py::tuple vertices_many(const std::string& method, const py::object& poses, const py::object& t,
                        const std::string& solver, int threads,
                        const std::optional<std::vector<double>>& key_times, int order) {
  const auto array = as_double_array(poses, "poses");
  const PoseBatch batch = batch_of(method, array, solver, key_times, order);
  const auto times = as_double_array(t, "t");
  if (times.ndim() != 1) throw InvalidInput("t must be a 1-D array of times");
  const py::ssize_t nt = times.shape(0);
  for (py::ssize_t j = 0; j < nt; ++j)
    if (!std::isfinite(times.data()[j]))
      throw InvalidInput("times[" + std::to_string(j) + "] is not finite");
  const int d = batch.dimension;
  py::array_t<double> out({static_cast<py::ssize_t>(batch.count), nt,
                           static_cast<py::ssize_t>(d + 1), static_cast<py::ssize_t>(d)});
  std::vector<BatchStatus> status;
  {
    py::gil_scoped_release release;
    status = sample_vertices_each(batch, std::span<const double>(times.data(), nt),
                                  out.mutable_data(), threads);
  }
  return py::make_tuple(status_array(status), out);
}

}  // namespace
}  // namespace uam::python

PYBIND11_MODULE(uam, module) {
  using namespace uam::python;
  module.doc() =
      "Steady (SAM) and uniformly accelerated (UAM) affine motions in closed form.\n\n"
      "Poses are arrays of shape (N_poses, D+1, D): each pose is its D+1 points (D = 2 or 3;\n"
      "any D with solver='matfun'). Every call goes through the engine of the C++ library\n"
      "(<uam/engine.hpp>), so the numbers and failure messages are those of `uam eval`.\n\n"
      "  solve(method, poses, solver, key_times, order) -> Motion\n"
      "  solve_all(method, poses, bound, key_times, order) -> every real motion (a dict)\n"
      "  solve_many(method, poses, solver, threads, key_times, order)    -> (status, motions)\n"
      "  vertices_many(method, poses, t, solver, threads, key_times, order) -> (status, "
      "vertices)\n"
      "METHODS gives each method's pose counts; STATUS_NAMES the batch statuses.";
  module.attr("__version__") = uam::kVersion;

  static py::exception<ReasonError> error(module, "Error");
  py::register_exception<NoRealSolution>(module, "NoRealSolution", error.ptr());
  py::register_exception<DegeneratePose>(module, "DegeneratePose", error.ptr());
  py::register_exception<InvalidInput>(module, "InvalidInput", error.ptr());
  py::register_exception<IllConditioned>(module, "IllConditioned", error.ptr());
  py::register_exception<NotFound>(module, "NotFound", error.ptr());

  py::tuple names(1 + kReasons);
  names[0] = "exists";
  for (int r = 0; r < kReasons; ++r)
    names[static_cast<std::size_t>(1 + r)] = uam::reason_name(static_cast<uam::Reason>(r));
  module.attr("STATUS_NAMES") = names;
  // Each method with the pose counts it takes: (min, max), max None for any number.
  py::dict methods;
  for (const auto& k : uam::methods())
    methods[py::str(k.name)] = py::make_tuple(
        k.min_poses, k.max_poses < 0 ? py::object(py::none()) : py::int_(k.max_poses));
  module.attr("METHODS") = methods;

  py::class_<PyMotion>(module, "Motion",
                       "A solved motion. Times may be scalars or arrays of any shape; the result "
                       "has that shape followed by the pose's (points, coordinates).")
      .def_property_readonly("method", &PyMotion::method, "The method's name (uam.METHODS).")
      .def_property_readonly("dimension", &PyMotion::dimension, "D: 2, 3 (or any with matfun).")
      .def_property_readonly("solver", &PyMotion::solver, "'closed-form' or 'matfun'.")
      .def_property_readonly("poses", &PyMotion::poses,
                             "The poses it was solved through, (N_poses, D+1, D).")
      .def_property_readonly("key_times", &PyMotion::key_times,
                             "The key times it was solved at ([] for the method's own).")
      .def_property_readonly("knots", &PyMotion::knots,
                             "The times between which it is smooth (its key times, or [0, 1]).")
      .def_property_readonly("domain", &PyMotion::domain,
                             "(t_min, t_max): [0, 1] for the comparison motions, else "
                             "(-inf, inf).")
      .def("vertices", &PyMotion::vertices, py::arg("t"),
           "The points at time t: for a SAM F0 exp(t L), for a UAM F0 (C(t) + V S(t)) with "
           "C = cosh(t sqrt K), S = sinh(t sqrt K) / sqrt K (principal branch), applied to the "
           "first pose's frame. Comparison motions are defined on [0, 1] only.")
      .def("velocity", &PyMotion::velocities, py::arg("t"),
           "d/dt of vertices(t), in closed form (sam, uam-rest, uam-mid, uam-spline; else "
           "uam.InvalidInput).")
      .def("acceleration", &PyMotion::accelerations, py::arg("t"),
           "d^2/dt^2 of vertices(t): A'' = A K for the UAMs.")
      .def("frame", &PyMotion::frame, py::arg("t"),
           "The homogeneous world frame F(t), (D+1) x (D+1), of each time.")
      .def("frames", &PyMotion::frames, py::arg("n"),
           "F(t) at n >= 2 uniform times t_i = i / (n - 1) in [0, 1], shape (n, D+1, D+1). For "
           "sam, uam-rest and uam-mid by recurrences (about one matrix product a frame; within "
           "1e-12 of the poses' scale of frame(t_i), the ends exact), else frame(t_i) each.")
      .def("measures", &PyMotion::measures, py::arg("samples") = uam::kDefaultSamplesPerPiece,
           "The measures of `uam compare` over [0, 1] (a dict: local acceleration, "
           "unsteadiness, per-vertex arc length, speed, curvature and cusps, volumes, rigidity "
           "and similarity), from `samples` midpoints per smooth piece.")
      .def_property_readonly("K", &PyMotion::k,
                             "K = A^-1 A'', the constant local acceleration (L^2 for a SAM); "
                             "K = arccosh(G1)^2 (uam-rest), 4 arccosh(c)^2 (uam-mid); in the "
                             "key times' clock where they are given.")
      .def_property_readonly("M", &PyMotion::m,
                             "M = A^-1 A^(n), the constant n-th local derivative of order-n-rest "
                             "and jerk-rest (A(t) = F_n(t^n M)).")
      .def_property_readonly("V", &PyMotion::v,
                             "V = A'(0): L = log G1 for a SAM, 0 for a UAM from rest, "
                             "(Gm - C(1/2)) S(1/2)^-1 for uam-mid.")
      .def("__repr__", &PyMotion::repr);

  module.def("solve", &solve_one, py::arg("method"), py::arg("poses"),
             py::arg("solver") = "closed-form", py::arg("key_times") = py::none(),
             py::arg("order") = 0,
             "The motion `method` (uam.METHODS) through `poses` (N_poses, D+1, D): P0, P1 for "
             "sam and uam-rest, P0, Pm, P1 for uam-mid (Pm at t = 1/2), or more for the spline "
             "motions. key_times (uam-mid, uam-spline): one increasing time per pose, at which "
             "the motion meets it and in whose clock it is read. order (order-n-rest): n from 1 "
             "to 6, A(t) = F_n(t^n M) with M = A^-1 A^(n) constant (Motion.M). Raises "
             "uam.NoRealSolution (no "
             "real motion: an eigenvalue on the branch cut, (-inf, 0] for the log of a SAM, "
             "(-inf, -1] for arccosh, that no other branch avoids), uam.DegeneratePose, "
             "uam.InvalidInput, uam.IllConditioned or uam.NotFound (a search found none, with "
             "no proof that none exists), with the message of `uam eval`.");
  module.def("solve_all", &solve_all_of, py::arg("method"), py::arg("poses"),
             py::arg("bound") = uam::kDefaultBranchBound, py::arg("key_times") = py::none(),
             py::arg("order") = 0,
             "Every real UAM of uam-rest or uam-mid through `poses` whose arccosh values theta "
             "have |Im theta| <= pi + bound (docs/math.md, \"Every real UAM\"), or of uam-mid at "
             "its key_times (docs/math.md, \"Key times: the spectrum\"; the default bound): a "
             "dict with \"motions\" (a list of dicts: \"motion\", \"index\", \"eigenvalue\", "
             "\"arccosh\", \"measure\", \"default\", \"family_parameters\", \"family\"; in "
             "increasing measure, the one uam.solve returns marked default), \"complete\" and "
             "\"searched\". Raises uam.NoRealSolution only where no real UAM exists. For order-3: "
             "every order-3 motion Newton reaches from its seeds (\"complete\" false, "
             "\"searched\" says from which; the bound is not taken). For order-n-rest (order "
             "3 to 6) and jerk-rest: every real root at each simple real eigenvalue of G1 within "
             "|x|^(1/n) <= 6 pi.");
  module.def("solve_many", &solve_many, py::arg("method"), py::arg("poses"),
             py::arg("solver") = "closed-form", py::arg("threads") = 0,
             py::arg("key_times") = py::none(), py::arg("order") = 0,
             "Solves each configuration of poses (M, N_poses, D+1, D) on `threads` workers "
             "(0: all cores) without the GIL. Returns (status, motions): status[i] indexes "
             "uam.STATUS_NAMES (0 exists), motions[i] a Motion or None.");
  module.def("vertices_many", &vertices_many, py::arg("method"), py::arg("poses"), py::arg("t"),
             py::arg("solver") = "closed-form", py::arg("threads") = 0,
             py::arg("key_times") = py::none(), py::arg("order") = 0,
             "The vertices of each configuration's motion at the times t (1-D): returns "
             "(status, vertices) with vertices of shape (M, len(t), D+1, D), NaN where "
             "status != 0 (a failed solve, or a time outside the motion's domain).");
}
