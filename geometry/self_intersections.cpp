// Self-intersection test on an indexed triangle list (no half-edge structure needed, so it runs on broken
// input too): CGAL's box-intersection sweep finds candidate pairs, exact predicates decide each.
#include "mesh_validity.h"

#include "detail/cgal_kernel.h"

#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

namespace graspkit::geometry {
namespace {

using detail::Kernel;
using detail::Point;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

// Do triangles s and t meet anywhere but along the vertices and edge they share?
bool meet_improperly(const Triangle& s, const Triangle& t, const std::vector<Point>& p) {
  int shared = 0, s_only[3], t_only[3], ns = 0, nt = 0, common[3];
  for (std::int32_t v : s) {
    if (v == t[0] || v == t[1] || v == t[2])
      common[shared++] = v;
    else
      s_only[ns++] = v;
  }
  for (std::int32_t v : t)
    if (v != s[0] && v != s[1] && v != s[2]) t_only[nt++] = v;
  switch (shared) {
    case 0:
      return CGAL::do_intersect(Kernel::Triangle_3(p[s[0]], p[s[1]], p[s[2]]),
                                Kernel::Triangle_3(p[t[0]], p[t[1]], p[t[2]]));
    case 1: {  // s = (v, a, b), t = (v, c, d): an opposite edge must reach into the other triangle
      const Point& v = p[common[0]];
      return CGAL::do_intersect(Kernel::Segment_3(p[s_only[0]], p[s_only[1]]),
                                Kernel::Triangle_3(v, p[t_only[0]], p[t_only[1]])) ||
             CGAL::do_intersect(Kernel::Segment_3(p[t_only[0]], p[t_only[1]]),
                                Kernel::Triangle_3(v, p[s_only[0]], p[s_only[1]]));
    }
    case 2: {  // folded onto each other: coplanar with both third vertices on the same side of the edge
      const Point &u = p[common[0]], &w = p[common[1]], &a = p[s_only[0]], &b = p[t_only[0]];
      return CGAL::coplanar(u, w, a, b) && CGAL::coplanar_orientation(u, w, a, b) == CGAL::POSITIVE;
    }
    default:
      return true;  // the same triangle twice
  }
}

}  // namespace

std::size_t count_self_intersections(const TriangleMesh& mesh) {
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) points.push_back(detail::to_point(v));
  std::vector<Box> boxes;
  boxes.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (has_repeated_vertex(t)) continue;
    if (CGAL::collinear(points[t[0]], points[t[1]], points[t[2]])) continue;
    boxes.emplace_back(points[t[0]].bbox() + points[t[1]].bbox() + points[t[2]].bbox(), f);
  }
  std::size_t count = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    if (meet_improperly(mesh.triangles[a.info()], mesh.triangles[b.info()], points)) ++count;
  });
  return count;
}

}  // namespace graspkit::geometry
