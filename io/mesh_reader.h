// Loading meshes: OBJ, OFF, PLY and STL by graspkit's own readers, which keep every coordinate as the double
// the file spells (assimp as packaged reads in single precision); every other format assimp knows (glTF/GLB,
// 3MF, DAE, FBX, 3DS, ...) through assimp. Polygons are fan-triangulated from their first vertex.
#pragma once

#include "../geometry/triangle_mesh.h"
#include "units.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace graspkit::io {

struct ReadOptions {
  Units units = Units::metres;
  bool weld = true;  // merge vertices at exactly the same position (binary STL, which shares none, always is)
};

struct LoadedMesh {
  geometry::TriangleMesh mesh;    // metres; the input's orientation kept
  std::string format;             // "obj", "off", "ply", "stl" or "assimp:<extension>"
  std::size_t file_vertices = 0;  // as stored in the file, before welding
  std::size_t welded_vertices = 0;
  bool single_precision = false;  // read through a path that keeps only float precision (binary STL, assimp)
};

/// Reads a mesh file, by its content where that names a native format (a PLY or OFF header, a binary STL of
/// its stated size, an ASCII STL), otherwise by its extension. assimp imports run in a child process, checked
/// by assimp's validation step and then index by index; a crash or a hang of the importer (more than
/// GRASPKIT_IMPORT_SECONDS, default 20) is an error about the file. Node transforms and COLLADA's <unit> are
/// applied, COLLADA's <up_axis> is not (graspkit's world is z-up; URDF meshes mean their coordinates as
/// written). Throws graspkit::Error whose message names the file and the problem: missing file, unknown or
/// corrupt format, non-finite coordinates, a face index out of range, no triangles.
LoadedMesh read_mesh(const std::string& path, const ReadOptions& options = {});

/// Parses the bytes of a file of the given format ("obj", "off", "ply", "stl"): the entry point of the fuzz
/// targets and of in-memory callers. Throws graspkit::Error with the problem (no file name).
LoadedMesh parse_mesh(std::string_view bytes, const std::string& format, const ReadOptions& options = {});

}  // namespace graspkit::io
