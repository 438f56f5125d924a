// What `graspkit repair` does to a mesh (SPEC §13): the library's repair, then optionally the union of parts
// that overlap, with what changed as the JSON `changed` of `repair --json`.
#pragma once

#include "mesh_report.h"

#include <graspkit/geometry/mesh_repair.h>

#include <string>

namespace graspkit::app {

struct RepairJob {
  geometry::RepairOptions repair;
  bool resolve_self_intersections = false;  // needs a closed, manifold mesh after the repair
  std::size_t welded_at_load = 0;           // vertices the reader welded (a binary STL's), counted as changes
  std::string name = "mesh";                // for error messages: the file's path
};

struct RepairOutcome {
  geometry::TriangleMesh mesh;
  json changed;  // welded_vertices, collapsed_faces_removed, ..., reoriented, components_removed
};

/// Repairs `mesh` as `repair` does. Throws graspkit::Error naming `job.name` when the union is asked of a
/// mesh that the repair left open or non-manifold.
RepairOutcome repair(const geometry::TriangleMesh& mesh, const RepairJob& job);

}  // namespace graspkit::app
