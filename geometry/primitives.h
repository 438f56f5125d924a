// Closed meshes of simple solids, for shapes that descriptions give as primitives (URDF's box, cylinder and
// sphere) and for drawing collision capsules. The cylinder and the sphere circumscribe the true solid, so
// that a mesh standing for a collision shape contains it.
#pragma once

#include "triangle_mesh.h"

namespace graspkit::geometry {

/// A box of edge lengths `size`, centred at the origin, axis-aligned; 12 outward triangles.
TriangleMesh box_mesh(const Vec3& size);
/// A cylinder along z centred at the origin (URDF's), its `sides`-gon circumscribing the circle.
TriangleMesh cylinder_mesh(double radius, double length, int sides = 24);
/// A UV sphere centred at the origin whose faces lie outside the true sphere (vertices pushed out by the
/// worst chord's sag).
TriangleMesh sphere_mesh(double radius, int rings = 8, int sectors = 16);
/// The capsule of segment ab and `radius`: a UV sphere split at its equator and stretched along the axis (16
/// segments, 8 rings per hemisphere).
TriangleMesh capsule_mesh(const Vec3& a, const Vec3& b, double radius);

}  // namespace graspkit::geometry
