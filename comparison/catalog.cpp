#include "comparison/catalog.hpp"

#include <cmath>
#include <sstream>

#include "comparison/matrix_interpolation.hpp"
#include "comparison/polyuam.hpp"
#include "comparison/sam_splines.hpp"
#include "solver/order_n.hpp"
#include "solver/solve.hpp"
#include "solver/thresholds.hpp"

namespace uam {

const std::vector<MotionKind>& motion_kinds() {
  static const std::vector<MotionKind> kinds = {
      {"sam", 2, 2, true, "steady affine motion G1^t"},
      {"uam-rest", 2, 2, true, "UAM from rest, cosh(t arccosh G1) (thesis case 1)"},
      {"uam-mid", 3, 3, true, "UAM through a pose at t = 1/2 (thesis case 2)"},
      {"lerp", 2, 2, false, "linear interpolation of the frames"},
      {"polar", 2, 2, false, "polar decomposition: rotation by angle, stretch linearly"},
      {"alexa", 2, 2, false, "exp((1 - t) log F0 + t log F1)"},
      {"bisam", 3, 3, false, "two quadratic SAM Bezier spans (thesis sec. 3.6)"},
      {"polysam", 2, -1, false, "piecewise SAM through consecutive poses"},
      {"polysam-four-point", 2, -1, false, "polysam through SAM four-point subdivision"},
      {"polyuam", 4, -1, false, "blended UAMs over consecutive triples (thesis ch. 6)"},
      {"uam-spline", 2, -1, false, "C1 UAM pieces through every pose, least acceleration jumps"},
      {"jerk-rest", 2, 2, false, "constant local jerk from rest, F_3(t^3 M) (order-n-rest, n = 3)"},
      {"order-3", 4, 4, false, "constant local jerk through four poses at t = 0, 1/3, 2/3, 1"},
  };
  return kinds;
}

const MotionKind* find_motion_kind(const std::string& name) {
  for (const auto& k : motion_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

namespace {

// A comparison motion is returned only once it meets its own poses, at equal time steps over
// [0, 1], within thresholds::kMaxPoseResidual of their scale: the bar below which no motion of
// the project misses its poses (solve() holds the closed forms to a tighter, conditioned one).
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> checked(
    Result<std::shared_ptr<const AnyMotion<D>>> motion, const std::vector<Vertices<D>>& poses) {
  if (!motion) return motion;
  const double scale = configuration_scale<D>(poses);
  const int n = static_cast<int>(poses.size());
  double worst = 0.0;
  int at = 0;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    const double e = (vertices_of<D>((*motion)->pose(t)) - poses[i]).cwiseAbs().maxCoeff() / scale;
    if (!(e <= worst)) worst = std::isnan(e) ? HUGE_VAL : e, at = i;
  }
  if (worst <= thresholds::kMaxPoseResidual) return motion;
  std::ostringstream msg;
  msg.precision(3);
  msg << (*motion)->name() << " misses pose " << at << " by " << worst
      << " of the poses' scale (bar " << thresholds::kMaxPoseResidual
      << "): its construction lost the poses' digits";
  return Failure{Reason::kIllConditioned, msg.str()};
}

}  // namespace

Result<const MotionKind*> kind_named(const std::string& name) {
  if (const MotionKind* kind = find_motion_kind(name)) return kind;
  std::string known;
  for (const auto& k : motion_kinds()) known += (known.empty() ? "" : ", ") + k.name;
  return Failure{Reason::kInvalidInput,
                 "unknown method \"" + name + "\" (expected one of " + known + ")"};
}

std::optional<Failure> wrong_pose_count(const MotionKind& kind, std::size_t count) {
  const auto n = static_cast<long long>(count);
  if (n >= kind.min_poses && (kind.max_poses < 0 || n <= kind.max_poses)) return std::nullopt;
  return Failure{Reason::kInvalidInput, "method " + kind.name + " takes " +
                                            (kind.max_poses == kind.min_poses
                                                 ? std::to_string(kind.min_poses)
                                                 : "at least " + std::to_string(kind.min_poses)) +
                                            " poses, got " + std::to_string(n)};
}

template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_motion(const std::string& name,
                                                        const std::vector<Vertices<D>>& poses) {
  using Ptr = std::shared_ptr<const AnyMotion<D>>;
  const Result<const MotionKind*> named = kind_named(name);
  if (!named) return named.failure();
  const MotionKind* kind = *named;
  if (auto fail = wrong_pose_count(*kind, poses.size())) return *fail;
  if (kind->closed_form) {
    const Method m = *parse_method(name);  // a closed-form kind is a method name
    auto motion = solve_closed_form<D>(m, poses);
    if (!motion) return motion.failure();
    return Ptr(std::make_shared<NamedClosedForm<D>>(name, std::move(motion.value())));
  }
  if (name == "lerp") return checked<D>(make_lerp<D>(poses[0], poses[1]), poses);
  if (name == "polar") return checked<D>(make_polar<D>(poses[0], poses[1]), poses);
  if (name == "alexa") return checked<D>(make_alexa<D>(poses[0], poses[1]), poses);
  if (name == "bisam") return checked<D>(make_bisam<D>(poses[0], poses[1], poses[2]), poses);
  if (name == "polysam") return checked<D>(make_polysam<D>(poses), poses);
  if (name == "polysam-four-point") return checked<D>(make_polysam_four_point<D>(poses), poses);
  if (name == "uam-spline") {  // checked at its poses by its solver, at these same times
    auto spline = solve_uam_spline<D>(poses);
    if (!spline) return spline.failure();
    return Ptr(std::make_shared<NamedUamSpline<D>>(std::move(*spline)));
  }
  if (name == "jerk-rest") {  // checked at its poses by its solver
    auto motion = solve_order_n_rest<D>(3, poses[0], poses[1]);
    if (!motion) return motion.failure();
    return Ptr(std::make_shared<NamedOrderN<D>>(name, std::move(*motion)));
  }
  if (name == "order-3") {  // checked at its poses (t = 0, 1/3, 2/3, 1) by its solver
    auto motion = solve_order_3_through_four<D>(poses);
    if (!motion) return motion.failure();
    return Ptr(std::make_shared<NamedOrderN<D>>(name, std::move(*motion)));
  }
  return checked<D>(make_polyuam<D>(poses), poses);
}

template Result<std::shared_ptr<const AnyMotion<2>>> make_motion<2>(
    const std::string&, const std::vector<Vertices<2>>&);
template Result<std::shared_ptr<const AnyMotion<3>>> make_motion<3>(
    const std::string&, const std::vector<Vertices<3>>&);

}  // namespace uam
