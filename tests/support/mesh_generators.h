// Meshes with known answers, for tests and benchmarks. All closed and outward unless the name says otherwise.
#pragma once

#include <graspkit/geometry/triangle_mesh.h>

#include <string>

namespace graspkit::testing {

using geometry::TriangleMesh;
using geometry::Vec3;

/// Axis-aligned box [0, a] x [0, b] x [0, c], 12 triangles.
TriangleMesh box(double a, double b, double c);
/// Unit cube [0, 1]^3.
inline TriangleMesh unit_cube() { return box(1, 1, 1); }
/// A UV sphere of radius r about the origin: `rings` latitude bands, `segments` around.
TriangleMesh uv_sphere(double r, int rings, int segments);
/// A prism on a regular `segments`-gon of circumradius r, from z = 0 to z = h.
TriangleMesh cylinder(double r, double h, int segments);
/// A torus about the z axis (genus 1).
TriangleMesh torus(double major, double minor, int rings, int segments);
/// A solid of revolution with a cavity opening upwards (the glass of the paper's Fig. 7), about
/// 4·segments·rings triangles.
TriangleMesh glass(int segments, int rings);

/// A cup with a thin wall: outer radius 40 mm, wall 1.5 mm, 80 mm tall, its floor 2 mm thick.
TriangleMesh thin_cup(int segments);

/// A 22 cm dinner plate 4 mm thick: a flat well 14 cm across, a slope, a flat brim 2.5 cm wide 2 cm up.
TriangleMesh dinner_plate(int segments);

/// The paper's bottle of 80 facets (Table I): 8 segments around, 5 rings, 0.26 m tall.
TriangleMesh paper_bottle();

/// The bytes of a binary STL of the mesh (float coordinates, zero normals), its header starting as given.
std::string binary_stl(const TriangleMesh& mesh, const std::string& header_start = "binary");

/// The mesh moved by t.
TriangleMesh translated(TriangleMesh mesh, const Vec3& t);
/// Every triangle turned over.
TriangleMesh inverted(TriangleMesh mesh);
/// Both meshes in one (indices of the second shifted).
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace graspkit::testing
