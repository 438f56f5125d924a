// Writing meshes in OFF, OBJ, PLY or STL, chosen by the file's extension. Every coordinate is written as the
// shortest decimal that reads back to the same double, so that a write and a read give back the mesh bit for
// bit; that includes STL, written as ascii (binary STL can hold only floats).
#pragma once

#include "../geometry/triangle_mesh.h"

#include <string>

namespace graspkit::io {

/// Throws graspkit::Error naming the file when the extension is not one of off, obj, ply, stl or the write
/// fails.
void write_mesh(const std::string& path, const geometry::TriangleMesh& mesh);

/// The file's text, for the same formats ("off", "obj", "ply", "stl").
std::string format_mesh(const geometry::TriangleMesh& mesh, const std::string& format);

}  // namespace graspkit::io
