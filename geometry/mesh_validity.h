// What is wrong with a mesh, if anything: the figures `graspkit inspect` prints and the planner's
// preconditions.
#pragma once

#include "triangle_mesh.h"

#include <cstddef>
#include <optional>

namespace graspkit::geometry {

/// Topology is that of the triangles as indexed (weld by position first, see weld_by_position); triangles
/// with a repeated vertex index take no part in it. Counts are of undirected edges and of vertices that
/// triangles use.
struct ValidityReport {
  std::size_t used_vertices = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;         // on one triangle
  std::size_t non_manifold_edges = 0;     // on three or more triangles
  std::size_t non_manifold_vertices = 0;  // whose triangles form more than one fan
  std::size_t misoriented_edges = 0;      // on two triangles that traverse it the same way
  std::size_t degenerate_faces = 0;       // zero area (exact predicate) or a repeated vertex index
  std::size_t self_intersections = 0;     // pairs of triangles that meet other than at shared vertices/edges
  std::size_t components = 0;             // connected through shared vertices
  bool closed = false;                    // every directed edge a→b is matched by as many b→a
  bool edge_manifold = false;             // no edge on more than two triangles
  bool vertex_manifold = false;
  bool oriented = false;          // neighbouring triangles agree on their orientation
  bool outward = false;           // closed, manifold, oriented and bounding a positive volume
  long euler_characteristic = 0;  // V - E + F
  std::optional<long> genus;      // sum over components; for closed, manifold, oriented meshes only

  bool manifold() const { return edge_manifold && vertex_manifold; }
  /// The volume integrals mean what they say: a closed, manifold, oriented surface without
  /// self-intersections.
  bool is_solid() const { return closed && manifold() && oriented && self_intersections == 0; }
};

struct ValidityOptions {
  bool check_self_intersections = true;  // the costly part: an AABB sweep and exact triangle-pair tests
};

ValidityReport check_validity(const TriangleMesh& mesh, const ValidityOptions& options = {});

/// Number of pairs of triangles that intersect other than along the vertices and edges they share (exact
/// predicates). Triangles of zero area are left out: check_validity counts them as degenerate.
std::size_t count_self_intersections(const TriangleMesh& mesh);

}  // namespace graspkit::geometry
