// The cap of a cut: the region of the plane inside the solid, bounded by the border edges that the split
// leaves on one side, each point covered as often as the solid winds around it (SPEC §13: where two shells
// overlap, twice).
#pragma once

#include "../plane_split.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace graspkit::geometry::detail {

using DirectedEdge = std::pair<std::int32_t, std::int32_t>;

struct Cap {
  /// Triangles covering the section, a triangle repeated |w| times where the winding number is w.
  std::vector<Triangle> triangles;
  /// Vertices the cap needs where border edges cross: vertex ids vertices.size(), vertices.size() + 1, ...
  std::vector<Vec3> new_vertices;
  /// Border edges the cap passes through vertices inside of (crossings, or cut vertices lying on the edge):
  /// the edge (a, b) and those vertices in order from a to b. The side's triangles on these edges must be
  /// split there (either direction of the edge), or the cap would meet them in T-junctions.
  std::vector<std::pair<DirectedEdge, std::vector<std::int32_t>>> subdivided;
  /// Cut vertices at the same point of the plane as another: (vertex, the one the cap uses for both).
  std::vector<std::pair<std::int32_t, std::int32_t>> merged;
  /// Whether the loops cross, touch or overlap (the section was triangulated with exact constructions).
  bool loops_meet = false;
  /// Whether some region is covered other than once (a winding number beyond 1, or negative): loops nested
  /// without meeting, of shells one inside the other (a handle's section inside a wall's).
  bool covered_twice = false;
};

/// `border` holds the directed edges (a, b) of the side's open border, an edge repeated as often as it bounds
/// the side, all in the plane (whose normal's dominant axis is `axis`); the side's faces run a→b, so the cap
/// runs b→a. Loops may nest, touch, cross and overlap: a clean section is triangulated with its own vertices
/// only; otherwise the crossings are constructed exactly and rounded once (Cap::new_vertices).
Cap triangulate_cap(const std::vector<Vec3>& vertices, const std::vector<DirectedEdge>& border,
                    const Plane& plane, int axis);

}  // namespace graspkit::geometry::detail
