// A scene of named meshes (the object, the environment, the posed hands of the planned grasps) for any
// viewer.
#pragma once

#include "../geometry/triangle_mesh.h"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace graspkit::io {

struct SceneGroup {
  std::string name;  // OBJ group / glTF node name
  geometry::TriangleMesh mesh;
  std::array<float, 3> color{0.7f, 0.7f, 0.7f};  // linear RGB
  /// When set, `mesh` is this shape moved by `pose` (a hand link's mesh, the same in every grasp): a page
  /// stores the shape once and each group as its pose. Not owned; it must outlive the writing.
  const geometry::TriangleMesh* shape = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// What a page (.html) shows beside the meshes: each grasp, the groups that are its hand (and arm), its
/// contacts.
struct SceneGrasp {
  std::string label;   // "grasp 0", "robot 1 (ur5e)"
  std::string prefix;  // the names of its groups start with it ("grasp0_")
  double epsilon = 0;
  std::vector<std::array<geometry::Vec3, 2>> contacts;  // position, outward surface normal
};

struct SceneNotes {
  std::string title;
  std::vector<SceneGrasp> grasps;
  double mu = 0.5;  // the friction cones' half-angle is atan(mu)
};

/// Writes the groups in the format of the extension: .obj (one `o` group each, exact decimals), .glb
/// (glTF 2.0, one node and material each; float32 positions, as glTF stores them), .ply (all groups merged,
/// one mesh) or .html (one self-contained page: three.js and the scene inline, each grasp's groups and
/// contacts in its own colour, a list of the grasps with their ε; SPEC §12). Throws graspkit::Error naming
/// the file.
void write_scene(const std::string& path, const std::vector<SceneGroup>& groups,
                 const SceneNotes& notes = {});

/// The self-contained page alone (what write_scene writes for .html).
std::string html_scene(const std::vector<SceneGroup>& groups, const SceneNotes& notes);

}  // namespace graspkit::io
