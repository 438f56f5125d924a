#include "repair.h"

#include <graspkit/common/error.h>
#include <graspkit/geometry/mesh_validity.h>

namespace graspkit::app {

RepairOutcome repair(const geometry::TriangleMesh& mesh, const RepairJob& job) {
  geometry::RepairReport changes;
  RepairOutcome out{geometry::repair_mesh(mesh, job.repair, changes), json()};
  geometry::UnionReport united;
  if (job.resolve_self_intersections) {
    geometry::ValidityOptions topology_only;
    topology_only.check_self_intersections = false;
    const geometry::ValidityReport v = geometry::check_validity(out.mesh, topology_only);
    if (!v.closed || !v.manifold() || !v.oriented)
      throw Error(
          job.name + ": --resolve-self-intersections needs a closed, manifold mesh; after repair it has " +
          std::to_string(v.boundary_edges) + " boundary edges and " +
          std::to_string(v.non_manifold_vertices) + " non-manifold vertices (raise --max-hole-edges?)");
    out.mesh = geometry::resolve_self_intersections(out.mesh, united);
  }
  out.changed = {{"welded_vertices", job.welded_at_load + changes.welded_vertices},
                 {"collapsed_faces_removed", changes.collapsed_faces_removed},
                 {"duplicate_faces_removed", changes.duplicate_faces_removed},
                 {"unused_vertices_removed", changes.unused_vertices_removed},
                 {"non_manifold_vertices_split", changes.non_manifold_vertices_split},
                 {"border_edges_stitched", changes.border_edges_stitched},
                 {"degenerate_faces_removed", changes.degenerate_faces_removed},
                 {"holes_filled", changes.holes_filled},
                 {"holes_left", changes.holes_left},
                 {"reoriented", changes.reoriented},
                 {"components_removed", changes.components_removed}};
  if (job.resolve_self_intersections) {
    out.changed["self_intersecting_pairs_resolved"] = united.self_intersecting_pairs;
    out.changed["triangles_added_by_the_union"] = united.triangles_added;
    out.changed["union_passes"] = united.passes;
  }
  return out;
}

}  // namespace graspkit::app
