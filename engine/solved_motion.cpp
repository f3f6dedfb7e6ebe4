// uam::SolvedMotion (include/uam/engine.hpp) and its evaluators (engine/motion_model.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "analysis/measures.hpp"
#include "engine/motion_model.hpp"
#include "solver/frames.hpp"

namespace uam {
namespace detail {

Failure beyond_range_at(double t) {
  std::ostringstream msg;
  msg.precision(17);
  msg << "the pose at t = " << t << " is beyond the range of double precision";
  return Failure{Reason::kInvalidInput, msg.str()};
}

template <int D>
Failure FixedModel<D>::undefined_at(double t) const {
  if (!unit_) return beyond_range_at(t);
  // bisam's inner SAM is checked at sample times only (comparison/sam_splines.hpp): a time
  // between them where it does not exist gives no real pose.
  std::ostringstream msg;
  msg.precision(17);
  msg << problem().method << " has no real pose at t = " << t
      << " (an inner SAM of its construction does not exist there)";
  return Failure{Reason::kNoRealSolution, msg.str()};
}

template <int D>
std::optional<FrameState> FixedModel<D>::state(double t) const {
  const MotionState<D> s = world_state<D>(*motion_, t);
  return FrameState{s.pose, s.velocity, s.acceleration};
}

namespace {
// Frame i of frames[0 .. count) row by row at out[i (D+1)^2 ..].
template <int D>
void write_rows(const Hom<D>* frames, std::size_t count, double* out) {
  for (std::size_t i = 0; i < count; ++i)
    for (int r = 0; r <= D; ++r)
      for (int c = 0; c <= D; ++c) *out++ = frames[i](r, c);
}

// Frames are sampled this many at a time, into a buffer that stays in cache (512 kB in 3D)
// before it is copied into the caller's rows, each chunk from its own end times (a few direct
// evaluations per 4096 frames).
constexpr int kFrameChunk = 4096;
}  // namespace

void MotionModel::uniform_frames(int n, double t0, double t1, double* out) const {
  if (n < 2) return;
  const int size = dimension() + 1;
  for (int i = 0; i < n; ++i) {
    const Eigen::MatrixXd f = frame(uam::uniform_time(i, n, t0, t1));
    for (int r = 0; r < size; ++r)
      for (int c = 0; c < size; ++c) *out++ = f(r, c);
  }
}

template <int D>
void FixedModel<D>::uniform_frames(int n, double t0, double t1, double* out) const {
  const ClosedFormMotion<D>* closed = nullptr;
  double start = 0.0, span = 1.0;  // the closed form's clock: s = (t - start) / span
  if (const auto* named = dynamic_cast<const NamedClosedForm<D>*>(motion_.get())) {
    closed = &named->motion();
  } else if (const auto* timed = dynamic_cast<const KeyTimedClosedForm<D>*>(motion_.get())) {
    closed = &timed->motion();
    start = timed->knots().front();
    span = timed->span();
  }
  if (!closed || n < 2) return MotionModel::uniform_frames(n, t0, t1, out);  // n < 2: nothing
  std::vector<Hom<D>> chunk(static_cast<std::size_t>(std::min(n, kFrameChunk)));
  for (int first = 0; first < n; first += kFrameChunk) {
    const int last = std::min(n, first + kFrameChunk) - 1;
    const double s0 = (uam::uniform_time(first, n, t0, t1) - start) / span;
    const double s1 = (uam::uniform_time(last, n, t0, t1) - start) / span;
    const auto count = static_cast<std::size_t>(last - first + 1);
    uam::uniform_frames<D>(*closed, s0, s1, count, chunk.data());
    write_rows<D>(chunk.data(), count,
                  out + static_cast<std::ptrdiff_t>(first) * (D + 1) * (D + 1));
  }
}

template class FixedModel<2>;
template class FixedModel<3>;

MatfunModel::MatfunModel(Problem problem, reference::MatfunMotion motion)
    : MotionModel(std::move(problem)), motion_(std::move(motion)) {
  const Method method = *parse_method(this->problem().method);
  k = motion_.local_acceleration();
  v = method == Method::kSam      ? Eigen::MatrixXd(motion_.theta.real())
      : method == Method::kUamMid ? motion_.velocity
                                  : Eigen::MatrixXd::Zero(k->rows(), k->cols());
}

void MatfunModel::vertices(double t, double* out) const {
  const Eigen::MatrixXd at = motion_.vertices(t);
  Eigen::Map<Eigen::MatrixXd> target(out, at.rows(), at.cols());
  target = at;
}

Failure MatfunModel::undefined_at(double t) const { return beyond_range_at(t); }

}  // namespace detail

Eigen::MatrixXd frame_vertices(const Eigen::MatrixXd& frame) {
  const Eigen::Index d = frame.rows() - 1;
  Eigen::MatrixXd v(d, d + 1);
  v.col(0) = frame.topRightCorner(d, 1);
  for (Eigen::Index k = 1; k <= d; ++k) v.col(k) = v.col(0) + frame.block(0, k - 1, d, 1);
  return v;
}

SolvedMotion::SolvedMotion(std::shared_ptr<const detail::MotionModel> model)
    : model_(std::move(model)) {}

const std::string& SolvedMotion::method() const { return model_->problem().method; }
int SolvedMotion::dimension() const { return model_->dimension(); }
const Problem& SolvedMotion::problem() const { return model_->problem(); }
double SolvedMotion::t_min() const { return model_->unit_interval() ? 0.0 : -HUGE_VAL; }
double SolvedMotion::t_max() const { return model_->unit_interval() ? 1.0 : HUGE_VAL; }
std::vector<double> SolvedMotion::knots() const { return model_->knots(); }
Eigen::MatrixXd SolvedMotion::frame(double t) const { return model_->frame(t); }
Eigen::MatrixXd SolvedMotion::vertices(double t) const {
  const int d = dimension();
  Eigen::MatrixXd v(d, d + 1);
  model_->vertices(t, v.data());
  return v;
}
void SolvedMotion::vertices(double t, double* out) const { model_->vertices(t, out); }
void SolvedMotion::uniform_frames(int n, double t0, double t1, double* out) const {
  model_->uniform_frames(n, t0, t1, out);
}
Failure SolvedMotion::undefined_at(double t) const { return model_->undefined_at(t); }
bool SolvedMotion::has_analytic_derivatives() const { return model_->has_analytic_derivatives(); }
std::optional<FrameState> SolvedMotion::state(double t) const { return model_->state(t); }
const std::optional<Eigen::MatrixXd>& SolvedMotion::local_acceleration() const { return model_->k; }
const std::optional<Eigen::MatrixXd>& SolvedMotion::local_derivative() const { return model_->m; }
const std::optional<Eigen::MatrixXd>& SolvedMotion::initial_velocity() const { return model_->v; }

}  // namespace uam
