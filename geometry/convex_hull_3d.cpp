#include "convex_hull_3d.h"

#include "detail/cgal_kernel.h"

#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <set>

namespace graspkit::geometry {
namespace {

// The hull in an order of its own: vertices sorted by their coordinates, each triangle from its least vertex,
// triangles sorted. CGAL's order follows its memory addresses, which change with what else the process
// allocated (a simulator colliding the hull then rounds differently).
TriangleMesh canonical(const TriangleMesh& hull) {
  std::vector<std::int32_t> order(hull.vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::int32_t(i);
  const auto less = [&](std::int32_t a, std::int32_t b) {
    const Vec3 &p = hull.vertices[a], &q = hull.vertices[b];
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  TriangleMesh out;
  std::vector<std::int32_t> index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    index[order[i]] = std::int32_t(i), out.vertices.push_back(hull.vertices[order[i]]);
  for (const Triangle& t : hull.triangles) {
    Triangle u{index[t[0]], index[t[1]], index[t[2]]};
    std::rotate(u.begin(), std::min_element(u.begin(), u.end()), u.end());
    out.triangles.push_back(u);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

}  // namespace

TriangleMesh convex_hull_3d(const std::vector<Vec3>& points) {
  std::vector<detail::Point> cgal_points;
  cgal_points.reserve(points.size());
  for (const Vec3& p : points) cgal_points.push_back(detail::to_point(p));
  // Points on a hull edge between two others, or off it by a rounding error (a lathed cone's meridian), make
  // faces with no area, and a plane through three collinear points, rounded, is anywhere. Each such middle
  // point goes (the hull shrinks by less than 1e-9 of the edge), then the hull is made again.
  for (;;) {
    if (cgal_points.size() < 4) return {};
    detail::SurfaceMesh hull;
    CGAL::convex_hull_3(cgal_points.begin(), cgal_points.end(), hull);
    // A flat point set gives CGAL's 2D hull as one polygon (or a segment): no volume, no solid.
    if (hull.number_of_faces() < 4) return {};
    std::set<detail::Point> middles;
    for (auto f : hull.faces()) {
      if (hull.degree(f) != 3) return {};
      std::vector<detail::Point> corner;
      for (auto v : hull.vertices_around_face(hull.halfedge(f))) corner.push_back(hull.point(v));
      const Vec3 a = detail::to_vec(corner[0]), b = detail::to_vec(corner[1]), c = detail::to_vec(corner[2]);
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      if ((b - a).cross(c - a).norm() > 2e-9 * longest * longest)
        continue;  // its height > 1e-9 of its length
      // The middle one is opposite the longest edge.
      const double opposite[3] = {(c - b).norm(), (a - c).norm(), (b - a).norm()};
      middles.insert(corner[std::max_element(opposite, opposite + 3) - opposite]);
    }
    if (middles.empty()) return canonical(detail::from_surface_mesh(hull));
    cgal_points.clear();
    for (auto v : hull.vertices())
      if (!middles.count(hull.point(v))) cgal_points.push_back(hull.point(v));
  }
}

}  // namespace graspkit::geometry
