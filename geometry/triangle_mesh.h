// The toolkit's mesh: flat arrays of vertices and triangles, the interop type of every module.
//
// CGAL's Surface_mesh is used inside the algorithms that need half-edge connectivity (repair); the public
// interface stays CGAL-free so that code using graspkit compiles in seconds, not minutes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace graspkit::geometry {

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<std::int32_t, 3>;

/// A triangle mesh in metres. Triangles index `vertices`; a closed mesh bounds a volume when its triangles
/// are counter-clockwise seen from outside (outward normals by the right-hand rule).
struct TriangleMesh {
  std::vector<Vec3> vertices;       // #V positions
  std::vector<Triangle> triangles;  // #F vertex indices

  bool empty() const { return triangles.empty(); }
};

/// A triangle with a repeated vertex index: it has no area and takes no part in the topology.
inline bool has_repeated_vertex(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

struct BoundingBox {
  Vec3 min = Vec3::Constant(0.0);
  Vec3 max = Vec3::Constant(0.0);
  Vec3 center() const { return 0.5 * (min + max); }
  double diagonal() const { return (max - min).norm(); }
};

/// Box of the vertices that triangles use (unreferenced vertices do not count). Zero box for an empty mesh.
BoundingBox bounding_box(const TriangleMesh& mesh);

/// Total area of the triangles.
double surface_area(const TriangleMesh& mesh);

/// Merges vertices at exactly the same position (+0 and -0 alike), keeping the first of each in input order;
/// triangles keep their orientation. Returns the number of vertices merged away.
std::size_t weld_by_position(TriangleMesh& mesh);

/// Drops vertices that no triangle uses. Returns their number.
std::size_t remove_unused_vertices(TriangleMesh& mesh);

}  // namespace graspkit::geometry
