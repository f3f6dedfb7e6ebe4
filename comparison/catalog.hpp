// Every motion of the project by name, behind the one interface (comparison/any_motion.hpp):
// the closed forms (sam, uam-rest, uam-mid) and the comparison motions.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <uam/uam.hpp>
#include <vector>

#include "comparison/any_motion.hpp"

namespace uam {

struct MotionKind {
  std::string name;
  int min_poses, max_poses;  // poses it interpolates (max_poses -1: any number)
  bool closed_form;          // one of the thesis's motions
  const char* summary;
};

/// sam, uam-rest, uam-mid, lerp, polar, alexa, bisam, polysam, polysam-four-point, polyuam,
/// uam-spline, jerk-rest (order-n-rest, which takes its order, is the engine's:
/// include/uam/engine.hpp).
const std::vector<MotionKind>& motion_kinds();
/// The kind of that name, or nullptr.
const MotionKind* find_motion_kind(const std::string& name);
/// The kind of that name, or invalid-input naming the methods there are.
Result<const MotionKind*> kind_named(const std::string& name);
/// invalid-input ("method uam-mid takes 3 poses, got 2") unless the kind takes `count` poses.
std::optional<Failure> wrong_pose_count(const MotionKind& kind, std::size_t count);

/// The motion `name` through `poses` (at equal time steps over [0, 1]; uam-mid and bisam through
/// their middle pose at t = 1/2), or why it does not exist. Bad names and pose counts fail
/// with invalid-input.
template <int D>
Result<std::shared_ptr<const AnyMotion<D>>> make_motion(const std::string& name,
                                                        const std::vector<Vertices<D>>& poses);

}  // namespace uam
