// uam's one engine: every motion of the project through one description of what to solve.
//
// A Problem names a method and gives its poses (D x (D+1) vertex matrices, a column per point),
// with the options that method takes: key times, the solver, and (for solve_all) the branch
// bound. solve() turns it into a SolvedMotion, which every caller (`uam eval`, `uam view`, the
// Python module, a user's program) reads the same way: frames, vertices and their two
// derivatives at t, the interval where it is defined, K and V where the motion has them. Where
// no motion is returned, the Failure says why, as `uam eval` words it (docs/eval.md).
//
//   closed forms   sam, uam-rest, uam-mid (include/uam/uam.hpp; docs/math.md, "SAM", "UAM"),
//                  uam-mid also at key times (t0, t1, t2) of the caller's choosing
//                  (docs/math.md, "Key times"); in 2D and 3D, or with Solver::kMatfun in any
//                  dimension 1 .. kMaxMatfunDimension through Eigen's general matrix functions
//                  (an independent path, docs/references.md);
//   order-n-rest   constant n-th local derivative from rest, A(t) = F_n(t^n M), n = 1 .. 6
//                  (jerk-rest: n = 3; docs/math.md, "Order-n motions from rest");
//   order-3        constant local jerk through four poses at t = 0, 1/3, 2/3, 1 or at key times
//                  (Newton on M, docs/math.md, "Through n + 1 poses");
//   uam-spline     C1 UAM pieces through any number of poses at their key times
//                  (docs/math.md, "UAM splines");
//   comparison     lerp, polar, alexa, bisam, polysam, polysam-four-point, polyuam
//                  (docs/comparison.md), defined on t in [0, 1].
// solve_all() lists every real UAM of uam-rest or uam-mid (docs/math.md, "Every real UAM").
//
// The fixed-size API of <uam/uam.hpp> (Motion<D>, solve<D>) stays the fastest way to the three
// closed forms in 2D and 3D; it gives the same numbers as this one.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <uam/uam.hpp>
#include <uam/version.hpp>
#include <utility>
#include <vector>

namespace uam {

/// The solver of a closed-form method.
enum class Solver {
  kClosedForm,  // the closed forms of this project (2D and 3D)
  kMatfun,      // Eigen's Schur-Parlett matrix functions on the homogeneous matrices, any D
};
/// "closed-form", "matfun".
const char* solver_name(Solver s);
/// The solver of a name solver_name() returns, or nothing.
std::optional<Solver> parse_solver(std::string_view name);

/// Largest dimension Solver::kMatfun takes.
inline constexpr int kMaxMatfunDimension = 16;
/// The default branch bound of solve_all (radians beyond |Im arccosh| <= pi), and its largest.
inline constexpr double kDefaultBranchBound = 4.0 * 3.14159265358979323846;
inline constexpr double kLargestBranchBound = 16.0 * 3.14159265358979323846;

/// One method of the catalog.
struct MethodInfo {
  std::string name;          // as `uam eval` spells it
  int min_poses, max_poses;  // the poses it interpolates (max_poses -1: any number)
  bool closed_form;          // sam, uam-rest, uam-mid
  bool takes_key_times;      // uam-mid, uam-spline and order-3
  bool takes_branches;       // uam-rest, uam-mid, order-3, order-n-rest, jerk-rest (solve_all)
  bool takes_order;          // order-n-rest (and jerk-rest, whose order is 3)
  bool unit_interval;        // defined on t in [0, 1] only (the comparison motions)
  std::string summary;
};

/// The orders order-n-rest takes.
inline constexpr int kMinMotionOrder = 1;
inline constexpr int kMaxMotionOrder = 6;

/// Every method, closed forms first.
const std::vector<MethodInfo>& methods();
/// The method of that name, or nullptr.
const MethodInfo* find_method(std::string_view name);

/// What to solve.
struct Problem {
  Problem() = default;
  Problem(std::string method_name, std::vector<Eigen::MatrixXd> vertex_poses,
          std::vector<double> times = {}, Solver by = Solver::kClosedForm)
      : method(std::move(method_name)),
        poses(std::move(vertex_poses)),
        key_times(std::move(times)),
        solver(by) {}

  std::string method;
  /// The poses, each D x (D+1): D = 2 or 3, or 1 .. kMaxMatfunDimension with kMatfun.
  std::vector<Eigen::MatrixXd> poses;
  /// One increasing time per pose (uam-mid, uam-spline, order-3), or empty: the method's own times
  /// (0, (1/2,) 1; uniform over [0, 1] for the spline). The motion is then read in these times.
  std::vector<double> key_times;
  Solver solver = Solver::kClosedForm;
  /// solve_all only: arccosh values within |Im theta| <= pi + bound; not with key times.
  double bound = kDefaultBranchBound;
  /// order-n-rest: the order n, kMinMotionOrder .. kMaxMotionOrder; jerk-rest: 3 or 0; the
  /// other methods: 0 (not given).
  int order = 0;
};

/// Invalid input in `problem`, in the words of `uam eval`: an unknown method, a pose count the
/// method does not take, poses of mixed or unsupported dimension or with non-finite numbers,
/// key times the method does not take or that do not increase (or round onto each other in the
/// motion's own time), a solver the method does not take. Nothing where it is valid.
std::optional<Failure> check_problem(const Problem& problem);
/// check_problem, and what solve_all adds: a method with branches, the closed-form solver, and a
/// bound in [0, kLargestBranchBound] (the default only, with key times).
std::optional<Failure> check_branch_problem(const Problem& problem);

/// check_problem's checks one at a time, for readers that word their own input errors (as
/// `uam eval` does), in check_problem's order: the method and its solver, its pose count, the
/// key times (one per pose, increasing, apart in the motion's own time); and for solve_all,
/// the branch options. check_key_times checks a list that is given, even an empty one.
std::optional<Failure> check_method(std::string_view method, Solver solver);
std::optional<Failure> check_pose_count(const MethodInfo& method, std::size_t count);
std::optional<Failure> check_key_times(const MethodInfo& method, Solver solver,
                                       std::span<const double> key_times, std::size_t poses);
std::optional<Failure> check_branch_options(const MethodInfo& method, Solver solver, bool key_times,
                                            double bound);
/// The order of an order-n motion: given for order-n-rest, in [1, 6]; 3 or none for jerk-rest;
/// none (0) for the other methods.
std::optional<Failure> check_order(const MethodInfo& method, int order);
/// The order n of the motion `problem` asks for: order-n-rest's, 3 for jerk-rest, else 0.
int motion_order(const Problem& problem);

/// A world frame and its first two time derivatives, (D+1) x (D+1) each.
struct FrameState {
  Eigen::MatrixXd frame, velocity, acceleration;
};

/// The vertices of a frame F, D x (D+1): F's translation, and each of F's linear columns added
/// to it. Of F' or F'' (last row zero) it gives the vertices' velocities or accelerations.
Eigen::MatrixXd frame_vertices(const Eigen::MatrixXd& frame);

namespace detail {
class MotionModel;  // the evaluator behind SolvedMotion (engine/motion_model.hpp)
}

/// A solved motion of any method. Copies share one immutable evaluator: cheap to copy, safe to
/// read from several threads. Times are the problem's (its key times where it gave them).
class SolvedMotion {
 public:
  explicit SolvedMotion(std::shared_ptr<const detail::MotionModel> model);

  const std::string& method() const;
  int dimension() const;
  /// The problem it solves (its poses and key times).
  const Problem& problem() const;
  /// Where it is defined: [0, 1] for the comparison motions, every real t for the others.
  double t_min() const;
  double t_max() const;
  /// The times between which it is smooth (C-infinity); its derivatives may jump at the inner
  /// ones. The method's key times, or {0, 1} for a single piece.
  std::vector<double> knots() const;

  /// The world frame F(t), (D+1) x (D+1); F(key time i) is the frame of pose i.
  Eigen::MatrixXd frame(double t) const;
  /// The vertices at t, D x (D+1).
  Eigen::MatrixXd vertices(double t) const;
  /// The same into out[0 .. D (D+1)), column by column (a point's D coordinates together).
  void vertices(double t, double* out) const;
  /// frame(t_i) at n >= 2 uniform times t_i = t0 + i (t1 - t0) / (n - 1), frame i row by row at
  /// out[i (D+1)^2 ..] (NumPy's (n, D+1, D+1) in C order); nothing for n < 2. For sam, uam-rest and
  /// uam-mid in 2D and 3D by the recurrences of Motion::uniform_frames (within 1e-12 of the poses'
  /// scale of frame(t_i); the first and last exact), for the others frame(t_i) each.
  void uniform_frames(int n, double t0, double t1, double* out) const;
  /// Why vertices(t) is not finite, where it is not: no-real-solution where the construction has
  /// no real pose at t (an inner SAM of bisam), invalid-input where it is beyond double range.
  Failure undefined_at(double t) const;

  /// True where F' and F'' are in closed form (every method in 2D and 3D but lerp, polar, alexa,
  /// bisam, polysam, polysam-four-point and polyuam, which are differenced); false for kMatfun.
  bool has_analytic_derivatives() const;
  /// F, F', F'' at t: analytic where has_analytic_derivatives(), else central differences with
  /// Richardson extrapolation on the smooth piece that holds t (2D and 3D); nothing for kMatfun.
  std::optional<FrameState> state(double t) const;

  /// K = F^-1 F'' (constant; L^2 for a SAM) in the problem's time, for sam, uam-rest and uam-mid
  /// with either solver, and order-n-rest at orders 1 and 2; nothing for the others.
  const std::optional<Eigen::MatrixXd>& local_acceleration() const;
  /// V = A'(0) relative to the first pose, in the same cases (L for a SAM, 0 from rest), and
  /// for order-3.
  const std::optional<Eigen::MatrixXd>& initial_velocity() const;

  /// M = A^-1 A^(n), constant, relative to the first pose, for the order-n motions (order-n-rest,
  /// jerk-rest, order-3; the K of uam-rest at n = 2, the L of sam at n = 1); nothing for the
  /// others.
  const std::optional<Eigen::MatrixXd>& local_derivative() const;

  /// The evaluator (for the project's own measures).
  const detail::MotionModel& model() const { return *model_; }

 private:
  std::shared_ptr<const detail::MotionModel> model_;
};

/// The motion `problem` asks for, checked against its own poses as every motion of the project
/// is (docs/reliability.md), or the Failure: check_problem's invalid input, degenerate-pose,
/// no-real-solution (which eigenvalue, on which cut), not-found (key times: what was searched),
/// ill-conditioned (the residual). Cost: that of the method (docs/performance.md).
Result<SolvedMotion> solve(const Problem& problem);

/// One real UAM of a solve_all() list (see BranchMotionInfo in <uam/uam.hpp>).
struct SolvedBranch {
  SolvedMotion motion;
  std::vector<std::complex<double>> eigenvalue, arccosh;  // empty at key times off 1/2
  std::vector<int> index;
  double measure = 0.0;  // integral of |A''|_F^2 over the key-time interval, normalised time
  bool is_default = false;
  int family_parameters = 0;
  std::string family;
};

struct SolvedBranches {
  std::vector<SolvedBranch> motions;  // in increasing measure
  bool complete = true;               // false: the list may lack real UAMs (`searched` says what)
  std::string searched;
};

/// Every real UAM of uam-rest or uam-mid through the poses (at their key times where given),
/// as solve_all in <uam/uam.hpp> and solve_all_uam_at_tau list them (docs/math.md, "Every real
/// UAM", "Key times: the spectrum"). Fails as solve() does, and on check_branch_problem.
Result<SolvedBranches> solve_all(const Problem& problem);

/// Many problems that differ in their poses only: `count` of them, problem i's poses at
/// points[i * pose_count * (dimension + 1) * dimension ...], pose by pose, point by point, a
/// point's coordinates together (NumPy's (count, pose_count, D+1, D) in C order).
struct PoseBatch {
  std::string method;
  Solver solver = Solver::kClosedForm;
  std::vector<double> key_times;
  int dimension = 2;
  int pose_count = 2;
  const double* points = nullptr;
  std::int64_t count = 0;
  int order = 0;  // Problem::order
};

/// Each problem of the batch solved on `threads` workers (0: one per core); a problem with a
/// non-finite number fails with invalid-input.
std::vector<Result<SolvedMotion>> solve_each(const PoseBatch& batch, int threads = 0);

/// The outcome of one problem of sample_vertices_each: 0 for a motion, else 1 + its Reason.
using BatchStatus = std::int8_t;
inline constexpr BatchStatus kBatchExists = 0;
/// The status of a failure.
inline BatchStatus batch_status(Reason r) {
  return static_cast<BatchStatus>(1 + static_cast<int>(r));
}

/// Each problem solved and its vertices written at `times`, without keeping the motion:
/// out[(i * times.size() + j) * D (D+1) ...] as vertices(t, out) writes them, NaN where problem
/// i fails or a time is outside where its motion is defined (then its status says why).
/// The closed forms in 2D and 3D take the fixed-size path of <uam/uam.hpp>.
std::vector<BatchStatus> sample_vertices_each(const PoseBatch& batch, std::span<const double> times,
                                              double* out, int threads = 0);

}  // namespace uam
