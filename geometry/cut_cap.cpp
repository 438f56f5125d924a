#include "detail/cut_cap.h"

#include "../common/error.h"
#include "detail/cgal_kernel.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <unordered_map>

namespace graspkit::geometry::detail {
namespace {

using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<std::int32_t, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;  // nesting level, -1 unset
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Cut edges never cross in an exact split; were rounding to make two cross, the triangulation must stop rather
// than invent a vertex the sides do not have.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds,
                                                       CGAL::No_constraint_intersection_requiring_constructions_tag>;

// Nesting level of every face: 0 outside, +1 across each constraint. Odd levels are inside the solid.
void mark_nesting(Cdt& cdt) {
  for (auto f : cdt.all_face_handles()) f->info() = -1;
  std::deque<Cdt::Face_handle> next_level{cdt.infinite_face()};
  for (int level = 0; !next_level.empty(); ++level) {
    std::deque<Cdt::Face_handle> queue;
    queue.swap(next_level);
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        (cdt.is_constrained(Cdt::Edge(f, i)) ? next_level : queue).push_back(n);
      }
    }
  }
}

}  // namespace

std::size_t triangulate_cap(const std::vector<Vec3>& vertices,
                            const std::vector<std::pair<std::int32_t, std::int32_t>>& border, int axis,
                            std::vector<Triangle>& triangles) {
  if (border.empty()) return 0;
  // Dropping the dominant coordinate projects onto the plane without arithmetic, so without rounding.
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  // All points at once: CGAL sorts them along a Hilbert curve first, which matters here, since cut points come in
  // loop order and often lie on a common circle (a solid of revolution), the worst order for one-by-one
  // insertion.
  std::vector<std::int32_t> ids;
  ids.reserve(2 * border.size());
  for (const auto& [a, b] : border) {
    ids.push_back(a);
    ids.push_back(b);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::pair<Kernel::Point_2, std::int32_t>> points;
  points.reserve(ids.size());
  for (std::int32_t i : ids) points.emplace_back(Kernel::Point_2(vertices[i][u], vertices[i][v]), i);
  Cdt cdt;
  cdt.insert(points.begin(), points.end());
  if (cdt.number_of_vertices() != points.size())
    throw Error("two cut vertices coincide in the plane (a pinched or self-touching mesh); repair it first");
  std::unordered_map<std::int32_t, Cdt::Vertex_handle> handle;
  handle.reserve(points.size());
  for (auto vh : cdt.finite_vertex_handles()) handle.emplace(vh->info(), vh);
  try {
    for (const auto& [a, b] : border) cdt.insert_constraint(handle.at(a), handle.at(b));
  } catch (const CGAL::Failure_exception&) {
    throw Error("the cut's edges cross in the plane (a self-intersecting mesh?); repair it first");
  }
  mark_nesting(cdt);

  // The cap runs against the side's border: find on which orientation the inside faces do that.
  const auto& [a0, b0] = border.front();
  bool reverse = false;
  for (auto f : cdt.finite_face_handles()) {
    if (f->info() % 2 == 0) continue;
    for (int i = 0; i < 3; ++i)
      if (f->vertex(i)->info() == a0 && f->vertex(cdt.ccw(i))->info() == b0) reverse = true;
  }
  std::size_t added = 0;
  for (auto f : cdt.finite_face_handles()) {
    if (f->info() % 2 == 0) continue;
    const std::int32_t p = f->vertex(0)->info(), q = f->vertex(1)->info(), r = f->vertex(2)->info();
    triangles.push_back(reverse ? Triangle{p, r, q} : Triangle{p, q, r});
    ++added;
  }
  return added;
}

}  // namespace graspkit::geometry::detail
