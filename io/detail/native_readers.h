// graspkit's own readers of the four everyday formats, in double precision. Each parses a whole file held in
// memory and throws graspkit::Error with the line or byte offset of the problem.
#pragma once

#include "../../geometry/triangle_mesh.h"

#include <string_view>

namespace graspkit::io::detail {

/// Vertices and triangles as the file states them, indices not yet checked against the vertices. Not welded,
/// but for binary STL, which stores no shared vertices at all and is welded as it is read.
struct RawMesh {
  std::vector<geometry::Vec3> vertices;
  std::vector<std::array<long long, 3>> triangles;
  std::size_t file_vertices = 0;  // corners in the file, when welded on reading
  bool welded = false;
  bool single_precision = false;
};

RawMesh read_obj(std::string_view text);
RawMesh read_off(std::string_view text);
RawMesh read_ply(std::string_view bytes);
RawMesh read_stl(std::string_view bytes);

/// Through assimp, from a file (some formats reference side files).
RawMesh read_with_assimp(const std::string& path);

}  // namespace graspkit::io::detail
