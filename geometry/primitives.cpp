#include "primitives.h"

#include <cmath>

namespace graspkit::geometry {

TriangleMesh box_mesh(const Vec3& size) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(
        0.5 * Vec3((k & 1 ? 1 : -1) * size.x(), (k & 2 ? 1 : -1) * size.y(), (k & 4 ? 1 : -1) * size.z()));
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TriangleMesh cylinder_mesh(double radius, double length, int sides) {
  TriangleMesh m;
  const double r = radius / std::cos(M_PI / sides);
  for (int s = 0; s < sides; ++s) {
    const double a = 2 * M_PI * s / sides;
    for (const double z : {-0.5 * length, 0.5 * length})
      m.vertices.push_back({r * std::cos(a), r * std::sin(a), z});
  }
  m.vertices.push_back({0, 0, -0.5 * length});
  m.vertices.push_back({0, 0, 0.5 * length});
  const int bottom = 2 * sides, top = bottom + 1;
  for (int s = 0; s < sides; ++s) {
    const int a = 2 * s, b = 2 * ((s + 1) % sides);
    m.triangles.push_back({a, b, a + 1});
    m.triangles.push_back({b, b + 1, a + 1});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({top, a + 1, b + 1});
  }
  return m;
}

TriangleMesh sphere_mesh(double radius, int rings, int sectors) {
  TriangleMesh m;
  const double r = radius / (std::cos(M_PI / rings) * std::cos(M_PI / sectors));
  m.vertices.push_back({0, 0, -r});
  for (int i = 1; i < rings; ++i) {
    const double polar = M_PI * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double a = 2 * M_PI * j / sectors;
      m.vertices.push_back(
          {r * std::sin(polar) * std::cos(a), r * std::sin(polar) * std::sin(a), -r * std::cos(polar)});
    }
  }
  m.vertices.push_back({0, 0, r});
  const int top = int(m.vertices.size()) - 1;
  const auto at = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) {
    m.triangles.push_back({0, at(1, j + 1), at(1, j)});
    m.triangles.push_back({top, at(rings - 1, j), at(rings - 1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
      m.triangles.push_back({at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
    }
  }
  return m;
}

TriangleMesh capsule_mesh(const Vec3& a, const Vec3& b, double radius) {
  TriangleMesh mesh;
  constexpr int kSegments = 16, kRings = 8;  // kRings per hemisphere
  const Vec3 axis = (b - a).norm() > 0 ? Vec3((b - a).normalized()) : Vec3::UnitZ();
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  mesh.vertices.push_back(a - radius * axis);
  for (int ring = 1; ring <= 2 * kRings; ++ring) {
    const int r = ring <= kRings ? ring : ring - 1;  // the equator ring appears twice: once per cap
    const double polar = M_PI * r / (2 * kRings);
    const Vec3 centre = ring <= kRings ? a : b;
    for (int s = 0; s < kSegments; ++s) {
      const double azimuth = 2 * M_PI * s / kSegments;
      mesh.vertices.push_back(centre +
                              radius * (-std::cos(polar) * axis +
                                        std::sin(polar) * (std::cos(azimuth) * u + std::sin(azimuth) * v)));
    }
  }
  mesh.vertices.push_back(b + radius * axis);
  const int rings = 2 * kRings;
  const auto at = [&](int ring, int s) { return 1 + (ring - 1) * kSegments + (s % kSegments); };
  const std::int32_t top = std::int32_t(mesh.vertices.size()) - 1;
  for (int s = 0; s < kSegments; ++s) {
    mesh.triangles.push_back({0, at(1, s + 1), at(1, s)});
    mesh.triangles.push_back({top, at(rings, s), at(rings, s + 1)});
    for (int ring = 1; ring < rings; ++ring) {
      mesh.triangles.push_back({at(ring, s), at(ring, s + 1), at(ring + 1, s + 1)});
      mesh.triangles.push_back({at(ring, s), at(ring + 1, s + 1), at(ring + 1, s)});
    }
  }
  return mesh;
}

}  // namespace graspkit::geometry
