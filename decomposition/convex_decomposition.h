// Approximate convex decomposition (SPEC §15): convex parts that hold every point of a solid's surface, each
// part's surface within a concavity bound of the solid's surface, for a physics engine that collides convex
// pieces.
//
// A part is the hull of a patch of the surface and of the same patch moved inwards by 0.3 of the bound: a
// slab that follows the surface, or, where a wall is thin, the wall whole through its thickness. The
// surface is first parted into small leaves (a grid's cells, each cut by planes until its slab lies within
// the bound); parts then grow from them one after the other, each taking every neighbouring leaf (sharing a
// vertex, or across the wall) that keeps its hull within the bound, so a ring is cut the way a saw would,
// each part as wide as the bound allows; parts that can still be joined are, and above the part limit the
// least-straying joins are made whatever they stray. A solid decomposition cannot meet such a bound: a cut
// through thick material puts the cut face inside the solid, half the thickness from any surface. So a
// hollow mug stays hollow and a solid bottle becomes a shell: what a hand touches, as a simulator collides
// it; the object's mass and inertia come from the solid itself.
#pragma once

#include "../geometry/triangle_mesh.h"

#include <limits>
#include <vector>

namespace graspkit {
class ParallelFor;
}  // namespace graspkit

namespace graspkit::geometry {
class SurfaceQueries;
}  // namespace graspkit::geometry

namespace graspkit::decomposition {

struct ConvexDecompositionOptions {
  double max_concavity = 0;  // metres; 0: 1% of the bounding-box diagonal
  int max_parts = 64;
  /// Threads, the caller's included (0: one per core), or a pool the caller keeps (then `threads` is
  /// ignored). The parts are the same for any number.
  int threads = 0;
  ParallelFor* pool = nullptr;
};

struct ConvexPart {
  geometry::TriangleMesh hull;  // closed, outward, convex
  /// An upper bound of the largest distance from a point of the hull's surface to the solid's surface
  /// (surface_deviation with a tolerance of 2% of the bound; within the bound, the bound may be all it says).
  double concavity = 0;
  std::vector<std::int32_t> triangles;  // the solid's triangles whose points it holds
};

struct ConvexDecomposition {
  std::vector<ConvexPart> parts;
  double max_concavity = 0;  // the largest of the parts'
  double bound = 0;  // what the parts were cut to: max_concavity ≤ bound unless max_parts stopped it
};

/// Every point of `solid`'s surface lies in some part. Throws graspkit::Error when `solid` is not a closed
/// solid with a positive volume.
ConvexDecomposition convex_decomposition(const geometry::TriangleMesh& solid,
                                         const ConvexDecompositionOptions& options = {});

/// How far the points of `surface` stray from the surface of `reference`.
struct SurfaceDeviation {
  double upper = 0;  // no point of `surface` is farther than this
  geometry::Vec3 deepest =
      geometry::Vec3::Zero();  // the farthest point found: at least upper − tolerance away
  geometry::Vec3 normal = geometry::Vec3::UnitZ();  // of the triangle of `surface` it lies in
  geometry::Vec3 nearest = geometry::Vec3::Zero();  // the point of `reference` nearest to it
  double found = 0;                                 // the distance of the farthest point found
};

/// The largest distance from a point of `surface` to `reference`'s surface, as an upper bound: each triangle
/// is subdivided only while it may hold a point farther than the farthest found (the distance is 1-Lipschitz,
/// so a triangle's points are within its circumradius of its centroid's distance). The bound is within
/// `tolerance` of the farthest point found, plus 10% of its distance (far from the reference less precision
/// is asked), or at most `enough` when that is all the caller needs to know.
/// Once a point farther than `give_up` is found it stops: `upper` then only says the deviation exceeds it.
SurfaceDeviation surface_deviation(const geometry::TriangleMesh& surface,
                                   const geometry::SurfaceQueries& reference, double tolerance,
                                   double enough = 0,
                                   double give_up = std::numeric_limits<double>::infinity());

}  // namespace graspkit::decomposition
