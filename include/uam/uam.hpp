// uam: affine motions through given poses, in closed form.
//
// A pose is a triangle (2D) or a tetrahedron (3D): D+1 vertices in general position. Its frame
// F = [[e1 .. eD, o], [0, 1]] holds the edges from the first vertex and that vertex
// (docs/math.md, "Frames"). A motion through the poses P0, (Pm,) P1 is a family of frames
// F(t) = F0 A(t) with A(0) = I that meets them at t = 0, (1/2,) 1, and whose local acceleration
// is constant: A''(t) = A(t) K (thesis eq. 3.1; docs/math.md, "Uniformly accelerated motions").
//
//   Method::kSam      steady affine motion, A(t) = G1^t = exp(t log G1), G1 = F0^-1 F1;
//                     K = L^2 with L = log G1 (thesis sec. 3.3; docs/math.md, "SAM").
//   Method::kUamRest  UAM from rest, A'(0) = 0: A(t) = cosh(t arccosh G1) (thesis sec. 3.4,
//                     case 1; docs/math.md, "UAM from rest").
//   Method::kUamMid   UAM through Pm at t = 1/2: K = 4 arccosh(c)^2, c = Fm^-1 (F0 + F1) / 2
//                     (thesis sec. 3.5, case 2; docs/math.md, "UAM through a midpoint").
//
// solve() takes the principal branch (log, arccosh and square roots with their cut on the
// negative real axis). It exists iff the linear part of G1 (SAM) has no real eigenvalue in
// (-inf, 0], or that of G1 (uam-rest) or c (uam-mid) none in (-inf, -1] (docs/math.md,
// "Existence"). Other real UAMs through the same poses (frames that turn further, and families
// where G1 or c is derogatory) are listed by solve_all(); where the principal motion does not
// exist but another does, solve() returns the least-measure one. solve() returns a motion only
// after it has met its own poses; otherwise it says why not (Failure).
//
// This header is the whole public API; it needs Eigen and the standard library only. Link
// against the CMake target uam::uam (find_package(uam CONFIG REQUIRED)).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace uam {

/// A pose: D+1 vertices in R^D, one per column (a triangle in 2D, a tetrahedron in 3D).
template <int D>
using Vertices = Eigen::Matrix<double, D, D + 1>;

/// A homogeneous (D+1)x(D+1) matrix [[linear, translation], [0, corner]]: a frame or a relative
/// motion (corner 1), or a velocity or acceleration (corner 0).
template <int D>
using Homogeneous = Eigen::Matrix<double, D + 1, D + 1>;

/// The three closed forms (see the top of this file).
enum class Method { kSam, kUamRest, kUamMid };

/// "sam", "uam-rest", "uam-mid": the names the command line and `uam eval` use.
const char* method_name(Method m);
/// The method of a name method_name() returns, or nothing.
std::optional<Method> parse_method(std::string_view name);
/// Number of poses the method interpolates: 2, or 3 for uam-mid.
int pose_count(Method m);

/// Why a motion does not exist (the `reason` field of `uam eval`).
enum class Reason {
  kNoRealSolution,  // no real motion exists: an eigenvalue on the branch cut that no other
                    // branch avoids (docs/math.md, "Existence", "Every real UAM")
  kDegeneratePose,  // collinear (2D) or coplanar (3D) vertices, or a non-invertible frame
  kInvalidInput,    // malformed or non-finite input, or a motion beyond double range
  kIllConditioned,  // no evaluation path reproduces the poses within their conditioning
  kNotFound,        // a search (key times) found no real UAM, and no proof says none exists;
                    // the message says what was searched (docs/math.md, "Every real UAM")
};

/// "no-real-solution", "degenerate-pose", "invalid-input", "ill-conditioned", "not-found".
const char* reason_name(Reason r);

struct Failure {
  Reason reason;
  std::string message;  // says what is wrong: which eigenvalue of which matrix, on which cut
};

/// Either a T or a Failure (a small stand-in for C++23 std::expected).
template <class T>
class Result {
 public:
  Result(T&& value) : v_(std::in_place_index<0>, std::move(value)) {}  // NOLINT: implicit
  Result(const T& value) : v_(std::in_place_index<0>, value) {}        // NOLINT: implicit
  Result(Failure failure) : v_(std::move(failure)) {}                  // NOLINT: implicit

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  /// Precondition: ok().
  const T& value() const { return std::get<0>(v_); }
  T& value() { return std::get<0>(v_); }
  const T& operator*() const { return value(); }
  const T* operator->() const { return &value(); }
  /// Precondition: !ok().
  const Failure& failure() const { return std::get<1>(v_); }

 private:
  std::variant<T, Failure> v_;
};

/// A frame and its first two time derivatives at one time: A(t), A'(t), A''(t) (or F, F', F''
/// for world frames).
template <int D>
struct MotionState {
  Homogeneous<D> pose;
  Homogeneous<D> velocity;
  Homogeneous<D> acceleration;
};

template <int D>
class ClosedFormMotion;  // the evaluator behind Motion (solver/motion.hpp)

/// A solved motion. Copies share one immutable evaluator, so a Motion is cheap to copy and safe
/// to read from several threads. Cost of each query at one time t: on a well-conditioned
/// eigenbasis, one complex scalar function per eigenvalue (exp for a SAM; cosh and sinh for a
/// UAM) and a few (D+1)x(D+1) products; elsewhere the divided differences of two entire
/// kernels at the D+1 eigenvalues (docs/math.md, "Homogeneous matrix functions").
template <int D>
class Motion {
 public:
  Motion(Method m, std::shared_ptr<const ClosedFormMotion<D>> evaluator);

  Method method() const { return method_; }

  /// The world frame F(t) = F0 A(t); equals the frame of P0, (Pm,) P1 at t = 0, (1/2,) 1.
  Homogeneous<D> frame(double t) const;
  /// The vertices at time t: the first vertex is F(t)'s translation, vertex i that plus edge i.
  Vertices<D> vertices(double t) const;
  /// d/dt of vertices(t).
  Vertices<D> vertex_velocities(double t) const;
  /// d^2/dt^2 of vertices(t).
  Vertices<D> vertex_accelerations(double t) const;

  /// A(t) = F0^-1 F(t), the motion relative to the first pose (A(0) = I).
  Homogeneous<D> relative(double t) const;
  /// A'(t): for a SAM, A(t) L; for a UAM, K S(t) + V C(t) (docs/math.md, "UAM").
  Homogeneous<D> relative_velocity(double t) const;
  /// A''(t) = A(t) K.
  Homogeneous<D> relative_acceleration(double t) const;
  /// A(t), A'(t) and A''(t) together, for the cost of one of them.
  MotionState<D> relative_state(double t) const;

  /// K = A^-1 A'', constant (L^2 for a SAM); corner 0.
  const Homogeneous<D>& local_acceleration() const;
  /// V = A'(0) (L = log G1 for a SAM, 0 for a UAM from rest); corner 0.
  const Homogeneous<D>& initial_velocity() const;
  /// F0, the frame of the first pose.
  const Homogeneous<D>& first_frame() const;

  /// F(t) at n >= 2 uniform times t_i = t0 + i (t1 - t0) / (n - 1); empty for n < 2. By
  /// recurrences, at about one matrix product a frame (fewer where the motion grows fast):
  /// within 1e-12 of the poses' scale of frame(t_i), beside what F changes by with t_i's last
  /// bit (docs/performance.md, "Uniform frames"); the first and last are frame(t0) and
  /// frame(t1).
  std::vector<Homogeneous<D>> uniform_frames(int n, double t0 = 0.0, double t1 = 1.0) const;
  /// vertices(t) at the same uniform times.
  std::vector<Vertices<D>> uniform_vertices(int n, double t0 = 0.0, double t1 = 1.0) const;

 private:
  Method method_;
  std::shared_ptr<const ClosedFormMotion<D>> evaluator_;
};

/// The motion of method m through `poses` (pose_count(m) of them: P0, P1 or P0, Pm, P1).
/// Returns a motion only if it meets every pose within rounding of its conditioning
/// (docs/reliability.md); otherwise the Failure says why: degenerate-pose, no-real-solution
/// (which eigenvalue lies on which cut), invalid-input (wrong count, non-finite input, or a
/// motion beyond double range) or ill-conditioned (the residual). Cost: a few microseconds in
/// 3D (docs/performance.md).
template <int D>
Result<Motion<D>> solve(Method m, const std::vector<Vertices<D>>& poses);

/// solve(Method::kSam, {p0, p1}).
template <int D>
Result<Motion<D>> solve_sam(const Vertices<D>& p0, const Vertices<D>& p1);
/// solve(Method::kUamRest, {p0, p1}).
template <int D>
Result<Motion<D>> solve_uam_rest(const Vertices<D>& p0, const Vertices<D>& p1);
/// solve(Method::kUamMid, {p0, pm, p1}).
template <int D>
Result<Motion<D>> solve_uam_mid(const Vertices<D>& p0, const Vertices<D>& pm,
                                const Vertices<D>& p1);

/// One of the real UAMs through the poses (solve_all).
template <int D>
struct BranchMotionInfo {
  Motion<D> motion;
  /// At each eigenvalue lambda of the linear block of G1 (uam-rest) or c (uam-mid), one per
  /// slot (a conjugate pair twice): the value theta of arccosh lambda taken (sqrt K = theta, or
  /// 2 theta for uam-mid) and its index: n for a real lambda in [-1, 1] (theta = i phi_n,
  /// phi_n = pi (n + n mod 2) + (-1)^n acos lambda), k for a pair (principal + 2 pi i k). All 0:
  /// the principal branch. Empty at key times off 1/2.
  std::vector<std::complex<double>> eigenvalue, arccosh;
  std::vector<int> index;
  /// The integral of |A''(t)|_F^2 over [0, 1] in the first pose's frame: the order of the list.
  double measure = 0.0;
  /// The motion solve() returns (the principal one where it exists, else the least measure).
  bool is_default = false;
  /// 0 for an isolated motion; else the dimension of the family this motion represents (a
  /// derogatory G1 or c: docs/math.md, "Every real UAM"), described by `family`.
  int family_parameters = 0;
  std::string family;
};

template <int D>
struct AllMotions {
  std::vector<BranchMotionInfo<D>> motions;  // in increasing measure
  /// False where a branch could not be built or verified: the list may lack real UAMs.
  bool complete = true;
  std::string searched;  // the branches, the bound, and what was not enumerated
};

/// Every real UAM of uam-rest or uam-mid through `poses` whose arccosh values lie within
/// |Im theta| <= pi + bound (radians; default 4 pi, at most 16 pi), each checked against its
/// poses as solve() checks its motion (docs/math.md, "Every real UAM"). Fails as solve() does
/// for a degenerate pose or invalid input (sam, a bound out of range), and with
/// no-real-solution only where a proof says no real UAM exists (a simple eigenvalue of G1 or
/// c below -1). Cost: about 1 + (number of branches) principal solves.
template <int D>
Result<AllMotions<D>> solve_all(Method m, const std::vector<Vertices<D>>& poses,
                                double bound = 4.0 * 3.14159265358979323846);

/// Existence alone, without building the motion: the failure solve() reports for a degenerate
/// pose or an eigenvalue on the method's branch cut, or nothing. (Failures that only building
/// the motion finds, ill-conditioned and out of range, are not predicted.)
template <int D>
std::optional<Failure> classify(Method m, const std::vector<Vertices<D>>& poses);

extern template class Motion<2>;
extern template class Motion<3>;

}  // namespace uam
