// An affine map of 3-space as two nested glTF nodes (docs/animate.md, "glTF"): glTF animates
// translation, rotation and scale only, and a node's scale acts along its own axes, so no one
// node holds a shear. The singular value decomposition L = U S V^T does it in two: the outer
// node has translation b, rotation U and scale S, the inner one rotation V^T, and their
// product is x -> U S V^T x + b, the map itself.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace uam::animate {

struct NestedTrs {
  Eigen::Vector3d translation;
  Eigen::Quaterniond outer_rotation;  // U, a rotation (det +1)
  Eigen::Vector3d scale;              // S, negative in one entry where det L < 0
  Eigen::Quaterniond inner_rotation;  // V^T
};

/// The map of `nested`, 4 x 4 (homogeneous).
Eigen::Matrix4d nested_matrix(const NestedTrs& nested);

/// Each map (4 x 4 homogeneous, last row 0 0 0 1) as nested nodes, chosen along the sequence so
/// that a viewer that interpolates between them (slerp on rotations, lerp on scales) moves
/// smoothly: among the 384 equivalent signed orders of the singular vectors, the one nearest to
/// the previous map's (the identity for the first), and quaternions on the previous one's side.
std::vector<NestedTrs> nested_trs_sequence(const std::vector<Eigen::Matrix4d>& maps);

}  // namespace uam::animate
