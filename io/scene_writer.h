// A scene of named meshes (the object, the environment, the posed hands of the planned grasps) for any viewer.
#pragma once

#include "../geometry/triangle_mesh.h"

#include <array>
#include <string>
#include <vector>

namespace graspkit::io {

struct SceneGroup {
  std::string name;  // OBJ group / glTF node name
  geometry::TriangleMesh mesh;
  std::array<float, 3> color{0.7f, 0.7f, 0.7f};  // linear RGB
};

/// Writes the groups in the format of the extension: .obj (one `o` group each, exact decimals), .glb (glTF 2.0,
/// one node and material each; float32 positions, as glTF stores them) or .ply (all groups merged, one mesh).
/// Throws graspkit::Error naming the file.
void write_scene(const std::string& path, const std::vector<SceneGroup>& groups);

}  // namespace graspkit::io
