// Shapes carried by motions (docs/animate.md; the library uam::shape, built from shape/): a
// shape given in world coordinates at the first pose goes with the motion, a point x to F(t)
// F(t0)^-1 x, where F is the motion's world frame and t0 its first key time. The map is affine at
// each t, so a Bezier curve is carried exactly by carrying its control points, and a triangle mesh
// by carrying its vertices.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <uam/engine.hpp>
#include <vector>

namespace uam::shape {

/// One command of a planar path, in absolute world coordinates.
struct PathCommand {
  enum class Kind : std::uint8_t { kMove, kLine, kQuadratic, kCubic, kClose };
  explicit PathCommand(Kind k = Kind::kMove, const Eigen::Vector2d& a = Eigen::Vector2d::Zero(),
                       const Eigen::Vector2d& b = Eigen::Vector2d::Zero(),
                       const Eigen::Vector2d& c = Eigen::Vector2d::Zero())
      : kind(k), points{a, b, c} {}

  Kind kind;
  /// kMove, kLine: the end point; kQuadratic: control, end; kCubic: control, control, end.
  std::array<Eigen::Vector2d, 3> points;
  int point_count() const;
};
/// One path: subpaths, each begun by a kMove.
using Path = std::vector<PathCommand>;

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// A 2D shape (paths: SVG paths, polygons, polylines...) or a 3D one (a triangle mesh).
struct Shape {
  int dimension = 2;
  std::vector<Path> paths;  // dimension 2
  TriangleMesh mesh;        // dimension 3
};

/// Largest shape read: points of all paths of a 2D shape, vertices or triangles of a mesh. Ten
/// times the 10^4-triangle meshes animation work moves, and a mesh of this size is a 12 MB
/// float buffer in a .glb; a larger one (a million-vertex scan) is refused rather than written
/// into files no viewer opens smoothly.
inline constexpr std::size_t kMaxShapeElements = 500'000;

/// The shape in `file`, by its extension: .svg (2D, the subset of docs/animate.md), .obj (3D,
/// tinyobjloader), .ply (3D, assimp). invalid-input names the file and the line or element: a
/// missing, empty or malformed file, a number that is not finite, an element past
/// kMaxShapeElements.
Result<Shape> read_shape(const std::string& file);
/// The shape in `bytes`, a file's contents, by the extension of `name` (the file named in errors),
/// as read_shape reads the file.
Result<Shape> read_shape_text(const std::string& bytes, const std::string& name);
/// An SVG document's paths; `name` is the file named in errors.
Result<Shape> read_svg(std::string_view text, const std::string& name);
Result<Shape> read_obj(const std::string& file);
/// An OBJ text's mesh; `name` is the file named in errors.
Result<Shape> read_obj_text(const std::string& text, const std::string& name);
/// A PLY mesh (ASCII or binary; assimp). Coordinates stored as double are refused: the reader
/// keeps float32.
Result<Shape> read_ply(const std::string& file);
Result<Shape> read_ply_text(const std::string& text, const std::string& name);

/// The points of the shape, column by column (2 or 3 rows): path points in order, or vertices.
Eigen::MatrixXd shape_points(const Shape& shape);
/// The shape with its points replaced by `points` (as shape_points orders them).
Shape with_points(const Shape& shape, const Eigen::MatrixXd& points);

/// The affine map carrying the first pose's points to time t: F(t) F(t0)^-1, (D+1) x (D+1).
Eigen::MatrixXd carrier(const SolvedMotion& motion, double t);
/// The shape at t: every point (Bezier control points too) mapped by `carrier`.
Shape carried(const Shape& shape, const Eigen::MatrixXd& carrier);

/// The shape scaled uniformly and moved so that its bounding box is centred on the pose's and
/// fits inside it (a shape drawn anywhere, placed on the first pose).
Shape fitted_to_pose(const Shape& shape, const Eigen::MatrixXd& pose_vertices);

}  // namespace uam::shape
