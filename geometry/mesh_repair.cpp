#include "mesh_repair.h"

#include "detail/cgal_kernel.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <iterator>

namespace graspkit::geometry {
namespace PMP = CGAL::Polygon_mesh_processing;
using detail::SurfaceMesh;

namespace {

// The soup made an oriented manifold surface: points are copied where fans meet only at a vertex or where
// more than two triangles share an edge.
SurfaceMesh soup_to_surface(const TriangleMesh& mesh, RepairReport& report) {
  std::vector<detail::Point> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) points.push_back(detail::to_point(p));
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles)
    polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  const std::size_t before = points.size();
  PMP::orient_polygon_soup(points, polygons);
  report.non_manifold_vertices_split = points.size() - before;
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  return sm;
}

std::size_t count_degenerate_faces(const SurfaceMesh& sm) {
  return std::size_t(std::count_if(sm.faces().begin(), sm.faces().end(),
                                   [&](auto f) { return PMP::is_degenerate_triangle_face(f, sm); }));
}

void fill_small_holes(SurfaceMesh& sm, std::size_t max_edges, RepairReport& report) {
  std::vector<SurfaceMesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(sm, std::back_inserter(cycles));
  for (auto h : cycles) {
    std::size_t length = 0;
    for (auto g : CGAL::halfedges_around_face(h, sm)) {
      (void)g;
      ++length;
    }
    if (length > max_edges) {
      ++report.holes_left;
      continue;
    }
    std::vector<SurfaceMesh::Face_index> added;
    PMP::triangulate_hole(sm, h, std::back_inserter(added));
    ++(added.empty() ? report.holes_left : report.holes_filled);
  }
}

std::array<std::uint32_t, 3> face_vertices(const SurfaceMesh& sm, SurfaceMesh::Face_index f) {
  const auto h = sm.halfedge(f);
  return {sm.source(h).idx(), sm.target(h).idx(), sm.target(sm.next(h)).idx()};
}

bool same_cyclic_order(const std::array<std::uint32_t, 3>& a, const std::array<std::uint32_t, 3>& b) {
  for (int shift = 0; shift < 3; ++shift)
    if (a[0] == b[shift] && a[1] == b[(shift + 1) % 3]) return true;
  return false;
}

// orient_to_bound_a_volume takes a component as nested in another (a cavity, turned inward) when one point of
// it lies inside; a component that overlaps another, partly in and partly out (a handle pushed through a
// wall, SPEC §13), is no cavity. Such a component gets back the orientation it had, where that bounded a
// volume on its own. `before` holds every face's vertices as they were.
void keep_overlapping_components_outward(SurfaceMesh& sm,
                                         const std::vector<std::array<std::uint32_t, 3>>& before) {
  auto component = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:graspkit_component").first;
  const std::size_t n = PMP::connected_components(sm, component);
  if (n < 2) {
    sm.remove_property_map(component);
    return;
  }
  // Per component: turned by CGAL, and its signed volume (times 6) as it was.
  std::vector<char> turned(n, 0);
  std::vector<double> volume(n, 0.0);
  std::size_t i = 0;
  for (auto f : sm.faces()) {
    const auto& t = before[i++];
    turned[component[f]] |= !same_cyclic_order(t, face_vertices(sm, f));
    const auto p = [&](int k) { return detail::to_vec(sm.point(SurfaceMesh::Vertex_index(t[k]))); };
    volume[component[f]] += p(0).dot(p(1).cross(p(2)));
  }
  for (std::size_t c = 0; c < n; ++c) {
    if (!turned[c] || !(volume[c] > 0)) continue;
    SurfaceMesh others;  // every other component, to test c's vertices against
    std::vector<SurfaceMesh::Vertex_index> copy(sm.number_of_vertices() + sm.number_of_removed_vertices(),
                                                SurfaceMesh::null_vertex());
    for (auto f : sm.faces()) {
      if (component[f] == c) continue;
      std::array<SurfaceMesh::Vertex_index, 3> v;
      int k = 0;
      for (auto u : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
        if (copy[u.idx()] == SurfaceMesh::null_vertex()) copy[u.idx()] = others.add_vertex(sm.point(u));
        v[k++] = copy[u.idx()];
      }
      others.add_face(v[0], v[1], v[2]);
    }
    const CGAL::Side_of_triangle_mesh<SurfaceMesh, detail::Kernel> inside(others);
    bool partly_out = false;
    for (auto f : sm.faces()) {
      if (component[f] != c) continue;
      for (auto u : CGAL::vertices_around_face(sm.halfedge(f), sm))
        partly_out |= inside(sm.point(u)) == CGAL::ON_UNBOUNDED_SIDE;
      if (partly_out) break;
    }
    if (!partly_out) continue;
    std::vector<SurfaceMesh::Face_index> faces;
    for (auto f : sm.faces())
      if (component[f] == c) faces.push_back(f);
    PMP::reverse_face_orientations(faces, sm);
  }
  sm.remove_property_map(component);
}

}  // namespace

DroppedFaces drop_collapsed_and_duplicate_faces(TriangleMesh& mesh) {
  DroppedFaces dropped;
  // Sort the triangles by their vertex sets (and by index within a set, so that the first one leads).
  std::vector<std::pair<Triangle, std::int32_t>> keyed;
  keyed.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (has_repeated_vertex(t)) {
      ++dropped.collapsed;
      continue;
    }
    Triangle key = t;
    std::sort(key.begin(), key.end());
    keyed.emplace_back(key, std::int32_t(f));
  }
  std::sort(keyed.begin(), keyed.end());
  // 1 keep as is, -1 keep turned over, 0 drop.
  std::vector<std::int8_t> keep(mesh.triangles.size(), 0);
  for (std::size_t i = 0; i < keyed.size();) {
    std::size_t j = i;
    const Triangle& first = mesh.triangles[keyed[i].second];
    int balance = 0;  // copies in the first one's orientation minus copies in the opposite one
    for (; j < keyed.size() && keyed[j].first == keyed[i].first; ++j) {
      const Triangle& t = mesh.triangles[keyed[j].second];
      const bool same = (t[0] == first[0] && t[1] == first[1]) || (t[0] == first[1] && t[1] == first[2]) ||
                        (t[0] == first[2] && t[1] == first[0]);
      balance += same ? 1 : -1;
    }
    keep[keyed[i].second] = std::int8_t(balance > 0 ? 1 : balance < 0 ? -1 : 0);
    dropped.duplicates += j - i - (balance != 0 ? 1 : 0);
    i = j;
  }
  std::vector<Triangle> out;
  out.reserve(keyed.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (keep[f] > 0) out.push_back(t);
    if (keep[f] < 0) out.push_back({t[0], t[2], t[1]});
  }
  mesh.triangles = std::move(out);
  return dropped;
}

TriangleMesh repair_mesh(TriangleMesh mesh, const RepairOptions& options, RepairReport& report) {
  report = RepairReport{};
  report.welded_vertices = weld_by_position(mesh);
  const DroppedFaces dropped = drop_collapsed_and_duplicate_faces(mesh);
  report.collapsed_faces_removed = dropped.collapsed;
  report.duplicate_faces_removed = dropped.duplicates;
  report.unused_vertices_removed = remove_unused_vertices(mesh);
  if (mesh.triangles.empty()) return mesh;

  SurfaceMesh sm = soup_to_surface(mesh, report);
  report.border_edges_stitched = PMP::stitch_borders(sm);

  const std::size_t degenerate_before = count_degenerate_faces(sm);
  PMP::remove_degenerate_faces(sm);
  sm.collect_garbage();
  const std::size_t degenerate_after = count_degenerate_faces(sm);
  report.degenerate_faces_removed = degenerate_before - std::min(degenerate_before, degenerate_after);

  if (options.max_hole_edges > 0) fill_small_holes(sm, options.max_hole_edges, report);

  if (CGAL::is_closed(sm)) {
    std::vector<std::array<std::uint32_t, 3>> before;
    for (auto f : sm.faces()) before.push_back(face_vertices(sm, f));
    PMP::orient_to_bound_a_volume(sm);
    keep_overlapping_components_outward(sm, before);
    std::size_t i = 0;
    for (auto f : sm.faces()) report.reoriented |= !same_cyclic_order(before[i++], face_vertices(sm, f));
  }
  if (options.keep_largest_component) {
    report.components_removed = PMP::keep_largest_connected_components(sm, 1);
    sm.collect_garbage();
  }
  return detail::from_surface_mesh(sm);
}

}  // namespace graspkit::geometry
