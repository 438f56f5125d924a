// The convex hull of a point set in 3D (CGAL's quickhull, exact predicates): the collision shape of a convex
// part (decomposition/convex_decomposition.h) and what a physics engine collides.
#pragma once

#include "triangle_mesh.h"

#include <vector>

namespace graspkit::geometry {

/// The hull as a closed, outward triangle mesh whose vertices are input points. Empty when the points span no
/// volume (fewer than four, or all on one plane).
TriangleMesh convex_hull_3d(const std::vector<Vec3>& points);

}  // namespace graspkit::geometry
