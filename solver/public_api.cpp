// The public API (include/uam/uam.hpp) over the closed-form solver.
#include <memory>
#include <uam/uam.hpp>
#include <utility>

#include "solver/branches.hpp"
#include "solver/frames.hpp"
#include "solver/solve.hpp"

namespace uam {

template <int D>
Motion<D>::Motion(Method m, std::shared_ptr<const ClosedFormMotion<D>> evaluator)
    : method_(m), evaluator_(std::move(evaluator)) {}

template <int D>
Homogeneous<D> Motion<D>::frame(double t) const {
  return evaluator_->pose(t);
}
template <int D>
Vertices<D> Motion<D>::vertices(double t) const {
  return evaluator_->vertices(t);
}
template <int D>
Vertices<D> Motion<D>::vertex_velocities(double t) const {
  return evaluator_->vertex_velocities(t);
}
template <int D>
Vertices<D> Motion<D>::vertex_accelerations(double t) const {
  return evaluator_->vertex_accelerations(t);
}
template <int D>
Homogeneous<D> Motion<D>::relative(double t) const {
  return evaluator_->relative_pose(t);
}
template <int D>
Homogeneous<D> Motion<D>::relative_velocity(double t) const {
  return evaluator_->relative_state(t).velocity;
}
template <int D>
Homogeneous<D> Motion<D>::relative_acceleration(double t) const {
  return evaluator_->relative_state(t).acceleration;
}
template <int D>
MotionState<D> Motion<D>::relative_state(double t) const {
  return evaluator_->relative_state(t);
}
template <int D>
const Homogeneous<D>& Motion<D>::local_acceleration() const {
  return evaluator_->local_acceleration();
}
template <int D>
const Homogeneous<D>& Motion<D>::initial_velocity() const {
  return evaluator_->initial_velocity();
}
template <int D>
const Homogeneous<D>& Motion<D>::first_frame() const {
  return evaluator_->world_from_local0();
}

template <int D>
std::vector<Homogeneous<D>> Motion<D>::uniform_frames(int n, double t0, double t1) const {
  if (n < 2) return {};
  std::vector<Homogeneous<D>> frames(static_cast<std::size_t>(n));
  uam::uniform_frames<D>(*evaluator_, t0, t1, frames.size(), frames.data());
  return frames;
}
template <int D>
std::vector<Vertices<D>> Motion<D>::uniform_vertices(int n, double t0, double t1) const {
  std::vector<Vertices<D>> vertices_at;
  for (const Homogeneous<D>& f : uniform_frames(n, t0, t1))
    vertices_at.push_back(vertices_of<D>(f));
  return vertices_at;
}

template <int D>
Result<Motion<D>> solve(Method m, const std::vector<Vertices<D>>& poses) {
  Result<ClosedFormMotion<D>> r = solve_closed_form<D>(m, poses);
  if (!r) return r.failure();
  return Motion<D>(m, std::make_shared<const ClosedFormMotion<D>>(std::move(r.value())));
}
template <int D>
Result<Motion<D>> solve_sam(const Vertices<D>& p0, const Vertices<D>& p1) {
  return solve<D>(Method::kSam, {p0, p1});
}
template <int D>
Result<Motion<D>> solve_uam_rest(const Vertices<D>& p0, const Vertices<D>& p1) {
  return solve<D>(Method::kUamRest, {p0, p1});
}
template <int D>
Result<Motion<D>> solve_uam_mid(const Vertices<D>& p0, const Vertices<D>& pm,
                                const Vertices<D>& p1) {
  return solve<D>(Method::kUamMid, {p0, pm, p1});
}

template <int D>
Result<AllMotions<D>> solve_all(Method m, const std::vector<Vertices<D>>& poses, double bound) {
  Result<BranchSet<D>> r = solve_all_closed_form<D>(m, poses, bound);
  if (!r) return r.failure();
  AllMotions<D> out;
  out.complete = r->complete;
  out.searched = r->searched;
  for (BranchMotion<D>& b : r.value().motions)
    out.motions.push_back(BranchMotionInfo<D>{
        Motion<D>(m, std::make_shared<const ClosedFormMotion<D>>(std::move(b.motion))),
        std::move(b.eigenvalue), std::move(b.root), std::move(b.index), b.measure, b.is_default,
        b.family_parameters, std::move(b.family)});
  return out;
}

#define UAM_INSTANTIATE(D)                                                                      \
  template class Motion<D>;                                                                     \
  template Result<AllMotions<D>> solve_all<D>(Method, const std::vector<Vertices<D>>&, double); \
  template Result<Motion<D>> solve<D>(Method, const std::vector<Vertices<D>>&);                 \
  template Result<Motion<D>> solve_sam<D>(const Vertices<D>&, const Vertices<D>&);              \
  template Result<Motion<D>> solve_uam_rest<D>(const Vertices<D>&, const Vertices<D>&);         \
  template Result<Motion<D>> solve_uam_mid<D>(const Vertices<D>&, const Vertices<D>&,           \
                                              const Vertices<D>&);
UAM_INSTANTIATE(2)
UAM_INSTANTIATE(3)
#undef UAM_INSTANTIATE

}  // namespace uam
