// The one kernel policy of graspkit, stated once: filtered exact predicates on double coordinates (Epick).
// Every side, orientation and inside/outside decision goes through it; constructions are rounded doubles and,
// where two results must agree (the two sides of a cut), computed once and shared. Include from .cpp files
// only.
#pragma once

#include "../triangle_mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace graspkit::geometry::detail {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

inline Point to_point(const Vec3& p) { return Point(p.x(), p.y(), p.z()); }
inline Vec3 to_vec(const Point& p) { return Vec3(p.x(), p.y(), p.z()); }

/// The mesh as a CGAL Surface_mesh (it must be a valid polygon mesh: manifold, oriented), and back.
SurfaceMesh to_surface_mesh(const TriangleMesh& mesh);
TriangleMesh from_surface_mesh(const SurfaceMesh& sm);

}  // namespace graspkit::geometry::detail
