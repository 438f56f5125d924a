#include "cut_cap.h"

#include "../../common/error.h"
#include "cgal_kernel.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace graspkit::geometry::detail {
namespace {

struct VertexId {
  std::int32_t id = -1;  // the side's vertex; -1 for a crossing until it is numbered
};

template <class K>
using Tds = CGAL::Triangulation_data_structure_2<
    CGAL::Triangulation_vertex_base_with_info_2<VertexId, K>,
    CGAL::Constrained_triangulation_face_base_2<
        K, CGAL::Triangulation_face_base_with_info_2<int, K>>>;  // winding

// Clean sections (every cut of a solid without overlaps): the cut's own vertices only, and a constraint that
// would need a new vertex throws rather than rounding one the side does not have.
using SimpleCdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds<Kernel>,
                                               CGAL::No_constraint_intersection_requiring_constructions_tag>;
// Loops that cross, touch or overlap (overlapping solids): crossings constructed exactly, and the constraint
// hierarchy keeps, for every border edge, the vertices it now passes through.
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactCdt = CGAL::Constrained_triangulation_plus_2<
    CGAL::Constrained_Delaunay_triangulation_2<ExactKernel, Tds<ExactKernel>, CGAL::Exact_intersections_tag>>;

std::uint64_t key(std::int32_t a, std::int32_t b) {
  return std::uint64_t(std::uint32_t(a)) << 32 | std::uint32_t(b);
}

// How often the border runs along each directed edge of the triangulation.
using EdgeCount = std::unordered_map<std::uint64_t, int>;

// Winding numbers by a walk from the infinite face (0): a face lies left of its edges p→q, so stepping across
// one to the face on its right lowers the winding number by the border's net count along p→q. Each face of
// winding number w goes into the cap |w| times, turned against the border (which the side's faces run along).
template <class Cdt>
void wind(Cdt& cdt, const EdgeCount& count, Cap& cap) {
  std::vector<Triangle>& triangles = cap.triangles;
  const auto times = [&](std::int32_t p, std::int32_t q) {
    const auto it = count.find(key(p, q));
    return it == count.end() ? 0 : it->second;
  };
  // Points all on a line (a section of no area: a cut through an edge of a degenerate solid) make no faces
  // and a one-dimensional triangulation whose "faces" have no neighbours to walk: nothing to fill.
  if (cdt.dimension() < 2) return;
  constexpr int kUnset = std::numeric_limits<int>::min();
  for (auto f : cdt.all_face_handles()) f->info() = kUnset;
  std::vector<typename Cdt::Face_handle> stack{cdt.infinite_face()};
  cdt.infinite_face()->info() = 0;
  while (!stack.empty()) {
    const auto f = stack.back();
    stack.pop_back();
    for (int i = 0; i < 3; ++i) {
      const auto n = f->neighbor(i);
      if (n->info() != kUnset) continue;
      n->info() = f->info();
      if (f->is_constrained(i)) {
        const std::int32_t p = f->vertex(cdt.ccw(i))->info().id, q = f->vertex(cdt.cw(i))->info().id;
        n->info() -= times(p, q) - times(q, p);
      }
      stack.push_back(n);
    }
  }
  for (auto f : cdt.finite_face_handles()) {
    const std::int32_t p = f->vertex(0)->info().id, q = f->vertex(1)->info().id, r = f->vertex(2)->info().id;
    cap.covered_twice = cap.covered_twice || f->info() > 1 || f->info() < 0;
    for (int k = 0; k < std::abs(f->info()); ++k)
      triangles.push_back(f->info() > 0 ? Triangle{p, r, q} : Triangle{p, q, r});
  }
}

// The common case, without new vertices. False when the section needs them (crossing or overlapping edges,
// coincident points) or has an edge through another cut vertex.
bool simple_cap(const std::vector<Vec3>& vertices, const std::vector<DirectedEdge>& border, int u, int v,
                Cap& cap) {
  // All points at once: CGAL sorts them along a Hilbert curve first, which matters here, since cut points
  // come in loop order and often lie on a common circle (a solid of revolution), the worst order for
  // one-by-one insertion.
  std::vector<std::int32_t> ids;
  ids.reserve(2 * border.size());
  for (const auto& [a, b] : border) {
    ids.push_back(a);
    ids.push_back(b);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::pair<Kernel::Point_2, VertexId>> points;
  points.reserve(ids.size());
  for (std::int32_t i : ids)
    points.emplace_back(Kernel::Point_2(vertices[i][u], vertices[i][v]), VertexId{i});
  SimpleCdt cdt;
  cdt.insert(points.begin(), points.end());
  if (cdt.number_of_vertices() != points.size()) return false;
  std::unordered_map<std::int32_t, SimpleCdt::Vertex_handle> handle;
  handle.reserve(points.size());
  for (auto vh : cdt.finite_vertex_handles()) handle.emplace(vh->info().id, vh);
  EdgeCount count;
  std::size_t pairs = 0;  // distinct undirected edges of the border
  for (const auto& [a, b] : border) {
    if (count[key(a, b)]++ == 0 && !count.count(key(b, a))) ++pairs;
    try {
      cdt.insert_constraint(handle.at(a), handle.at(b));
    } catch (const SimpleCdt::Intersection_of_constraints_exception&) {
      return false;
    }
  }
  // Every constrained edge must be a border edge, one for one (an edge through another cut vertex is two).
  std::size_t constrained = 0;
  for (auto e : cdt.constrained_edges()) {
    const std::int32_t p = e.first->vertex(cdt.ccw(e.second))->info().id;
    const std::int32_t q = e.first->vertex(cdt.cw(e.second))->info().id;
    if (!count.count(key(p, q)) && !count.count(key(q, p))) return false;
    ++constrained;
  }
  if (constrained != pairs) return false;
  wind(cdt, count, cap);
  return true;
}

void exact_cap(const std::vector<Vec3>& vertices, const std::vector<DirectedEdge>& border, const Plane& plane,
               int axis, Cap& cap) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::int32_t> ids;
  for (const auto& [a, b] : border) {
    ids.push_back(a);
    ids.push_back(b);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<ExactKernel::Point_2> points;
  points.reserve(ids.size());
  for (std::int32_t i : ids) points.emplace_back(vertices[i][u], vertices[i][v]);
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  CGAL::spatial_sort(
      order.begin(), order.end(),
      CGAL::Spatial_sort_traits_adapter_2<ExactKernel,
                                          CGAL::Pointer_property_map<ExactKernel::Point_2>::type>(
          CGAL::make_property_map(points)));

  ExactCdt cdt;
  std::unordered_map<std::int32_t, ExactCdt::Vertex_handle> handle;
  ExactCdt::Vertex_handle hint;
  for (std::size_t k : order) {
    hint = cdt.insert(points[k], hint == ExactCdt::Vertex_handle() ? ExactCdt::Face_handle() : hint->face());
    if (hint->info().id < 0)
      hint->info().id = ids[k];
    else
      cap.merged.emplace_back(ids[k], hint->info().id);  // the same point of the plane: one vertex
    handle.emplace(ids[k], hint);
  }
  std::sort(cap.merged.begin(), cap.merged.end());

  // The border's net count along each undirected edge of merged vertices, as constraints a→b of n > 0 times.
  std::unordered_map<std::uint64_t, int> net;
  for (const auto& [a0, b0] : border) {
    const std::int32_t a = handle.at(a0)->info().id, b = handle.at(b0)->info().id;
    if (a != b) net[a < b ? key(a, b) : key(b, a)] += a < b ? 1 : -1;
  }
  struct Constraint {
    std::int32_t a, b;
    int times;
    ExactCdt::Constraint_id id;
  };
  std::vector<Constraint> constraints;
  for (const auto& [k, n] : net) {
    const auto lo = std::int32_t(k >> 32), hi = std::int32_t(k & 0xffffffffu);
    if (n != 0) constraints.push_back({n > 0 ? lo : hi, n > 0 ? hi : lo, std::abs(n), {}});
  }
  std::sort(constraints.begin(), constraints.end(),
            [](const Constraint& x, const Constraint& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  for (Constraint& c : constraints) c.id = cdt.insert_constraint(handle.at(c.a), handle.at(c.b));

  // The crossings, numbered after the side's vertices, on the plane (their rounding is the only one).
  const auto first_new = std::int32_t(vertices.size());
  for (auto vh : cdt.finite_vertex_handles()) {
    if (vh->info().id >= 0) continue;
    vh->info().id = first_new + std::int32_t(cap.new_vertices.size());
    Vec3 x;
    x[u] = CGAL::to_double(vh->point().x());
    x[v] = CGAL::to_double(vh->point().y());
    x[axis] = plane.point[axis] -
              (plane.normal[u] * (x[u] - plane.point[u]) + plane.normal[v] * (x[v] - plane.point[v])) /
                  plane.normal[axis];
    cap.new_vertices.push_back(x);
  }
  EdgeCount count;
  for (const Constraint& c : constraints) {
    std::vector<std::int32_t> path;
    for (auto vh : cdt.vertices_in_constraint(c.id)) path.push_back(vh->info().id);
    if (path.front() != c.a) std::reverse(path.begin(), path.end());
    for (std::size_t k = 0; k + 1 < path.size(); ++k) count[key(path[k], path[k + 1])] += c.times;
    if (path.size() > 2) cap.subdivided.push_back({{c.a, c.b}, {path.begin() + 1, path.end() - 1}});
  }
  wind(cdt, count, cap);
}

}  // namespace

Cap triangulate_cap(const std::vector<Vec3>& vertices, const std::vector<DirectedEdge>& border,
                    const Plane& plane, int axis) {
  Cap cap;
  if (border.empty()) return cap;
  // Dropping the dominant coordinate projects onto the plane without arithmetic, so without rounding.
  if (simple_cap(vertices, border, (axis + 1) % 3, (axis + 2) % 3, cap)) return cap;
  cap.triangles.clear();
  cap.loops_meet = true;
  try {
    exact_cap(vertices, border, plane, axis, cap);
  } catch (const std::exception& e) {  // CGAL's own failures: not expected with exact constructions
    throw Error(std::string("the cut's section could not be triangulated: ") + e.what());
  }
  return cap;
}

}  // namespace graspkit::geometry::detail
