#include "surface_queries.h"

#include "../common/error.h"
#include "detail/cgal_kernel.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Intersections_3/Bbox_3_Sphere_3.h>
#include <CGAL/Intersections_3/Sphere_3_Triangle_3.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>

namespace graspkit::geometry {
namespace {

using detail::Kernel;
using detail::SurfaceMesh;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel, CGAL::Default, Tree>;

}  // namespace

struct SurfaceQueries::Impl {
  TriangleMesh mesh;
  SurfaceMesh surface;
  std::vector<Vec3> normals;
  Tree tree;
  std::unique_ptr<Side> side;
  bool closed = false;
};

SurfaceQueries::SurfaceQueries(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.empty()) throw Error("surface queries need a non-empty mesh");
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw Error("surface queries: the mesh has a non-finite vertex");
  impl_->mesh = std::move(mesh);
  // Face i of the Surface_mesh is triangle i: to_surface_mesh adds them in order.
  impl_->surface = detail::to_surface_mesh(impl_->mesh);
  if (impl_->surface.number_of_faces() != impl_->mesh.triangles.size())
    throw Error("surface queries: the mesh is not a valid polygon mesh (repair it first)");
  impl_->normals.reserve(impl_->mesh.triangles.size());
  for (const Triangle& t : impl_->mesh.triangles) {
    const Vec3& a = impl_->mesh.vertices[t[0]];
    const Vec3 n = (impl_->mesh.vertices[t[1]] - a).cross(impl_->mesh.vertices[t[2]] - a);
    const double length = n.norm();
    impl_->normals.push_back(length > 0 ? Vec3(n / length) : Vec3::Zero());
  }
  impl_->tree.insert(faces(impl_->surface).first, faces(impl_->surface).second, impl_->surface);
  impl_->tree.build();
  impl_->tree.accelerate_distance_queries();
  impl_->closed = CGAL::is_closed(impl_->surface);
  if (impl_->closed) impl_->side = std::make_unique<Side>(impl_->tree);
}

SurfaceQueries::~SurfaceQueries() = default;
SurfaceQueries::SurfaceQueries(SurfaceQueries&&) noexcept = default;
SurfaceQueries& SurfaceQueries::operator=(SurfaceQueries&&) noexcept = default;

const TriangleMesh& SurfaceQueries::mesh() const { return impl_->mesh; }
bool SurfaceQueries::closed() const { return impl_->closed; }
const Vec3& SurfaceQueries::normal(int t) const { return impl_->normals[t]; }

std::optional<RayHit> SurfaceQueries::first_hit(const Vec3& origin, const Vec3& direction, double max_t) const {
  const double length = direction.norm();
  if (!(length > 0) || !origin.allFinite() || !direction.allFinite()) return std::nullopt;
  const Vec3 unit = direction / length;
  const Kernel::Ray_3 ray(detail::to_point(origin), Kernel::Vector_3(unit.x(), unit.y(), unit.z()));
  const auto hit = impl_->tree.first_intersection(ray);
  if (!hit) return std::nullopt;
  const Kernel::Point_3* p = boost::get<Kernel::Point_3>(&hit->first);
  if (!p) return std::nullopt;  // the ray runs inside a triangle's plane: no transversal hit
  RayHit result;
  result.point = detail::to_vec(*p);
  result.t = (result.point - origin).dot(unit);
  if (!(result.t > 0) || result.t > max_t) return std::nullopt;
  result.triangle = int(hit->second);
  result.normal = impl_->normals[result.triangle];
  return result;
}

bool SurfaceQueries::segment_hits(const Vec3& a, const Vec3& b) const {
  return impl_->tree.do_intersect(Kernel::Segment_3(detail::to_point(a), detail::to_point(b)));
}

ClosestPoint SurfaceQueries::closest(const Vec3& p) const {
  const auto [point, face] = impl_->tree.closest_point_and_primitive(detail::to_point(p));
  ClosestPoint result;
  result.point = detail::to_vec(point);
  result.distance = (result.point - p).norm();
  result.triangle = int(face);
  return result;
}

bool SurfaceQueries::intersects_ball(const Vec3& center, double radius) const {
  if (!(radius > 0)) return false;
  return impl_->tree.do_intersect(Kernel::Sphere_3(detail::to_point(center), radius * radius));
}

bool SurfaceQueries::contains(const Vec3& p) const {
  return impl_->side && (*impl_->side)(detail::to_point(p)) != CGAL::ON_UNBOUNDED_SIDE;
}

double SurfaceQueries::signed_distance(const Vec3& p) const {
  const double d = closest(p).distance;
  return contains(p) ? -d : d;
}

}  // namespace graspkit::geometry
