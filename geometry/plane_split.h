// Exact plane split of a closed mesh into two closed meshes, the cut polygons triangulated as caps shared by
// both sides (paper §IV, the SPLIT step of Algorithm 2).
#pragma once

#include "triangle_mesh.h"

#include <cstdint>
#include <vector>

namespace graspkit::geometry {

/// The plane {x : normal · (x − point) = 0}, taken exactly as these doubles state it; the normal need not be
/// unit length.
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
};

/// One side of a cut: a closed mesh when the input was closed, and for each triangle the input triangle it
/// lies in, or -1 for the cap.
struct SplitSide {
  TriangleMesh mesh;
  std::vector<std::int32_t> source_triangle;
  std::size_t cap_triangles = 0;
};

struct SplitResult {
  SplitSide below;               // normal · (x − point) < 0
  SplitSide above;               // normal · (x − point) > 0
  std::size_t cut_vertices = 0;  // new vertices where edges cross the plane (shared by both sides)
};

/// Splits a closed, oriented mesh by a plane.
///
/// The side of every vertex is decided exactly (CGAL's Mpzf where doubles cannot tell). Vertices exactly on
/// the plane belong to both sides, so a plane through vertices, edges or whole faces makes no slivers; an
/// edge that crosses it gets one new vertex, shared by both sides, so their volumes add up to the input's. A
/// crossing within 1e-9 of the edge's length from an endpoint makes that endpoint an on-plane vertex instead
/// (the cap passes through it, off the plane by as little). Faces lying in the plane go to the side their
/// solid is on. Where a saddle vertex lies exactly on the plane, the wedges of one side truly meet at that
/// point: the side keeps it as one vertex (closed and edge-manifold, but not vertex-manifold there).
///
/// The cut polygons — several loops, nested ones (an annulus), and for solids that overlap without being
/// united (a handle through a wall, SPEC §13) loops that cross — are triangulated in the plane, each region
/// as often as the solid winds around it, and added to both sides with opposite orientations: every directed
/// edge of a side meets its opposite as often as it occurs, and each side's signed volume is the
/// winding-number volume of the solid on its side. Crossings of the loops become new cut vertices (exact,
/// rounded once); cut vertices at one point of the plane are welded. Where the loops meet and the mesh is
/// several shells (separate components), each shell is cut and capped on its own and a side holds their
/// pieces: an edge-manifold input gives edge-manifold sides; the winding-number cap remains for a shell whose
/// own loops cross. A plane that misses the mesh leaves one side empty.
///
/// Throws graspkit::Error when the cut's boundary does not close (the mesh is not closed).
SplitResult split(const TriangleMesh& mesh, const Plane& plane);

}  // namespace graspkit::geometry
