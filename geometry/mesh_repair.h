// Mesh preprocessing: from a scanned or exported triangle soup to a closed, manifold, outward surface that
// the volume integrals and the plane split can trust. Built on CGAL's Polygon_mesh_processing repair
// functions.
#pragma once

#include "triangle_mesh.h"

#include <cstddef>

namespace graspkit::geometry {

struct RepairOptions {
  std::size_t max_hole_edges = 200;     // holes bounded by at most this many edges are filled; 0 fills none
  bool keep_largest_component = false;  // drop every connected component but the one of most triangles
};

/// What repair_mesh changed, step by step, in the order the steps run.
struct RepairReport {
  std::size_t welded_vertices = 0;          // merged with a vertex at exactly the same position
  std::size_t collapsed_faces_removed = 0;  // triangles with a repeated vertex (after welding)
  std::size_t duplicate_faces_removed = 0;  // on the same three vertices as another (see repair_mesh)
  std::size_t unused_vertices_removed = 0;
  std::size_t non_manifold_vertices_split =
      0;                                     // vertex copies made to separate fans meeting at a point or edge
  std::size_t border_edges_stitched = 0;     // pairs of border edges at the same position, joined
  std::size_t degenerate_faces_removed = 0;  // zero-area triangles, removed by edge collapses and flips
  std::size_t holes_filled = 0;
  std::size_t holes_left = 0;  // larger than max_hole_edges
  bool reoriented = false;     // some component was turned to bound a volume
  std::size_t components_removed = 0;
};

struct DroppedFaces {
  std::size_t collapsed = 0;   // with a repeated vertex
  std::size_t duplicates = 0;  // on the same three vertices as another
};

/// Drops triangles with a repeated vertex; of triangles on the same three vertices keeps one, or none where
/// as many face each way: a fin of no volume, which a scan leaves where two vertices coincide and welding
/// merges them. The first of each set stays, in the orientation of the majority. O(F log F); the volume
/// integrals of a mesh without same-orientation duplicates are unchanged. The first step of repair_mesh.
DroppedFaces drop_collapsed_and_duplicate_faces(TriangleMesh& mesh);

/// Runs, in order: weld by position; drop triangles with a repeated vertex; of triangles on the same three
/// vertices keep one, or none where as many face each way (a zero-volume fin left by coincident vertices);
/// orient the soup and split non-manifold vertices and edges (PMP::orient_polygon_soup); stitch borders;
/// remove zero-area triangles (PMP::remove_degenerate_faces); fill small holes (PMP::triangulate_hole); when
/// closed, orient every component to bound a volume (PMP::orient_to_bound_a_volume); optionally keep the
/// largest component. Vertices keep their exact positions (hole filling adds no vertices), so a closed input
/// keeps its volume.
TriangleMesh repair_mesh(TriangleMesh mesh, const RepairOptions& options, RepairReport& report);

struct UnionReport {
  std::size_t self_intersecting_pairs = 0;       // of the input
  std::size_t triangles_added = 0;               // net, by cutting triangles along each other
  std::size_t self_intersecting_pairs_left = 0;  // 0 on success
  int passes = 0;  // of cutting and rounding (more than one where rounding made new crossings)
};

/// One clean solid of the union of a closed, manifold, oriented mesh whose parts overlap (a handle through a
/// wall, shells never united): every triangle is cut where others cross it (CGAL's experimental autorefine,
/// exact, each new point rounded to doubles), the patches that the solid winds around from outside are
/// dropped, and the rest is stitched along the cuts; where rounding made new crossings the union is cut
/// again, up to four passes. A mesh without self-intersections comes back unchanged. Throws graspkit::Error
/// when some cannot be resolved (coplanar overlaps CGAL does not handle) or four passes leave some.
TriangleMesh resolve_self_intersections(const TriangleMesh& mesh, UnionReport& report);

}  // namespace graspkit::geometry
