#include "cgal_kernel.h"

#include "../../common/error.h"

#include <string>

namespace graspkit::geometry::detail {

SurfaceMesh to_surface_mesh(const TriangleMesh& mesh) {
  SurfaceMesh sm;
  sm.reserve(mesh.vertices.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  for (const Vec3& p : mesh.vertices) sm.add_vertex(to_point(p));
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    using V = SurfaceMesh::Vertex_index;
    if (sm.add_face(V(t[0]), V(t[1]), V(t[2])) == SurfaceMesh::null_face())
      throw Error("triangle " + std::to_string(f) + " breaks manifoldness or orientation; run repair first");
  }
  return sm;
}

TriangleMesh from_surface_mesh(const SurfaceMesh& sm) {
  TriangleMesh mesh;
  std::vector<std::int32_t> index(sm.num_vertices() + sm.number_of_removed_vertices(), -1);
  mesh.vertices.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    index[v.idx()] = std::int32_t(mesh.vertices.size());
    mesh.vertices.push_back(to_vec(sm.point(v)));
  }
  mesh.triangles.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    Triangle t{};
    int k = 0;
    for (auto v : sm.vertices_around_face(sm.halfedge(f))) {
      if (k == 3) throw Error("face " + std::to_string(f.idx()) + " is not a triangle");
      t[k++] = index[v.idx()];
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

}  // namespace graspkit::geometry::detail
