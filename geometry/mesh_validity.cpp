#include "mesh_validity.h"

#include "detail/cgal_kernel.h"
#include "detail/mesh_topology.h"
#include "mass_properties.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>

namespace graspkit::geometry {
namespace {

// CGAL's exact tests are the arbiters: the components nest consistently (a cavity faces inward) and the
// outermost faces outward (does_bound_a_volume alone also accepts an inside-out surface, bounding the space
// outside it). They need a closed, manifold, oriented surface without self-intersections.
bool bounds_positive_volume(const TriangleMesh& mesh) {
  const detail::SurfaceMesh sm = detail::to_surface_mesh(mesh);
  return CGAL::Polygon_mesh_processing::is_outward_oriented(sm) &&
         CGAL::Polygon_mesh_processing::does_bound_a_volume(sm);
}

}  // namespace

ValidityReport check_validity(const TriangleMesh& mesh, const ValidityOptions& options) {
  ValidityReport report;
  std::vector<Triangle> proper;  // triangles with three distinct indices
  proper.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    if (has_repeated_vertex(t)) {
      ++report.degenerate_faces;
      continue;
    }
    proper.push_back(t);
    if (CGAL::collinear(detail::to_point(mesh.vertices[t[0]]), detail::to_point(mesh.vertices[t[1]]),
                        detail::to_point(mesh.vertices[t[2]])))
      ++report.degenerate_faces;
  }

  const detail::EdgeCounts edges = detail::count_edges(proper);
  report.edges = edges.edges;
  report.boundary_edges = edges.boundary;
  report.non_manifold_edges = edges.non_manifold;
  report.misoriented_edges = edges.misoriented;
  report.closed = edges.unmatched_directed == 0;
  report.edge_manifold = edges.non_manifold == 0;
  report.oriented = edges.misoriented == 0 && edges.non_manifold == 0;

  const detail::VertexStars stars = detail::vertex_stars(proper, mesh.vertices.size());
  report.used_vertices = stars.used_vertices;
  report.non_manifold_vertices = stars.non_manifold_vertices;
  report.vertex_manifold = stars.non_manifold_vertices == 0;
  report.components = stars.components;

  report.euler_characteristic = long(report.used_vertices) - long(report.edges) + long(proper.size());
  if (report.closed && report.manifold() && report.oriented)
    report.genus = (2 * long(report.components) - report.euler_characteristic) / 2;

  if (options.check_self_intersections) report.self_intersections = count_self_intersections(mesh);

  if (report.closed && report.manifold() && report.oriented) {
    report.outward = report.self_intersections == 0 && options.check_self_intersections
                         ? bounds_positive_volume(mesh)
                         : mass_properties(mesh).volume > 0;
  }
  return report;
}

}  // namespace graspkit::geometry
