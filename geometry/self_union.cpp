// The union of a mesh's overlapping parts (SPEC §13, `repair --resolve-self-intersections`), by winding
// numbers: CGAL's autorefinement cuts every triangle along the others (exactly, each new point rounded once);
// the cut curves split the surface into patches, and a patch bounds the union where the solid does not wind
// around the points just outside it. (CGAL's own autorefine_and_remove_self_intersections keeps a wrong
// handful of triangles of the YCB mug, whose self-intersections are folds rather than overlapping parts.)
#include "mesh_repair.h"

#include "../common/error.h"
#include "detail/cgal_kernel.h"
#include "mesh_validity.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace graspkit::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The generalized winding number of the closed surface about q: the solid angles of its triangles over 4π
// (van Oosterom and Strackee), an integer up to rounding away from the surface.
double winding_number(const TriangleMesh& mesh, const Vec3& q) {
  double sum = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - q, b = mesh.vertices[t[1]] - q, c = mesh.vertices[t[2]] - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2 * std::atan2(numerator, denominator);
  }
  return sum / (4 * kPi);
}

// Patches: triangles connected across edges that exactly two triangles share (the cut curves, where four
// meet, and folds bound them).
std::vector<std::size_t> patches(const TriangleMesh& mesh, std::size_t& count) {
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<std::size_t>> faces_of_edge;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      faces_of_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<std::size_t> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto root = [&](std::size_t f) {
    while (parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for (const auto& [edge, faces] : faces_of_edge)
    if (faces.size() == 2) parent[root(faces[0])] = root(faces[1]);
  std::vector<std::size_t> patch(mesh.triangles.size());
  std::map<std::size_t, std::size_t> number;
  for (std::size_t f = 0; f < patch.size(); ++f)
    patch[f] = number.emplace(root(f), number.size()).first->second;
  count = number.size();
  return patch;
}

}  // namespace

namespace {

// One pass: the union with its new points rounded to doubles, repaired; `left` counts the self-intersecting
// pairs that rounding made.
TriangleMesh unite_once(const TriangleMesh& mesh, std::size_t& left) {
  detail::SurfaceMesh sm = detail::to_surface_mesh(mesh);
  try {
    CGAL::Polygon_mesh_processing::experimental::autorefine(sm);
  } catch (const std::exception& e) {
    throw Error(std::string("the self-intersections could not be resolved: ") + e.what());
  }
  TriangleMesh refined = detail::from_surface_mesh(sm);
  weld_by_position(refined);  // the two sides of a cut curve, one vertex each

  // Each patch's side: the winding number just outside its largest triangles (a majority of up to five, in
  // case one lies within rounding of another surface).
  std::size_t count = 0;
  const std::vector<std::size_t> patch = patches(refined, count);
  std::vector<std::vector<std::size_t>> faces(count);
  for (std::size_t f = 0; f < patch.size(); ++f) faces[patch[f]].push_back(f);
  const auto area2 = [&](std::size_t f) {
    const Triangle& t = refined.triangles[f];
    const auto& p = refined.vertices;
    return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
  };
  const auto box = bounding_box(refined);
  const double offset = 1e-7 * (box.max - box.min).norm();
  std::vector<char> keep(count, 0);
  for (std::size_t c = 0; c < count; ++c) {
    auto& fs = faces[c];
    const std::size_t n = std::min<std::size_t>(5, fs.size());
    std::partial_sort(fs.begin(), fs.begin() + std::ptrdiff_t(n), fs.end(),
                      [&](std::size_t x, std::size_t y) { return area2(x) > area2(y); });
    int outside_empty = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Triangle& t = refined.triangles[fs[i]];
      const auto& p = refined.vertices;
      const Vec3 normal = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).normalized();
      const Vec3 centroid = (p[t[0]] + p[t[1]] + p[t[2]]) / 3;
      outside_empty += std::lround(winding_number(refined, centroid + offset * normal)) == 0 ? 1 : -1;
    }
    keep[c] = outside_empty > 0;
  }
  TriangleMesh out;
  out.vertices = refined.vertices;
  for (std::size_t f = 0; f < refined.triangles.size(); ++f)
    if (keep[patch[f]]) out.triangles.push_back(refined.triangles[f]);
  remove_unused_vertices(out);
  // Where the union touches itself along an edge or at a point, the repair separates the fans.
  RepairReport repaired;
  out = repair_mesh(out, {}, repaired);
  left = count_self_intersections(out);
  return out;
}

}  // namespace

TriangleMesh resolve_self_intersections(const TriangleMesh& mesh, UnionReport& report) {
  report.self_intersecting_pairs = count_self_intersections(mesh);
  if (report.self_intersecting_pairs == 0) return mesh;
  // Rounding the new points can fold a sliver into its neighbour, a crossing the exact cut did not have: the
  // rounded union is cut again, each pass on what the last one rounded, until none is left (each pass leaves
  // far fewer: they lie within rounding of the cut curves).
  constexpr int kPasses = 4;
  TriangleMesh out = mesh;
  for (report.passes = 1; report.passes <= kPasses; ++report.passes) {
    out = unite_once(out, report.self_intersecting_pairs_left);
    if (report.self_intersecting_pairs_left == 0) break;
  }
  if (report.self_intersecting_pairs_left != 0)
    throw Error("the union still has " + std::to_string(report.self_intersecting_pairs_left) +
                " self-intersecting pairs after " + std::to_string(kPasses) +
                " passes of cutting and rounding its new points");
  report.triangles_added =
      out.triangles.size() > mesh.triangles.size() ? out.triangles.size() - mesh.triangles.size() : 0;
  return out;
}

}  // namespace graspkit::geometry
