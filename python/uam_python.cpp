// The Python module `uam` (pybind11): every motion of `uam eval` from NumPy arrays, with the
// same numbers and the same failure messages, plus batch calls that run on all cores without
// the GIL. Poses are arrays of shape (N_poses, D+1, D): a pose is its D+1 points, as in
// `uam eval` lines.
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/catalog.hpp"
#include "parallel/parallel_for.hpp"
#include "reference/matfun.hpp"
#include "solver/pose.hpp"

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

// Status codes of the batch calls: 0 for a motion, else 1 + the Reason, so that
// STATUS_NAMES[status] is "exists" or reason_name of it.
constexpr std::int8_t kExists = 0;
constexpr int kReasons = 5;  // Reason's values, kNoRealSolution .. kNotFound
std::int8_t status_of(Reason r) { return static_cast<std::int8_t>(1 + static_cast<int>(r)); }
const std::int8_t kInvalid = status_of(Reason::kInvalidInput);

// One solved motion of any method, behind functions of t. Vertices are D x (D+1) (one column a
// point); Python sees their transpose, (D+1, D).
struct MotionImpl {
  std::string method;
  int dimension = 2;
  bool unit_interval = false;  // comparison motions are defined on [0, 1] only
  std::function<DynamicMatrix(double)> frame;
  std::function<DynamicMatrix(double)> vertices;
  std::function<DynamicMatrix(double)> velocities;     // empty: not in closed form
  std::function<DynamicMatrix(double)> accelerations;  // empty: not in closed form
  std::optional<DynamicMatrix> k, v;                   // K and V (closed forms and matfun)
};

// The message `uam eval` gives for a time outside a comparison motion's interval.
void check_time(const MotionImpl& m, double t, std::size_t index) {
  if (!std::isfinite(t)) throw InvalidInput("times[" + std::to_string(index) + "] is not finite");
  if (m.unit_interval && !(t >= 0.0 && t <= 1.0))
    throw InvalidInput("times[" + std::to_string(index) + "]: the comparison motion " + m.method +
                       " is defined on [0, 1] only");
}

template <int D>
DynamicMatrix checked_frame(const AnyMotion<D>& m, const std::string& name, double t) {
  const Hom<D> f = m.pose(t);
  if (!f.allFinite()) {
    // bisam's inner SAM is checked at sample times only (comparison/sam_splines.hpp).
    std::ostringstream msg;
    msg.precision(17);
    msg << name << " has no real pose at t = " << t
        << " (an inner SAM of its construction does not exist there)";
    throw NoRealSolution(msg.str());
  }
  return f;
}

// The Python side of a closed-form motion of the public API.
template <int D>
MotionImpl impl_of(const std::string& name, const Motion<D>& solved) {
  MotionImpl m;
  m.method = name;
  m.dimension = D;
  const auto motion = std::make_shared<const Motion<D>>(solved);
  m.frame = [motion](double t) { return DynamicMatrix(motion->frame(t)); };
  m.vertices = [motion](double t) { return DynamicMatrix(motion->vertices(t)); };
  m.velocities = [motion](double t) { return DynamicMatrix(motion->vertex_velocities(t)); };
  m.accelerations = [motion](double t) { return DynamicMatrix(motion->vertex_accelerations(t)); };
  m.k = motion->local_acceleration();
  m.v = motion->initial_velocity();
  return m;
}

// The motion `name` (a known method, with as many poses as it takes) through `poses` by the
// closed form (sam, uam-rest, uam-mid: the public API) or as a comparison motion; or the
// failure, as `uam eval` words it.
template <int D>
Result<MotionImpl> solve_in(const std::string& name, const std::vector<Vertices<D>>& poses) {
  const std::optional<Method> closed = parse_method(name);
  MotionImpl m;
  m.method = name;
  m.dimension = D;
  if (closed) {
    const Result<Motion<D>> solved = solve<D>(*closed, poses);
    if (!solved) return solved.failure();
    return impl_of<D>(name, *solved);
  }
  const auto made = make_motion<D>(name, poses);
  if (!made) return made.failure();
  const std::shared_ptr<const AnyMotion<D>> motion = *made;
  m.unit_interval = true;
  m.frame = [motion, name](double t) { return checked_frame<D>(*motion, name, t); };
  m.vertices = [motion, name](double t) {
    return DynamicMatrix(vertices_of<D>(Hom<D>(checked_frame<D>(*motion, name, t))));
  };
  if (motion->analytic_state(0.0)) {
    // F' and F'' are linear in the frame, so their vertices are the vertex derivatives.
    m.velocities = [motion](double t) {
      return DynamicMatrix(vertices_of<D>(Hom<D>(motion->analytic_state(t)->velocity)));
    };
    m.accelerations = [motion](double t) {
      return DynamicMatrix(vertices_of<D>(Hom<D>(motion->analytic_state(t)->acceleration)));
    };
  }
  return m;
}

// The same through the general matrix-function reference (any dimension); `name` is sam,
// uam-rest or uam-mid.
Result<MotionImpl> solve_matfun(const std::string& name, const std::vector<DynamicMatrix>& poses) {
  const std::optional<Method> method = parse_method(name);
  const auto solved = reference::matfun_solve(*method, poses);
  if (!solved) return solved.failure();
  const auto motion = std::make_shared<const reference::MatfunMotion>(*solved);
  MotionImpl m;
  m.method = name;
  m.dimension = static_cast<int>(poses[0].rows());
  m.frame = [motion](double t) { return DynamicMatrix(motion->f0 * motion->relative_pose(t)); };
  m.vertices = [motion](double t) { return motion->vertices(t); };
  m.k = motion->local_acceleration();
  m.v = *method == Method::kSam      ? DynamicMatrix(motion->theta.real())
        : *method == Method::kUamMid ? motion->velocity
                                     : DynamicMatrix::Zero(m.k->rows(), m.k->cols());
  return m;
}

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

// Poses of one configuration from data laid out as (N, d+1, d), checked finite; the messages
// name the pose, point and coordinate as `uam eval` does.
std::vector<DynamicMatrix> read_poses(const double* data, py::ssize_t count, int d) {
  std::vector<DynamicMatrix> poses;
  for (py::ssize_t p = 0; p < count; ++p) {
    DynamicMatrix v(d, d + 1);
    for (int i = 0; i <= d; ++i)
      for (int k = 0; k < d; ++k) {
        const double x = data[(p * (d + 1) + i) * d + k];
        if (!std::isfinite(x))
          throw InvalidInput("pose " + std::to_string(p) + " point " + std::to_string(i) +
                             " coordinate " + std::to_string(k) + " is not finite");
        v(k, i) = x;
      }
    poses.push_back(v);
  }
  return poses;
}

template <int D>
std::vector<Vertices<D>> fixed(const std::vector<DynamicMatrix>& poses) {
  return std::vector<Vertices<D>>(poses.begin(), poses.end());
}

// The checks of `uam eval`, in its order: the method's name, its pose count, the solver.
Result<MotionImpl> solve_any(const std::string& method, const std::vector<DynamicMatrix>& poses,
                             bool matfun) {
  const Result<const MotionKind*> kind = kind_named(method);
  if (!kind) return kind.failure();
  if (matfun && !(*kind)->closed_form)
    return Failure{Reason::kInvalidInput, "the matfun solver takes sam, uam-rest and uam-mid only"};
  if (auto fail = wrong_pose_count(**kind, poses.size())) return *fail;
  if (matfun) return solve_matfun(method, poses);
  const Eigen::Index d = poses[0].rows();
  if (d == 2) return solve_in<2>(method, fixed<2>(poses));
  if (d == 3) return solve_in<3>(method, fixed<3>(poses));
  return Failure{Reason::kInvalidInput,
                 "the closed-form solver takes 2D or 3D poses; solver=\"matfun\" takes any "
                 "dimension"};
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

bool use_matfun(const std::string& solver) {
  if (solver != "closed-form" && solver != "matfun")
    throw InvalidInput("solver must be \"closed-form\" or \"matfun\", not \"" + solver + "\"");
  return solver == "matfun";
}

// The Python-facing motion.
class PyMotion {
 public:
  explicit PyMotion(MotionImpl impl) : m_(std::move(impl)) {}

  const std::string& method() const { return m_.method; }
  int dimension() const { return m_.dimension; }

  py::array vertices(const py::object& t) const { return sample(t, m_.vertices, "vertices"); }
  py::array velocities(const py::object& t) const { return sample(t, m_.velocities, "velocities"); }
  py::array accelerations(const py::object& t) const {
    return sample(t, m_.accelerations, "accelerations");
  }
  py::array frame(const py::object& t) const { return sample(t, m_.frame, "frames", false); }
  py::array frames(int n) const {
    if (n < 2) throw InvalidInput("frames(n) needs n >= 2");
    py::array_t<double> times(n);
    auto w = times.mutable_unchecked<1>();
    // t_i = i / (n - 1), both ends exact (as Motion::uniform_frames).
    for (int i = 0; i < n; ++i) w(i) = i == n - 1 ? 1.0 : static_cast<double>(i) / (n - 1);
    return frame(times);
  }
  DynamicMatrix k() const {
    if (!m_.k) throw InvalidInput(m_.method + " is not a motion of constant local acceleration");
    return *m_.k;
  }
  DynamicMatrix v() const {
    if (!m_.v) throw InvalidInput(m_.method + " has no initial velocity V of the UAM form");
    return *m_.v;
  }
  const MotionImpl& impl() const { return m_; }

 private:
  // f at every time of t (a scalar or any array): shape t.shape + (points, coordinates), the
  // vertices transposed to points-by-row; frames are (D+1, D+1).
  py::array sample(const py::object& t, const std::function<DynamicMatrix(double)>& f,
                   const std::string& what, bool points = true) const {
    if (!f)
      throw InvalidInput(m_.method + " has no closed-form " + what +
                         " (they are those of sam, uam-rest, uam-mid and the motions with "
                         "analytic derivatives)");
    const auto times = as_double_array(t, "t");
    const int d = m_.dimension;
    const py::ssize_t rows = d + 1, cols = points ? d : d + 1;
    std::vector<py::ssize_t> shape(times.shape(), times.shape() + times.ndim());
    shape.push_back(rows);
    shape.push_back(cols);
    py::array_t<double> out(shape);
    double* o = out.mutable_data();
    const double* in = times.data();
    for (py::ssize_t i = 0; i < times.size(); ++i) {
      check_time(m_, in[i], static_cast<std::size_t>(i));
      const DynamicMatrix x = f(in[i]);
      for (py::ssize_t r = 0; r < rows; ++r)
        for (py::ssize_t c = 0; c < cols; ++c) *o++ = points ? x(c, r) : x(r, c);
    }
    return out;
  }

  MotionImpl m_;
};

PyMotion solve_one(const std::string& method, const py::object& poses, const std::string& solver) {
  const bool matfun = use_matfun(solver);
  const auto array = as_double_array(poses, "poses");
  const int d = pose_dimension(array, 0, matfun);
  const auto vs = read_poses(array.data(), array.shape(0), d);
  Result<MotionImpl> m = solve_any(method, vs, matfun);
  if (!m) raise(m.failure());
  return PyMotion(std::move(m.value()));
}

// Every real UAM through the poses (uam::solve_all): {"motions": [{"motion", "index",
// "eigenvalue", "arccosh", "measure", "default", "family_parameters", "family"}, ...],
// "complete", "searched"}.
template <int D>
py::dict solve_all_in(Method method, const std::string& name, const std::vector<DynamicMatrix>& vs,
                      double bound) {
  const auto all = solve_all<D>(method, fixed<D>(vs), bound);
  if (!all) raise(all.failure());
  py::list motions;
  for (const auto& b : all->motions) {
    py::dict entry;
    entry["motion"] = py::cast(PyMotion(impl_of<D>(name, b.motion)));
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

py::dict solve_all_of(const std::string& method, const py::object& poses, double bound) {
  const std::optional<Method> m = parse_method(method);
  if (!m || *m == Method::kSam)
    throw InvalidInput("solve_all takes uam-rest or uam-mid, not \"" + method + "\"");
  const auto array = as_double_array(poses, "poses");
  const int d = pose_dimension(array, 0, false);
  const auto vs = read_poses(array.data(), array.shape(0), d);
  return d == 2 ? solve_all_in<2>(*m, method, vs, bound) : solve_all_in<3>(*m, method, vs, bound);
}

// The configurations of a (M, N, d+1, d) array, solved on `threads` workers without the GIL.
struct Batch {
  std::vector<std::int8_t> status;
  std::vector<std::optional<MotionImpl>> motions;
};

Batch solve_batch(const std::string& method, const py::array_t<double, py::array::c_style>& a,
                  int d, bool matfun, int threads) {
  const py::ssize_t count = a.shape(0), poses = a.shape(1);
  const double* data = a.data();
  const py::ssize_t stride = poses * (d + 1) * d;
  Batch b;
  b.status.assign(static_cast<std::size_t>(count), kInvalid);
  b.motions.resize(static_cast<std::size_t>(count));
  py::gil_scoped_release release;
  parallel_for(count, threads, [&](std::int64_t i, int) {
    try {
      const auto vs = read_poses(data + i * stride, poses, d);
      Result<MotionImpl> m = solve_any(method, vs, matfun);
      const auto at = static_cast<std::size_t>(i);
      if (m) {
        b.motions[at] = std::move(m.value());
        b.status[at] = kExists;
      } else {
        b.status[at] = status_of(m.failure().reason);
      }
    } catch (const ReasonError& e) {
      b.status[static_cast<std::size_t>(i)] = status_of(e.reason);
    }
  });
  return b;
}

py::array_t<std::int8_t> status_array(const std::vector<std::int8_t>& s) {
  py::array_t<std::int8_t> out(static_cast<py::ssize_t>(s.size()));
  std::copy(s.begin(), s.end(), out.mutable_data());
  return out;
}

py::tuple solve_many(const std::string& method, const py::object& poses, const std::string& solver,
                     int threads) {
  const bool matfun = use_matfun(solver);
  const auto array = as_double_array(poses, "poses");
  const int d = pose_dimension(array, 1, matfun);
  Batch b = solve_batch(method, array, d, matfun, threads);
  py::list motions;
  for (auto& m : b.motions) {
    if (m)
      motions.append(py::cast(PyMotion(std::move(*m))));
    else
      motions.append(py::none());
  }
  return py::make_tuple(status_array(b.status), motions);
}

// The closed-form motion of one configuration sampled at the times into `out` (nt x (D+1) x D),
// on fixed-size matrices; its status (only the batch status is kept, so no message is needed).
template <int D>
std::int8_t sample_closed_form(Method method, const double* data, py::ssize_t poses,
                               const double* t, py::ssize_t nt, double* out) {
  std::vector<Vertices<D>> vs(static_cast<std::size_t>(poses));
  for (py::ssize_t p = 0; p < poses; ++p)
    for (int i = 0; i <= D; ++i)
      for (int k = 0; k < D; ++k) {
        const double x = data[(p * (D + 1) + i) * D + k];
        if (!std::isfinite(x)) return kInvalid;
        vs[static_cast<std::size_t>(p)](k, i) = x;
      }
  const Result<Motion<D>> m = solve<D>(method, vs);
  if (!m) return status_of(m.failure().reason);
  for (py::ssize_t j = 0; j < nt; ++j) {
    const Vertices<D> v = m->vertices(t[j]);
    for (int i = 0; i <= D; ++i)
      for (int k = 0; k < D; ++k) *out++ = v(k, i);
  }
  return kExists;
}

py::tuple vertices_many(const std::string& method, const py::object& poses, const py::object& t,
                        const std::string& solver, int threads) {
  const bool matfun = use_matfun(solver);
  const auto array = as_double_array(poses, "poses");
  const int d = pose_dimension(array, 1, matfun);
  const auto times = as_double_array(t, "t");
  if (times.ndim() != 1) throw InvalidInput("t must be a 1-D array of times");
  const py::ssize_t count = array.shape(0), nt = times.shape(0);
  for (py::ssize_t j = 0; j < nt; ++j)
    if (!std::isfinite(times.data()[j]))
      throw InvalidInput("times[" + std::to_string(j) + "] is not finite");
  std::vector<std::int8_t> status(static_cast<std::size_t>(count), kInvalid);
  py::array_t<double> out(
      {count, nt, static_cast<py::ssize_t>(d + 1), static_cast<py::ssize_t>(d)});
  double* o = out.mutable_data();
  const double* data = array.data();
  const double* tt = times.data();
  const py::ssize_t block = nt * (d + 1) * d, stride = array.shape(1) * (d + 1) * d;
  const py::ssize_t count_of_poses = array.shape(1);
  // sam, uam-rest and uam-mid (with their pose count, in 2D or 3D) go straight to the
  // fixed-size solver; any other case, and any failure, through the general path, which words it.
  std::optional<Method> closed = matfun ? std::nullopt : parse_method(method);
  if (closed && count_of_poses != pose_count(*closed)) closed.reset();
  {
    // Each configuration is solved and sampled in one go, its motion not kept: the memory is
    // the output's alone.
    py::gil_scoped_release release;
    parallel_for(count, threads, [&](std::int64_t i, int) {
      double* w = o + i * block;
      const auto at = static_cast<std::size_t>(i);
      if (closed) {
        const double* poses_i = data + i * stride;
        status[at] = d == 2 ? sample_closed_form<2>(*closed, poses_i, count_of_poses, tt, nt, w)
                            : sample_closed_form<3>(*closed, poses_i, count_of_poses, tt, nt, w);
        if (status[at] != kExists) std::fill(w, w + block, std::nan(""));
        return;
      }
      try {
        const Result<MotionImpl> m =
            solve_any(method, read_poses(data + i * stride, count_of_poses, d), matfun);
        if (!m) {
          status[at] = status_of(m.failure().reason);
        } else {
          for (py::ssize_t j = 0; j < nt; ++j) {
            check_time(*m, tt[j], static_cast<std::size_t>(j));
            const DynamicMatrix x = m->vertices(tt[j]);
            for (int r = 0; r <= d; ++r)
              for (int c = 0; c < d; ++c) w[(j * (d + 1) + r) * d + c] = x(c, r);
          }
          status[at] = kExists;
          return;
        }
      } catch (const ReasonError& e) {
        status[at] = status_of(e.reason);
      }
      std::fill(w, w + block, std::nan(""));
    });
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
      "any D with solver='matfun'). The numbers and failure messages are those of `uam eval`.";
  module.attr("__version__") = UAM_VERSION;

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
  for (const auto& k : uam::motion_kinds())
    methods[py::str(k.name)] = py::make_tuple(
        k.min_poses, k.max_poses < 0 ? py::object(py::none()) : py::int_(k.max_poses));
  module.attr("METHODS") = methods;

  py::class_<PyMotion>(module, "Motion",
                       "A solved motion. Times may be scalars or arrays of any shape; the result "
                       "has that shape followed by the pose's (points, coordinates).")
      .def_property_readonly("method", &PyMotion::method)
      .def_property_readonly("dimension", &PyMotion::dimension)
      .def("vertices", &PyMotion::vertices, py::arg("t"),
           "The points at time t: for a SAM F0 exp(t L), for a UAM F0 (C(t) + V S(t)) with "
           "C = cosh(t sqrt K), S = sinh(t sqrt K) / sqrt K (principal branch), applied to the "
           "first pose's frame. Comparison motions are defined on [0, 1] only.")
      .def("velocity", &PyMotion::velocities, py::arg("t"),
           "d/dt of vertices(t), in closed form (sam, uam-rest, uam-mid and motions with "
           "analytic derivatives; else uam.InvalidInput).")
      .def("acceleration", &PyMotion::accelerations, py::arg("t"),
           "d^2/dt^2 of vertices(t): A'' = A K for the UAMs.")
      .def("frame", &PyMotion::frame, py::arg("t"),
           "The homogeneous world frame F(t), (D+1) x (D+1), of each time.")
      .def("frames", &PyMotion::frames, py::arg("n"),
           "F(t) at n >= 2 uniform times t_i = i / (n - 1) in [0, 1].")
      .def_property_readonly("K", &PyMotion::k,
                             "K = A^-1 A'', the constant local acceleration (L^2 for a SAM); "
                             "K = arccosh(G1)^2 (uam-rest), 4 arccosh(c)^2 (uam-mid).")
      .def_property_readonly("V", &PyMotion::v,
                             "V = A'(0): L = log G1 for a SAM, 0 for a UAM from rest, "
                             "(Gm - C(1/2)) S(1/2)^-1 for uam-mid.");

  module.def("solve", &solve_one, py::arg("method"), py::arg("poses"),
             py::arg("solver") = "closed-form",
             "The motion `method` (uam.METHODS) through `poses` (N_poses, D+1, D): P0, P1 for "
             "sam and uam-rest, P0, Pm, P1 for uam-mid (Pm at t = 1/2), or more for the spline "
             "motions. Raises uam.NoRealSolution (no real motion: an eigenvalue on the branch "
             "cut, (-inf, 0] for the log of a SAM, (-inf, -1] for arccosh, that no other branch "
             "avoids), uam.DegeneratePose, uam.InvalidInput, uam.IllConditioned or "
             "uam.NotFound (a search found none, with no proof that none exists), with the "
             "message of `uam eval`.");
  module.def("solve_all", &solve_all_of, py::arg("method"), py::arg("poses"),
             py::arg("bound") = 4.0 * 3.14159265358979323846,
             "Every real UAM of uam-rest or uam-mid through `poses` whose arccosh values theta "
             "have |Im theta| <= pi + bound (docs/math.md, \"Every real UAM\"): a dict with "
             "\"motions\" (a list of dicts: \"motion\", \"index\", \"eigenvalue\", "
             "\"arccosh\", \"measure\", \"default\", \"family_parameters\", \"family\"; in "
             "increasing measure, the one uam.solve returns marked default), \"complete\" and "
             "\"searched\". Raises uam.NoRealSolution only where no real UAM exists.");
  module.def("solve_many", &solve_many, py::arg("method"), py::arg("poses"),
             py::arg("solver") = "closed-form", py::arg("threads") = 0,
             "Solves each configuration of poses (M, N_poses, D+1, D) on `threads` workers "
             "(0: all cores) without the GIL. Returns (status, motions): status[i] indexes "
             "uam.STATUS_NAMES (0 exists), motions[i] a Motion or None.");
  module.def("vertices_many", &vertices_many, py::arg("method"), py::arg("poses"), py::arg("t"),
             py::arg("solver") = "closed-form", py::arg("threads") = 0,
             "The vertices of each configuration's motion at the times t (1-D): returns "
             "(status, vertices) with vertices of shape (M, len(t), D+1, D), NaN where "
             "status != 0.");
}
