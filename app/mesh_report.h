// The figures of `graspkit inspect` (SPEC §7), shared by every command that reports on a mesh.
#pragma once

#include <graspkit/geometry/mesh_validity.h>
#include <graspkit/geometry/triangle_mesh.h>
#include <graspkit/io/mesh_reader.h>

#include <nlohmann/json.hpp>

#include <string>

namespace graspkit::app {

/// The CLI's JSON: keys in the order they are written (a robot's joints in chain order, results in reading
/// order).
using json = nlohmann::ordered_json;

/// [x, y, z].
json json_vector(const Eigen::Vector3d& v);

/// Validity, mass properties and principal axes of a mesh as the JSON object of `inspect`. Mass properties
/// are given only for closed meshes (null otherwise); `warnings` says when they need care.
json mesh_report(const geometry::TriangleMesh& mesh);

/// The same, for people: a few aligned lines.
std::string format_mesh_report(const json& report);

/// A mesh file and its units.
struct MeshInput {
  std::string path;
  std::string units = "m";
  io::LoadedMesh load() const;
};

/// The input as split, decompose and plan need it: a closed, manifold, outward surface without zero-area
/// triangles. A scan that is not (coincident vertices leave collapsed triangles and zero-volume fins,
/// exporters leave zero-area triangles or wind every triangle inside out) is repaired first; `report` says
/// what changed (null when nothing did).
geometry::TriangleMesh cleaned_solid(geometry::TriangleMesh mesh, json& report);

}  // namespace graspkit::app
