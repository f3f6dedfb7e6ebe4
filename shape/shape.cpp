#include <Eigen/LU>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <uam/shape.hpp>

namespace uam::shape {

int PathCommand::point_count() const {
  switch (kind) {
    case Kind::kMove:
    case Kind::kLine:
      return 1;
    case Kind::kQuadratic:
      return 2;
    case Kind::kCubic:
      return 3;
    case Kind::kClose:
      return 0;
  }
  return 0;
}

namespace {

std::string lower_extension(const std::string& file) {
  std::string extension = std::filesystem::path(file).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace

Result<Shape> read_shape(const std::string& file) {
  const auto fail = [&](const std::string& what) -> Failure {
    return {Reason::kInvalidInput, file + ": " + what};
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return fail("no such file");
  if (std::filesystem::file_size(file, ec) == 0) return fail("the file is empty");
  const std::string extension = lower_extension(file);
  if (extension == ".obj") return read_obj(file);
  if (extension == ".ply") return read_ply(file);
  if (extension == ".svg") {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) return fail("cannot be read");
    return read_svg(text.str(), file);
  }
  return fail("unknown shape format '" + extension + "' (.svg for 2D, .obj or .ply for 3D)");
}

Result<Shape> read_shape_text(const std::string& bytes, const std::string& name) {
  const std::string extension = lower_extension(name);
  if (bytes.empty()) return Failure{Reason::kInvalidInput, name + ": the file is empty"};
  if (extension == ".svg") return read_svg(bytes, name);
  if (extension == ".obj") return read_obj_text(bytes, name);
  if (extension == ".ply") return read_ply_text(bytes, name);
  return Failure{Reason::kInvalidInput, name + ": unknown shape format '" + extension +
                                            "' (.svg for 2D, .obj or .ply for 3D)"};
}

Eigen::MatrixXd shape_points(const Shape& shape) {
  if (shape.dimension == 3) {
    Eigen::MatrixXd p(3, static_cast<Eigen::Index>(shape.mesh.vertices.size()));
    for (std::size_t i = 0; i < shape.mesh.vertices.size(); ++i)
      p.col(static_cast<Eigen::Index>(i)) = shape.mesh.vertices[i];
    return p;
  }
  Eigen::Index n = 0;
  for (const Path& path : shape.paths)
    for (const PathCommand& c : path) n += c.point_count();
  Eigen::MatrixXd p(2, n);
  Eigen::Index i = 0;
  for (const Path& path : shape.paths)
    for (const PathCommand& c : path)
      for (int k = 0; k < c.point_count(); ++k) p.col(i++) = c.points[k];
  return p;
}

Shape with_points(const Shape& shape, const Eigen::MatrixXd& points) {
  Shape out = shape;
  if (shape.dimension == 3) {
    for (std::size_t i = 0; i < out.mesh.vertices.size(); ++i)
      out.mesh.vertices[i] = points.col(static_cast<Eigen::Index>(i));
    return out;
  }
  Eigen::Index i = 0;
  for (Path& path : out.paths)
    for (PathCommand& c : path)
      for (int k = 0; k < c.point_count(); ++k) c.points[k] = points.col(i++);
  return out;
}

Eigen::MatrixXd carrier(const SolvedMotion& motion, double t) {
  // F(t0) from the first pose itself (docs/math.md, "Frames and relative motions"): its translation
  // is the first vertex, its linear columns the edges from it.
  const Eigen::MatrixXd& p0 = motion.problem().poses.front();
  const Eigen::Index d = p0.rows();
  Eigen::MatrixXd f0 = Eigen::MatrixXd::Identity(d + 1, d + 1);
  for (Eigen::Index c = 0; c < d; ++c) f0.block(0, c, d, 1) = p0.col(c + 1) - p0.col(0);
  f0.block(0, d, d, 1) = p0.col(0);
  return motion.frame(t) * f0.inverse();
}

Shape carried(const Shape& shape, const Eigen::MatrixXd& carrier) {
  const Eigen::Index d = shape.dimension;
  const Eigen::MatrixXd p = shape_points(shape);
  Eigen::MatrixXd moved = carrier.topLeftCorner(d, d) * p;
  moved.colwise() += Eigen::VectorXd(carrier.topRightCorner(d, 1));
  return with_points(shape, moved);
}

Shape fitted_to_pose(const Shape& shape, const Eigen::MatrixXd& pose_vertices) {
  const Eigen::MatrixXd p = shape_points(shape);
  if (p.cols() == 0) return shape;
  const Eigen::VectorXd lo = p.rowwise().minCoeff(), hi = p.rowwise().maxCoeff();
  const Eigen::VectorXd pose_lo = pose_vertices.rowwise().minCoeff();
  const Eigen::VectorXd pose_hi = pose_vertices.rowwise().maxCoeff();
  double scale = std::numeric_limits<double>::infinity();
  for (Eigen::Index k = 0; k < p.rows(); ++k)
    if (hi(k) > lo(k)) scale = std::min(scale, (pose_hi(k) - pose_lo(k)) / (hi(k) - lo(k)));
  if (!std::isfinite(scale)) scale = 1.0;  // a single point: moved, not scaled
  const Eigen::VectorXd centre = (lo + hi) / 2, pose_centre = (pose_lo + pose_hi) / 2;
  Eigen::MatrixXd moved = scale * (p.colwise() - centre);
  moved.colwise() += pose_centre;
  return with_points(shape, moved);
}

}  // namespace uam::shape
