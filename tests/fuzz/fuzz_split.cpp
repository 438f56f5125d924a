// libFuzzer target: the plane split on closed meshes whose vertices the input moves onto a coarse lattice, so
// that coincident points, coplanar faces, crossing and overlapping shells (SPEC §13) come up all the time;
// the plane too lies on the lattice, through vertices and along faces. The first byte picks the shape. A
// split must throw graspkit::Error or give two sides whose every directed edge meets its opposite and whose
// volumes add up to the input's.
#include <graspkit/common/error.h>
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/plane_split.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>

namespace {

using graspkit::geometry::TriangleMesh;
using graspkit::geometry::Vec3;

void add_box(TriangleMesh& m) {
  const auto base = std::int32_t(m.vertices.size());
  for (int i = 0; i < 8; ++i) m.vertices.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  static const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({base + q[0], base + q[1], base + q[2]});
    m.triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

void add_tetrahedron(TriangleMesh& m) {
  const auto b = std::int32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  m.triangles.insert(m.triangles.end(),
                     {{b, b + 2, b + 1}, {b, b + 1, b + 3}, {b, b + 3, b + 2}, {b + 1, b + 2, b + 3}});
}

bool balanced(const TriangleMesh& m) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> net;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = t[k], b = t[(k + 1) % 3];
      net[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  return std::all_of(net.begin(), net.end(), [](const auto& e) { return e.second == 0; });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 7) return 0;
  TriangleMesh mesh;
  switch (data[0] % 4) {  // one box, two boxes, a box and a tetrahedron, two tetrahedra
    case 0:
      add_box(mesh);
      break;
    case 1:
      add_box(mesh);
      add_box(mesh);
      break;
    case 2:
      add_box(mesh);
      add_tetrahedron(mesh);
      break;
    default:
      add_tetrahedron(mesh);
      add_tetrahedron(mesh);
      break;
  }
  const auto lattice = [&](std::size_t i) { return double(std::int8_t(data[i])) / 16; };
  graspkit::geometry::Plane plane;
  plane.point = {lattice(1), lattice(2), lattice(3)};
  plane.normal = {lattice(4), lattice(5), lattice(6)};
  std::size_t next = 7;
  for (Vec3& v : mesh.vertices)
    for (int k = 0; k < 3 && next < size; ++k) v[k] += lattice(next++);
  try {
    const auto r = graspkit::geometry::split(mesh, plane);
    const double total = graspkit::geometry::mass_properties(mesh).volume;
    const double sides = graspkit::geometry::mass_properties(r.below.mesh).volume +
                         graspkit::geometry::mass_properties(r.above.mesh).volume;
    const double scale = std::pow(16.0, 3);  // of the lattice's extent
    if (!balanced(r.below.mesh) || !balanced(r.above.mesh) || !(std::abs(sides - total) <= 1e-9 * scale))
      __builtin_trap();
  } catch (const graspkit::Error&) {
  }
  return 0;
}
