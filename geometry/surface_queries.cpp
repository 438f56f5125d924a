#include "surface_queries.h"

#include "../common/error.h"
#include "detail/cgal_kernel.h"
#include "detail/triangle_bvh.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <mutex>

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
  std::vector<Vec3> normals;
  detail::TriangleBvh bvh;  // nearest points, balls and rays (see triangle_bvh.h for why not the CGAL tree)
  BoundingBox box;
  // CGAL's tree and exact inside test, built on first use: most planners never ask whether a point is inside.
  std::once_flag cgal_once;
  SurfaceMesh surface;
  Tree tree;
  std::unique_ptr<Side> side;
  bool closed = false;
  void build_cgal() {
    std::call_once(cgal_once, [this] {
      surface = detail::to_surface_mesh(mesh);
      tree.insert(faces(surface).first, faces(surface).second, surface);
      tree.build();
      closed = CGAL::is_closed(surface);
      if (closed) side = std::make_unique<Side>(tree);
    });
  }
};

SurfaceQueries::SurfaceQueries(TriangleMesh mesh) : impl_(std::make_unique<Impl>()) {
  if (mesh.empty()) throw Error("surface queries need a non-empty mesh");
  for (const Vec3& v : mesh.vertices)
    if (!v.allFinite()) throw Error("surface queries: the mesh has a non-finite vertex");
  for (const Triangle& t : mesh.triangles)
    for (std::int32_t i : t)
      if (i < 0 || std::size_t(i) >= mesh.vertices.size())
        throw Error("surface queries: a triangle index is out of range");
  impl_->mesh = std::move(mesh);
  impl_->normals.reserve(impl_->mesh.triangles.size());
  for (const Triangle& t : impl_->mesh.triangles) {
    const Vec3& a = impl_->mesh.vertices[t[0]];
    const Vec3 n = (impl_->mesh.vertices[t[1]] - a).cross(impl_->mesh.vertices[t[2]] - a);
    const double length = n.norm();
    impl_->normals.push_back(length > 0 ? Vec3(n / length) : Vec3::Zero());
  }
  impl_->bvh.build(impl_->mesh);
  impl_->box = bounding_box(impl_->mesh);
}

SurfaceQueries::~SurfaceQueries() = default;
SurfaceQueries::SurfaceQueries(SurfaceQueries&&) noexcept = default;
SurfaceQueries& SurfaceQueries::operator=(SurfaceQueries&&) noexcept = default;

bool SurfaceQueries::closed() const {
  impl_->build_cgal();
  return impl_->closed;
}
const TriangleMesh& SurfaceQueries::mesh() const { return impl_->mesh; }
const BoundingBox& SurfaceQueries::bounds() const { return impl_->box; }

const Vec3& SurfaceQueries::normal(int t) const { return impl_->normals[t]; }

std::optional<RayHit> SurfaceQueries::first_hit(const Vec3& origin, const Vec3& direction,
                                                double max_t) const {
  const double length = direction.norm();
  if (!(length > 0) || !origin.allFinite() || !direction.allFinite() || !(max_t > 0)) return std::nullopt;
  const Vec3 unit = direction / length;
  const auto [triangle, t] = impl_->bvh.first_hit(origin, unit, max_t);
  if (triangle < 0) return std::nullopt;
  RayHit result;
  result.t = t;
  result.point = origin + t * unit;
  result.triangle = triangle;
  result.normal = impl_->normals[triangle];
  return result;
}

std::optional<double> SurfaceQueries::sphere_cast(const Vec3& center, double radius, const Vec3& direction,
                                                  double max_t) const {
  const double length = direction.norm();
  if (!(length > 0) || !(radius > 0) || !center.allFinite() || !direction.allFinite() || !(max_t >= 0))
    return std::nullopt;
  const auto [triangle, t] = impl_->bvh.first_hit(center, direction / length, max_t, radius);
  if (triangle < 0) return std::nullopt;
  return t;
}

std::optional<std::pair<int, double>> SurfaceQueries::tree_cast(const std::vector<SphereNode>& tree,
                                                                const Eigen::Isometry3d& pose,
                                                                const Vec3& direction, double max_t) const {
  const double length = direction.norm();
  if (!(length > 0) || !direction.allFinite() || !(max_t >= 0)) return std::nullopt;
  const auto [leaf, t] = impl_->bvh.tree_cast(tree, pose, direction / length, max_t);
  if (leaf < 0) return std::nullopt;
  return std::make_pair(leaf, t);
}

ClosestPoint SurfaceQueries::closest(const Vec3& p, int hint) const { return impl_->bvh.closest(p, hint); }

double SurfaceQueries::clearance_bound(const Vec3& center, double radius, double slack, int& hint,
                                       double enough) const {
  const auto [bound, triangle] = impl_->bvh.clearance_bound(center, radius, slack, hint, enough);
  if (triangle >= 0) hint = triangle;
  return bound;
}

bool SurfaceQueries::intersects_ball(const Vec3& center, double radius) const {
  return impl_->bvh.any_within(center, radius);
}

bool SurfaceQueries::contains(const Vec3& p) const {
  // Outside the vertices' box is outside the surface: no ray needed (most asks, for a table under a hand).
  if ((p.array() < impl_->box.min.array()).any() || (p.array() > impl_->box.max.array()).any()) return false;
  impl_->build_cgal();
  return impl_->side && (*impl_->side)(detail::to_point(p)) != CGAL::ON_UNBOUNDED_SIDE;  // none when open
}

double SurfaceQueries::signed_distance(const Vec3& p) const {
  const double d = closest(p).distance;
  return contains(p) ? -d : d;
}

}  // namespace graspkit::geometry
