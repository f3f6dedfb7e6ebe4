#include "animate/gltf_animation.hpp"

#include <tiny_gltf.h>

#include <cstring>
#include <sstream>

#include "animate/affine_trs.hpp"
#include "io/output.hpp"
#include "plotting/canvas.hpp"

namespace uam::animate {
namespace {

using shape::PathCommand;
using Kind = PathCommand::Kind;

// One buffer that every accessor views; each view starts on a 4-byte boundary (glTF 2.0,
// 3.6.2.4: all components here are 4 bytes).
class BinaryBuilder {
 public:
  explicit BinaryBuilder(tinygltf::Model& model) : model_(model) {}

  // An accessor of `count` elements of `type` (TINYGLTF_TYPE_*) over `values`.
  template <class T>
  int add(const std::vector<T>& values, int component_type, int type, std::size_t count, int target,
          std::vector<double> min = {}, std::vector<double> max = {}) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes_.size();
    view.byteLength = values.size() * sizeof(T);
    if (target != 0) view.target = target;
    const std::size_t at = bytes_.size();
    bytes_.resize(at + view.byteLength);
    std::memcpy(bytes_.data() + at, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size() - 1);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    accessor.minValues = std::move(min);
    accessor.maxValues = std::move(max);
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size() - 1);
  }
  int add_floats(const std::vector<float>& values, int type, int components, int target = 0,
                 bool bounds = false) {
    std::vector<double> lo, hi;
    if (bounds) {
      lo.assign(static_cast<std::size_t>(components), std::numeric_limits<double>::infinity());
      hi.assign(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t k = i % static_cast<std::size_t>(components);
        lo[k] = std::min(lo[k], static_cast<double>(values[i]));
        hi[k] = std::max(hi[k], static_cast<double>(values[i]));
      }
    }
    return add(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type,
               values.size() / static_cast<std::size_t>(components), target, lo, hi);
  }
  void finish() {
    tinygltf::Buffer buffer;
    buffer.data = std::move(bytes_);
    model_.buffers.push_back(std::move(buffer));
  }

 private:
  tinygltf::Model& model_;
  std::vector<unsigned char> bytes_;
};

void push(std::vector<float>& out, const Eigen::Vector3d& p) {
  for (int k = 0; k < 3; ++k) out.push_back(static_cast<float>(p(k)));
}

// A 2D path as line segments in z = 0: curves by kCurvePointsInGltf points each.
void add_path_lines(const shape::Path& path, std::vector<float>& positions,
                    std::vector<std::uint32_t>& indices) {
  Eigen::Vector2d current = Eigen::Vector2d::Zero(), start = current;
  const auto point = [&](const Eigen::Vector2d& p) {
    positions.insert(positions.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f});
    return static_cast<std::uint32_t>(positions.size() / 3 - 1);
  };
  std::uint32_t last = 0, first = 0;
  for (const PathCommand& c : path) {
    const auto segment_to = [&](const Eigen::Vector2d& p) {
      const std::uint32_t next = point(p);
      indices.insert(indices.end(), {last, next});
      last = next;
    };
    switch (c.kind) {
      case Kind::kMove:
        current = start = c.points[0];
        last = first = point(current);
        break;
      case Kind::kLine:
        segment_to(c.points[0]);
        current = c.points[0];
        break;
      case Kind::kQuadratic:
      case Kind::kCubic: {
        const int n = c.point_count();
        for (int i = 1; i < kCurvePointsInGltf; ++i) {
          const double s = static_cast<double>(i) / (kCurvePointsInGltf - 1), r = 1 - s;
          const Eigen::Vector2d p =
              n == 2
                  ? Eigen::Vector2d(r * r * current + 2 * r * s * c.points[0] + s * s * c.points[1])
                  : Eigen::Vector2d(r * r * r * current + 3 * r * r * s * c.points[0] +
                                    3 * r * s * s * c.points[1] + s * s * s * c.points[2]);
          segment_to(p);
        }
        current = c.points[n - 1];
        break;
      }
      case Kind::kClose:  // back to the subpath's first point, not a copy of it
        indices.insert(indices.end(), {last, first});
        last = first;
        current = start;
        break;
    }
  }
}

int add_material(tinygltf::Model& model, const std::vector<double>& colour) {
  tinygltf::Material m;
  m.pbrMetallicRoughness.baseColorFactor = colour;
  m.pbrMetallicRoughness.metallicFactor = 0.0;
  m.pbrMetallicRoughness.roughnessFactor = 0.8;
  m.doubleSided = true;
  model.materials.push_back(m);
  return static_cast<int>(model.materials.size() - 1);
}

int add_mesh(tinygltf::Model& model, BinaryBuilder& bin, const std::vector<float>& positions,
             const std::vector<std::uint32_t>& indices, int mode, int material,
             const std::string& name) {
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] =
      bin.add_floats(positions, TINYGLTF_TYPE_VEC3, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.indices = bin.add(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                              indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  primitive.mode = mode;
  primitive.material = material;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  model.meshes.push_back(mesh);
  return static_cast<int>(model.meshes.size() - 1);
}

// A mesh with `shape_mesh`'s primitive (its accessors) under another material.
int add_mesh_sharing(tinygltf::Model& model, int shape_mesh, int material,
                     const std::string& name) {
  tinygltf::Mesh mesh = model.meshes[static_cast<std::size_t>(shape_mesh)];
  mesh.name = name;
  mesh.primitives.front().material = material;
  model.meshes.push_back(mesh);
  return static_cast<int>(model.meshes.size() - 1);
}

// The base colour of motion m (RGBA), the plots' colour of series m.
std::vector<double> colour_of(int m) {
  const Colour c = colours::series(m);
  return {c.r, c.g, c.b, 1.0};
}

}  // namespace

bool write_gltf_animation(const std::vector<SampledAnimation>& motions, const std::string& file,
                          std::string* error) {
  if (motions.empty()) {
    *error = "no motion to animate";
    return false;
  }
  const SampledAnimation& a = motions.front();
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "uam animate";
  BinaryBuilder bin(model);

  // The shape, as given at the first pose: one set of accessors, a mesh per motion (its colour).
  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
  int mode = TINYGLTF_MODE_TRIANGLES;
  if (a.dimension == 3) {
    for (const auto& v : a.shape.mesh.vertices) push(positions, v);
    for (const auto& t : a.shape.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  } else {
    for (const auto& path : a.shape.paths) add_path_lines(path, positions, indices);
    mode = TINYGLTF_MODE_LINE;
  }
  const int shape_mesh =
      add_mesh(model, bin, positions, indices, mode, add_material(model, colour_of(0)), "shape");

  // The poses, still: each one's edges.
  std::vector<float> pose_positions;
  std::vector<std::uint32_t> pose_indices;
  for (const auto& p : a.poses) {
    const auto first = static_cast<std::uint32_t>(pose_positions.size() / 3);
    const Eigen::Index n = p.cols();
    for (Eigen::Index c = 0; c < n; ++c) {
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      x.head(a.dimension) = p.col(c);
      push(pose_positions, x);
    }
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = i + 1; j < n; ++j)
        pose_indices.insert(pose_indices.end(), {first + static_cast<std::uint32_t>(i),
                                                 first + static_cast<std::uint32_t>(j)});
  }
  const int pose_mesh = add_mesh(model, bin, pose_positions, pose_indices, TINYGLTF_MODE_LINE,
                                 add_material(model, {0.55, 0.55, 0.55, 1.0}), "poses");

  // The animation: frame k at k / fps seconds, linear between frames, every motion's channels in
  // the one animation so that they play together.
  std::vector<float> times;
  for (std::size_t k = 0; k < a.carriers.size(); ++k)
    times.push_back(static_cast<float>(static_cast<double>(k) / a.fps));
  const int input = bin.add_floats(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);
  tinygltf::Animation animation;
  animation.name = a.method;
  for (std::size_t m = 1; m < motions.size(); ++m) animation.name += " " + motions[m].method;
  const auto channel = [&](const std::vector<float>& values, int type, int components, int node,
                           const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = bin.add_floats(values, type, components);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel ch;
    ch.sampler = static_cast<int>(animation.samplers.size() - 1);
    ch.target_node = node;
    ch.target_path = path;
    animation.channels.push_back(ch);
  };
  const auto vec = [](const Eigen::Vector3d& v) {
    return std::vector<double>{v.x(), v.y(), v.z()};
  };
  const auto quat = [](const Eigen::Quaterniond& q) {
    return std::vector<double>{q.x(), q.y(), q.z(), q.w()};
  };

  // Nodes, per motion: motion (outer: T, U, S) > shape (inner: V^T, the mesh); then the poses.
  tinygltf::Scene scene;
  scene.name = "uam " + animation.name;
  for (std::size_t m = 0; m < motions.size(); ++m) {
    const SampledAnimation& motion = motions[m];
    if (motion.carriers.size() != a.carriers.size() || motion.dimension != a.dimension) {
      *error = "the motions of one animation need the same frames and dimension";
      return false;
    }
    const std::string suffix = motions.size() == 1 ? "" : " " + motion.method;
    const int outer_index = static_cast<int>(model.nodes.size());
    tinygltf::Node inner, outer;
    inner.name = "shape" + suffix;
    inner.mesh =
        m == 0 ? shape_mesh
               : add_mesh_sharing(model, shape_mesh,
                                  add_material(model, colour_of(static_cast<int>(m))), inner.name);
    outer.name = "motion" + suffix;
    outer.children = {outer_index + 1};
    std::vector<Eigen::Matrix4d> maps;
    for (const Eigen::MatrixXd& c : motion.carriers) {
      Eigen::Matrix4d map = Eigen::Matrix4d::Identity();
      map.topLeftCorner(a.dimension, a.dimension) = c.topLeftCorner(a.dimension, a.dimension);
      map.topRightCorner(a.dimension, 1) = c.topRightCorner(a.dimension, 1);
      maps.push_back(map);
    }
    const std::vector<NestedTrs> trs = nested_trs_sequence(maps);
    outer.translation = vec(trs.front().translation);
    outer.rotation = quat(trs.front().outer_rotation);
    outer.scale = vec(trs.front().scale);
    inner.rotation = quat(trs.front().inner_rotation);
    model.nodes.push_back(outer);
    model.nodes.push_back(inner);
    scene.nodes.push_back(outer_index);

    std::vector<float> translations, outer_rotations, scales, inner_rotations;
    for (const NestedTrs& f : trs) {
      push(translations, f.translation);
      push(scales, f.scale);
      for (double x : quat(f.outer_rotation)) outer_rotations.push_back(static_cast<float>(x));
      for (double x : quat(f.inner_rotation)) inner_rotations.push_back(static_cast<float>(x));
    }
    channel(translations, TINYGLTF_TYPE_VEC3, 3, outer_index, "translation");
    channel(outer_rotations, TINYGLTF_TYPE_VEC4, 4, outer_index, "rotation");
    channel(scales, TINYGLTF_TYPE_VEC3, 3, outer_index, "scale");
    channel(inner_rotations, TINYGLTF_TYPE_VEC4, 4, outer_index + 1, "rotation");
  }
  tinygltf::Node poses;
  poses.name = "poses";
  poses.mesh = pose_mesh;
  scene.nodes.push_back(static_cast<int>(model.nodes.size()));
  model.nodes.push_back(poses);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.animations.push_back(animation);
  bin.finish();

  std::ostringstream bytes;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, false, true)) {
    *error = "cannot encode " + file;
    return false;
  }
  return write_file_atomically(file, bytes.str(), error);
}

}  // namespace uam::animate
