// PLY triangle meshes (docs/animate.md, "Meshes"): assimp (Debian's libassimp-dev) reads the
// file, ASCII or binary, polygons triangulated. assimp keeps coordinates as float32 (its
// ai_real; Debian builds it without ASSIMP_DOUBLE_PRECISION), so a file that stores them as
// double is refused here rather than rounded; and its vertex count is checked against the limit
// from the header, before anything is read.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <uam/shape.hpp>

namespace uam::shape {
namespace {

// The header's vertex count and coordinate types: a message if the file is not PLY, stores a
// coordinate as double, or has more vertices than the limit. *faces is the faces it declares.
std::optional<std::string> check_header(const std::string& text, std::size_t* faces) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0)
    return std::string("line 1: not a PLY file (it must begin with 'ply')");
  bool in_vertex = false;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string word, type, name;
    words >> word;
    if (word == "end_header") return std::nullopt;
    if (word == "element") {
      std::size_t count = 0;
      words >> name >> count;
      in_vertex = name == "vertex";
      if (name == "face") *faces = count;
      if (in_vertex && count > kMaxShapeElements)
        return "line " + std::to_string(number) + ": more than " +
               std::to_string(kMaxShapeElements) + " vertices (the limit of docs/animate.md)";
    } else if (word == "property" && in_vertex) {
      words >> type >> name;
      if ((name == "x" || name == "y" || name == "z") && (type == "double" || type == "float64"))
        return "line " + std::to_string(number) + ": the vertex coordinate " + name +
               " is stored as double, which the PLY reader (assimp, float32) would round; store "
               "it as float, or convert the mesh to OBJ";
    }
  }
  return std::string("the header has no end_header line");
}

}  // namespace

Result<Shape> read_ply_text(const std::string& text, const std::string& file) {
  const auto fail = [&](const std::string& what) -> Failure {
    return {Reason::kInvalidInput, file + ": " + what};
  };
  std::size_t declared_faces = 0;
  if (const auto bad = check_header(text, &declared_faces)) return fail(*bad);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFileFromMemory(
      text.data(), text.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, "ply");
  if (!scene || scene->mNumMeshes == 0)
    return fail(std::string("malformed: ") + importer.GetErrorString());
  Shape shape;
  shape.dimension = 3;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto offset = static_cast<std::uint32_t>(shape.mesh.vertices.size());
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D& v = mesh->mVertices[i];
      const Eigen::Vector3d p(v.x, v.y, v.z);
      if (!p.allFinite()) return fail("vertex " + std::to_string(offset + i) + " is not finite");
      shape.mesh.vertices.push_back(p);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines: no surface to carry
      shape.mesh.triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
  if (shape.mesh.triangles.size() > kMaxShapeElements)
    return fail("more than " + std::to_string(kMaxShapeElements) +
                " triangles (the limit of docs/animate.md)");
  // assimp reads a file cut short without a word: each declared polygon gives a triangle at least.
  if (shape.mesh.triangles.size() < declared_faces)
    return fail("the header declares " + std::to_string(declared_faces) + " faces and " +
                std::to_string(shape.mesh.triangles.size()) +
                " triangles were read (is the file cut short?)");
  if (shape.mesh.triangles.empty()) return fail("holds no faces of 3 or more vertices");
  return shape;
}

Result<Shape> read_ply(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Failure{Reason::kInvalidInput, file + ": cannot be read"};
  return read_ply_text(text.str(), file);
}

}  // namespace uam::shape
