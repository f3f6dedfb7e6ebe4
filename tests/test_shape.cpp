// Shapes and their animation (shape/, animate/): the SVG subset read to the coordinates its
// grammar gives (worked by hand below), OBJ meshes read with nothing lost or made up, the
// carrier meeting every pose at its key time (no oracle: the poses are the answer), and the
// nested TRS nodes of the .glb reproducing each map and moving smoothly between frames.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <filesystem>
#include <fstream>
#include <random>
#include <uam/animate.hpp>
#include <uam/engine.hpp>
#include <uam/shape.hpp>

#include "animate/affine_trs.hpp"
#include "testing/sampling.hpp"
#include "testing/seed.hpp"

namespace uam {
namespace {

using shape::PathCommand;
using Kind = PathCommand::Kind;

shape::Shape svg(const std::string& body) {
  const auto s =
      shape::read_svg("<svg xmlns='http://www.w3.org/2000/svg'>" + body + "</svg>", "test.svg");
  EXPECT_TRUE(s) << (s ? "" : s.failure().message);
  return s ? *s : shape::Shape{};
}

std::string svg_error(const std::string& text) {
  const auto s = shape::read_svg(text, "bad.svg");
  EXPECT_FALSE(s);
  return s ? "" : s.failure().message;
}

// The points of the first path, in the world (y up: SVG's y negated).
std::vector<Eigen::Vector2d> points_of(const shape::Shape& s) {
  std::vector<Eigen::Vector2d> out;
  for (const PathCommand& c : s.paths.at(0))
    for (int k = 0; k < c.point_count(); ++k) out.push_back(c.points[k]);
  return out;
}

void expect_points(const shape::Shape& s, const std::vector<Eigen::Vector2d>& svg_points) {
  const auto got = points_of(s);
  ASSERT_EQ(got.size(), svg_points.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x(), svg_points[i].x(), 1e-12) << "point " << i;
    EXPECT_NEAR(got[i].y(), -svg_points[i].y(), 1e-12) << "point " << i;
  }
}

TEST(SvgShape, RelativeAndAbsoluteCommandsGiveTheSamePoints) {
  // The same outline twice: absolute, then relative with implicit repeats and H, V.
  const auto absolute =
      svg("<path d='M 10 20 L 30 20 L 30 40 C 30 50 20 60 10 60 Q 0 60 0 40 Z'/>");
  const auto relative = svg("<path d='m10,20 20,0 v20 c0 10-10 20-20 20 q-10 0-10-20z'/>");
  const std::vector<Eigen::Vector2d> expected = {{10, 20}, {30, 20}, {30, 40}, {30, 50},
                                                 {20, 60}, {10, 60}, {0, 60},  {0, 40}};
  expect_points(absolute, expected);
  expect_points(relative, expected);
  ASSERT_EQ(relative.paths[0].size(), 6u);
  EXPECT_EQ(relative.paths[0][3].kind, Kind::kCubic);
  EXPECT_EQ(relative.paths[0][4].kind, Kind::kQuadratic);
  EXPECT_EQ(relative.paths[0][5].kind, Kind::kClose);
}

TEST(SvgShape, SmoothCurvesReflectThePreviousControlPoint) {
  // S after C reflects (20, 0) about (30, 10): (40, 20). T after Q reflects (55, 30) about
  // (60, 10): (65, -10). S after a line takes the current point.
  const auto s = svg("<path d='M0 10 C10 0 20 0 30 10 S50 20 60 10 Q 55 30 60 10 T 80 10'/>");
  expect_points(s, {{0, 10},
                    {10, 0},
                    {20, 0},
                    {30, 10},
                    {40, 20},
                    {50, 20},
                    {60, 10},
                    {55, 30},
                    {60, 10},
                    {65, -10},
                    {80, 10}});
  const auto after_line = svg("<path d='M0 0 L 10 0 S 20 10 30 0'/>");
  expect_points(after_line, {{0, 0}, {10, 0}, {10, 0}, {20, 10}, {30, 0}});
}

TEST(SvgShape, TransformListsComposeLeftToRightOnNestedGroups) {
  // translate(10 0) rotate(90) maps (1, 0) to (10, 1); the group's scale(2) applies outside:
  // (20, 2). rotate(90, 5, 5) maps (5, 0) to (10, 5); skewX(45) maps (0, 1) to (1, 1);
  // matrix(1 2 3 4 5 6) maps (1, 1) to (9, 12).
  expect_points(svg("<g transform='scale(2)'><polyline transform='translate(10 0) rotate(90)' "
                    "points='1,0 0,0'/></g>"),
                {{20, 2}, {20, 0}});
  expect_points(svg("<polyline transform='rotate(90, 5, 5)' points='5,0 5,5'/>"),
                {{10, 5}, {5, 5}});
  expect_points(svg("<polyline transform='skewX(45)' points='0,1 0,0'/>"), {{1, 1}, {0, 0}});
  expect_points(svg("<polyline transform='matrix(1 2 3 4 5 6)' points='1,1 0,0'/>"),
                {{9, 12}, {5, 6}});
}

TEST(SvgShape, BasicShapesBecomePaths) {
  expect_points(svg("<rect x='1' y='2' width='3' height='4'/>"), {{1, 2}, {4, 2}, {4, 6}, {1, 6}});
  expect_points(svg("<line x1='1' y1='2' x2='3' y2='4'/>"), {{1, 2}, {3, 4}});
  const auto circle = svg("<circle cx='1' cy='2' r='3'/>");
  const auto p = points_of(circle);
  ASSERT_EQ(p.size(), 13u);                      // a move and four cubic arcs
  for (std::size_t i = 0; i < p.size(); i += 3)  // the arcs' end points lie on the circle
    EXPECT_NEAR((p[i] - Eigen::Vector2d(1, -2)).norm(), 3.0, 1e-12);
  // Skipped: what is not drawn (defs, title, an editor's namespaced elements).
  const auto s =
      svg("<title>t</title><defs><path d='M0 0 L1 1'/></defs><polygon points='0,0 1,0 0,1'/>");
  EXPECT_EQ(s.paths.size(), 1u);
}

TEST(SvgShape, BadInputNamesTheLineAndElement) {
  const std::string head = "<svg xmlns='http://www.w3.org/2000/svg'>\n";
  EXPECT_NE(svg_error(head + "<path d='M 0 0 L 1'/></svg>")
                .find("line 2, <path>: expected a "
                      "finite number"),
            std::string::npos);
  EXPECT_NE(svg_error(head + "\n<path d='M 0 0 L inf 1'/></svg>").find("line 3, <path>"),
            std::string::npos);
  EXPECT_NE(svg_error(head + "<path d='M 0 0 L 1e999 1'/></svg>").find("beyond double range"),
            std::string::npos);
  EXPECT_NE(svg_error(head + "<path d='L 0 0'/></svg>").find("moveto"), std::string::npos);
  EXPECT_NE(svg_error(head + "<polygon points='0,0 1'/></svg>").find("expected a finite number"),
            std::string::npos);
  EXPECT_NE(svg_error(head + "<g transform='shear(1)'><path d='M0 0 L1 1'/></g></svg>")
                .find("unknown transform function 'shear'"),
            std::string::npos);
  EXPECT_NE(
      svg_error(head + "<text>S</text></svg>").find("<text>: this element is not in the subset"),
      std::string::npos);
  EXPECT_NE(svg_error(head + "<rect width='1e308' height='1' transform='scale(1e10)'/></svg>")
                .find("not finite"),
            std::string::npos);
  EXPECT_NE(svg_error("<html/>").find("not <svg>"), std::string::npos);
  EXPECT_NE(svg_error("<svg").find("line 1: malformed XML"), std::string::npos);
  EXPECT_NE(svg_error(head + "</svg>").find("no path"), std::string::npos);
}

class ObjFile {
 public:
  ObjFile(const std::string& name, const std::string& text)
      : path_((std::filesystem::path(::testing::TempDir()) / name).string()) {
    std::ofstream(path_) << text;
  }
  ~ObjFile() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

TEST(ObjShape, ReadsVerticesAndTriangulatesFaces) {
  const ObjFile f("quad.obj",
                  "# a quad and a triangle\nv 0 0 0\nv 1 0 0\nv 1 1 0.5\nv 0 1 0\n"
                  "v 0.25 0.125 -1e-3\nf 1 2 3 4\nf -1 -2 -3\n");
  const auto s = shape::read_shape(f.path());
  ASSERT_TRUE(s) << s.failure().message;
  EXPECT_EQ(s->dimension, 3);
  ASSERT_EQ(s->mesh.vertices.size(), 5u);
  EXPECT_EQ(s->mesh.vertices[4], Eigen::Vector3d(0.25, 0.125, -1e-3));  // doubles, kept exact
  ASSERT_EQ(s->mesh.triangles.size(), 3u);  // the quad in two, and the triangle of -1 -2 -3
  EXPECT_EQ(s->mesh.triangles[2], (std::array<std::uint32_t, 3>{4, 3, 2}));
}

TEST(ObjShape, RefusesWhatTinyobjloaderWouldSilentlyChange) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", "line 2: the vertex coordinate 'nan'"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 x\nf 1 2 3\n", "line 3: the vertex coordinate 'x'"},
      {"v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "line 2: a vertex has 2 numbers"},
      {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "vertex"},
      {"v 0 0 0\nv 1 0 0\n", "no faces"},
      {"f 1 2 3\n", "no vertices"},
  };
  for (const auto& [text, words] : cases) {
    const ObjFile f("bad.obj", text);
    const auto s = shape::read_shape(f.path());
    ASSERT_FALSE(s) << text;
    EXPECT_NE(s.failure().message.find(f.path()), std::string::npos) << s.failure().message;
    EXPECT_NE(s.failure().message.find(words), std::string::npos) << s.failure().message;
  }
}

TEST(PlyShape, AsciiAndBinaryReadTheSameMeshAsTheObj) {
  const std::string header =
      "element vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const float vertices[5][3] = {
      {0, 0, 0}, {1, 0, 0}, {1, 1, 0.5f}, {0, 1, 0}, {0.25f, 0.125f, -1e-3f}};
  std::string ascii = "ply\nformat ascii 1.0\n" + header;
  std::string binary = "ply\nformat binary_little_endian 1.0\n" + header;
  for (const auto& v : vertices) {
    char line[96];
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", v[0], v[1], v[2]);
    ascii += line;
    binary.append(reinterpret_cast<const char*>(v), sizeof v);
  }
  ascii += "4 0 1 2 3\n3 4 3 2\n";
  const auto face = [&](std::initializer_list<std::int32_t> corners) {
    binary += static_cast<char>(corners.size());
    for (std::int32_t c : corners) binary.append(reinterpret_cast<const char*>(&c), sizeof c);
  };
  face({0, 1, 2, 3});
  face({4, 3, 2});
  for (const std::string& text : {ascii, binary}) {
    const auto s = shape::read_ply_text(text, "mesh.ply");
    ASSERT_TRUE(s) << s.failure().message;
    EXPECT_EQ(s->dimension, 3);
    ASSERT_EQ(s->mesh.vertices.size(), 5u);
    ASSERT_EQ(s->mesh.triangles.size(), 3u);  // the quad in two, and the triangle
    // Every triangle's corners are the file's vertices (as floats), in the file's faces.
    std::vector<std::array<int, 3>> corners;
    for (const auto& t : s->mesh.triangles) {
      std::array<int, 3> c{};
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& p = s->mesh.vertices[t[static_cast<std::size_t>(k)]];
        c[static_cast<std::size_t>(k)] = -1;
        for (int i = 0; i < 5; ++i)
          if (p == Eigen::Vector3d(vertices[i][0], vertices[i][1], vertices[i][2]))
            c[static_cast<std::size_t>(k)] = i;
        EXPECT_GE(c[static_cast<std::size_t>(k)], 0);
      }
      std::sort(c.begin(), c.end());
      corners.push_back(c);
    }
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(corners, (std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}, {2, 3, 4}}));
  }
}

TEST(PlyShape, RefusesDoublesAMeshPastTheLimitAndWhatIsNotPly) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nend_header\n",
       "line 4: the vertex coordinate x is stored as double"},
      {"ply\nformat ascii 1.0\nelement vertex 1000000\nproperty float x\nend_header\n",
       "line 3: more than 500000 vertices"},
      {"solid\n", "line 1: not a PLY file"},
      {"ply\nformat ascii 1.0\nelement vertex 3\n", "the header has no end_header"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n",
       "the header declares 1 faces and 0 triangles were read"},
  };
  for (const auto& [text, words] : cases) {
    const auto s = shape::read_ply_text(text, "bad.ply");
    ASSERT_FALSE(s) << text;
    EXPECT_NE(s.failure().message.find("bad.ply: " + words), std::string::npos)
        << s.failure().message << " / " << words;
  }
}

template <int D>
std::vector<Eigen::MatrixXd> world_poses(sampling::ConfigurationSampler<D>& s, int n) {
  std::vector<Eigen::MatrixXd> poses{s.random_pose()};
  for (int i = 1; i < n; ++i) {
    Eigen::Matrix<double, D, 1> shift;
    for (int k = 0; k < D; ++k) shift(k) = s.uniform(-1.0, 1.0);
    const Vertices<D> last = poses.back();
    poses.push_back(
        sampling::transformed<D>(sampling::affine<D>(s.perturbed_identity(0.4), shift), last));
  }
  return poses;
}

// The carrier takes the first pose's vertices onto each pose at its key time: a shape made of
// the first pose is the motion itself.
template <int D>
void expect_carrier_meets_the_poses(const std::string& method, int n, std::vector<double> keys) {
  sampling::ConfigurationSampler<D> s(testing::test_seed() + 41 + static_cast<unsigned>(n));
  int met = 0;
  for (int trial = 0; trial < 20 && met < 5; ++trial) {
    const auto motion = solve(Problem(method, world_poses<D>(s, n), keys));
    if (!motion) continue;
    ++met;
    const auto& poses = motion->problem().poses;
    const std::vector<double> times =
        keys.empty() ? (n == 2 ? std::vector<double>{0, 1} : std::vector<double>{0, 0.5, 1}) : keys;
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Eigen::MatrixXd c = shape::carrier(*motion, times[i]);
      Eigen::MatrixXd moved = c.topLeftCorner(D, D) * poses[0];
      moved.colwise() += Eigen::VectorXd(c.topRightCorner(D, 1));
      const double scale = 1.0 + poses[i].cwiseAbs().maxCoeff();
      EXPECT_LT((moved - poses[i]).cwiseAbs().maxCoeff(), 1e-12 * scale) << method << " pose " << i;
    }
  }
  EXPECT_GE(met, 5) << method;
}

TEST(Carrier, MeetsEveryPoseAtItsKeyTime) {
  expect_carrier_meets_the_poses<2>("sam", 2, {});
  expect_carrier_meets_the_poses<3>("sam", 2, {});
  expect_carrier_meets_the_poses<2>("uam-mid", 3, {});
  expect_carrier_meets_the_poses<3>("uam-mid", 3, {0.0, 0.3, 1.0});
  expect_carrier_meets_the_poses<2>("bisam", 3, {});
  expect_carrier_meets_the_poses<3>("lerp", 2, {});
}

TEST(Carrier, SampledAnimationRefusesAShapeOfAnotherDimension) {
  sampling::ConfigurationSampler<2> s(testing::test_seed() + 5);
  const auto motion = solve(Problem("lerp", world_poses<2>(s, 2)));
  ASSERT_TRUE(motion);
  shape::Shape mesh;
  mesh.dimension = 3;
  const auto a = animate::sample_animation(*motion, mesh, 10, 30.0);
  ASSERT_FALSE(a);
  EXPECT_NE(a.failure().message.find("3D"), std::string::npos);
}

TEST(NestedTrs, ReproducesEveryMapAndMovesSmoothly) {
  std::mt19937 rng(testing::test_seed() + 9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Random maps, with shears and reflections, each reproduced alone.
  std::vector<Eigen::Matrix4d> maps;
  for (int i = 0; i < 200; ++i) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = u(rng) * (i % 3 == 0 ? 100.0 : 1.0);
    maps.push_back(m);
  }
  const auto random = animate::nested_trs_sequence(maps);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const double scale = maps[i].cwiseAbs().maxCoeff();
    EXPECT_LT((animate::nested_matrix(random[i]) - maps[i]).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_NEAR(random[i].outer_rotation.norm(), 1.0, 1e-15);
    const bool reflects = maps[i].topLeftCorner<3, 3>().determinant() < 0;
    EXPECT_EQ((random[i].scale.array() < 0).count(), reflects ? 1 : 0);
  }
  // A 3D SAM through a shear in general position, sampled at 240 frames: consecutive nodes
  // differ by as little as consecutive maps do (no flip of the singular vectors' order or
  // signs, no quaternion on the far side).
  sampling::ConfigurationSampler<3> s(testing::test_seed() + 17);
  const auto motion = solve(Problem("sam", world_poses<3>(s, 2)));
  ASSERT_TRUE(motion);
  std::vector<Eigen::Matrix4d> frames;
  for (int k = 0; k < 240; ++k) frames.push_back(shape::carrier(*motion, k / 239.0));
  const auto smooth = animate::nested_trs_sequence(frames);
  // Between frames a viewer slerps the rotations and lerps the scales. Where the singular
  // values are nearly equal (near the identity, the first frames) the singular vectors swing
  // freely, but outer and inner swing together and the product moves as little as the maps do:
  // halfway between two frames it is as near the motion as the maps' own linear interpolation.
  double worst_ratio = 0.0, worst_step = 0.0, worst_lerp = 0.0;
  for (std::size_t k = 1; k < smooth.size(); ++k) {
    EXPECT_GE(smooth[k].outer_rotation.dot(smooth[k - 1].outer_rotation), 0.0);
    EXPECT_GE(smooth[k].inner_rotation.dot(smooth[k - 1].inner_rotation), 0.0);
    EXPECT_LT((animate::nested_matrix(smooth[k]) - frames[k]).norm(), 1e-12 * frames[k].norm());
    animate::NestedTrs half;
    half.translation = (smooth[k].translation + smooth[k - 1].translation) / 2;
    half.scale = (smooth[k].scale + smooth[k - 1].scale) / 2;
    half.outer_rotation = smooth[k - 1].outer_rotation.slerp(0.5, smooth[k].outer_rotation);
    half.inner_rotation = smooth[k - 1].inner_rotation.slerp(0.5, smooth[k].inner_rotation);
    const Eigen::Matrix4d truth = shape::carrier(*motion, (static_cast<double>(k) - 0.5) / 239.0);
    const double step = (frames[k] - frames[k - 1]).norm();
    const double lerp_error = ((frames[k] + frames[k - 1]) / 2 - truth).norm();
    const double trs_error = (animate::nested_matrix(half) - truth).norm();
    worst_ratio = std::max(worst_ratio, trs_error / step);
    worst_step = std::max(worst_step, step);
    worst_lerp = std::max(worst_lerp, lerp_error / step);
  }
  // Measured: 3.0e-4 of a step, against 3.2e-4 for the maps' linear interpolation (4.4e-2
  // with the identity's own vectors at t0).
  EXPECT_LT(worst_ratio, 2.0 * worst_lerp) << "largest step " << worst_step;
}

}  // namespace
}  // namespace uam
