// An animation as a binary glTF 2.0 file (.glb, tinygltf; docs/animate.md, "glTF"): the shape
// (a 3D triangle mesh, or 2D paths as lines in the plane z = 0) under two nested nodes whose
// translation, rotation and scale are sampled at every frame (animate/affine_trs.hpp), so that
// at each frame's time the mesh's world vertices are the motion's to float32 rounding (a pair
// for each motion, the motions in their colours); the poses as still lines beside it.
#pragma once

#include <string>
#include <vector>

#include "animate/animation.hpp"

namespace uam::animate {

/// Points of a 2D path's Bezier segment in the line strips of the .glb (end points included).
inline constexpr int kCurvePointsInGltf = 16;

/// Writes `motions` (of one shape, over the same frames) to `file` (.glb): nodes "motion" >
/// "shape" for one motion, "motion M" > "shape M" for each method M of several, all in one
/// glTF animation; false with the reason in *error.
bool write_gltf_animation(const std::vector<SampledAnimation>& motions, const std::string& file,
                          std::string* error);

}  // namespace uam::animate
