// Wavefront OBJ triangle meshes (docs/animate.md, "Meshes"): tinyobjloader reads the faces
// (polygons triangulated, negative and per-group indices); this file first checks what
// tinyobjloader accepts silently, so that no number is lost: it reads "nan", "x" or a missing
// coordinate as 0 and 1e999 as infinity, and keeps a face whose index is out of range with
// only a warning.
#include <tiny_obj_loader.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <uam/shape.hpp>

namespace uam::shape {
namespace {

// Each vertex line ("v x y z [w]" or "v x y z r g b") holds 3, 4, 6 or 7 finite numbers.
std::optional<std::string> check_vertex_lines(std::istream& in, std::size_t* vertices) {
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string head;
    if (!(words >> head) || head != "v") continue;
    std::size_t count = 0;
    for (std::string word; words >> word;) {
      if (word[0] == '#') break;
      double value = 0.0;
      const char* first = word.data() + (word[0] == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(first, word.data() + word.size(), value);
      if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
        return "line " + std::to_string(number) + ": the vertex coordinate '" + word +
               "' is not a finite number";
      ++count;
    }
    if (count != 3 && count != 4 && count != 6 && count != 7)
      return "line " + std::to_string(number) + ": a vertex has " + std::to_string(count) +
             " numbers (3 coordinates, and an optional w or r g b)";
    if (++*vertices > kMaxShapeElements)
      return "line " + std::to_string(number) + ": more than " + std::to_string(kMaxShapeElements) +
             " vertices (the limit of docs/animate.md)";
  }
  return std::nullopt;
}

}  // namespace

Result<Shape> read_obj(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return Failure{Reason::kInvalidInput, file + ": cannot be read"};
  return read_obj_text(text.str(), file);
}

Result<Shape> read_obj_text(const std::string& text, const std::string& file) {
  const auto fail = [&](const std::string& what) -> Failure {
    return {Reason::kInvalidInput, file + ": " + what};
  };
  std::istringstream lines(text);
  std::size_t vertex_count = 0;
  if (const auto bad = check_vertex_lines(lines, &vertex_count)) return fail(*bad);
  if (vertex_count == 0) return fail("holds no vertices ('v' lines)");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // No material text: only the geometry moves.
  if (!reader.ParseFromString(text, "", config)) return fail("malformed: " + reader.Error());
  if (reader.Warning().find("out of bounds") != std::string::npos)
    return fail("a face refers to a vertex that is not there (" + reader.Warning() + ")");
  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  Shape shape;
  shape.dimension = 3;
  const std::size_t n = attrib.vertices.size() / 3;
  shape.mesh.vertices.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    shape.mesh.vertices.emplace_back(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                                     attrib.vertices[3 * i + 2]);
  for (const tinyobj::shape_t& part : reader.GetShapes()) {
    const auto& indices = part.mesh.indices;
    std::size_t offset = 0;
    for (std::size_t f = 0; f < part.mesh.num_face_vertices.size(); ++f) {
      const std::size_t corners = part.mesh.num_face_vertices[f];
      if (corners == 3) {
        std::array<std::uint32_t, 3> t{};
        for (std::size_t k = 0; k < 3; ++k) {
          const int index = indices[offset + k].vertex_index;
          if (index < 0 || static_cast<std::size_t>(index) >= n)
            return fail("face " + std::to_string(f + 1) + " of '" + part.name +
                        "' refers to vertex " + std::to_string(index + 1) + " of " +
                        std::to_string(n));
          t[k] = static_cast<std::uint32_t>(index);
        }
        shape.mesh.triangles.push_back(t);
      }
      offset += corners;
    }
    if (shape.mesh.triangles.size() > kMaxShapeElements)
      return fail("more than " + std::to_string(kMaxShapeElements) +
                  " triangles (the limit of docs/animate.md)");
  }
  if (shape.mesh.triangles.empty()) return fail("holds no faces ('f' lines) of 3 or more vertices");
  return shape;
}

}  // namespace uam::shape
