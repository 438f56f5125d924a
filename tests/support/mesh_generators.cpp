#include "mesh_generators.h"

#include <algorithm>
#include <cmath>

namespace graspkit::testing {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Quad a b c d, counter-clockwise seen from outside.
void add_quad(TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

// Closed solid of revolution about z: profile (r, z) points from the bottom pole to the top, each r > 0,
// capped by fans at both ends.
TriangleMesh revolve(const std::vector<std::pair<double, double>>& profile, int segments) {
  TriangleMesh m;
  const int rings = int(profile.size());
  m.vertices.push_back({0, 0, profile.front().second});
  m.vertices.push_back({0, 0, profile.back().second});
  for (const auto& [r, z] : profile)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * kPi * s / segments;
      m.vertices.push_back({r * std::cos(a), r * std::sin(a), z});
    }
  auto at = [&](int ring, int s) { return 2 + ring * segments + (s % segments); };
  for (int i = 0; i + 1 < rings; ++i)
    for (int s = 0; s < segments; ++s) add_quad(m, at(i, s), at(i, s + 1), at(i + 1, s + 1), at(i + 1, s));
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, at(0, s + 1), at(0, s)});
    m.triangles.push_back({1, at(rings - 1, s), at(rings - 1, s + 1)});
  }
  return m;
}

}  // namespace

TriangleMesh box(double a, double b, double c) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.push_back({i & 1 ? a : 0, i & 2 ? b : 0, i & 4 ? c : 0});
  add_quad(m, 0, 2, 3, 1);  // z = 0
  add_quad(m, 4, 5, 7, 6);  // z = c
  add_quad(m, 0, 1, 5, 4);  // y = 0
  add_quad(m, 2, 6, 7, 3);  // y = b
  add_quad(m, 0, 4, 6, 2);  // x = 0
  add_quad(m, 1, 3, 7, 5);  // x = a
  return m;
}

TriangleMesh uv_sphere(double r, int rings, int segments) {
  std::vector<std::pair<double, double>> profile;
  for (int i = 1; i < rings; ++i) {
    const double phi = kPi * i / rings;
    profile.emplace_back(r * std::sin(phi), -r * std::cos(phi));
  }
  TriangleMesh m = revolve(profile, segments);
  m.vertices[0] = {0, 0, -r};
  m.vertices[1] = {0, 0, r};
  return m;
}

TriangleMesh cylinder(double r, double h, int segments) { return revolve({{r, 0.0}, {r, h}}, segments); }

TriangleMesh torus(double major, double minor, int rings, int segments) {
  TriangleMesh m;
  for (int i = 0; i < rings; ++i)
    for (int s = 0; s < segments; ++s) {
      const double u = 2 * kPi * i / rings, v = 2 * kPi * s / segments;
      const double rho = major + minor * std::cos(v);
      m.vertices.push_back({rho * std::cos(u), rho * std::sin(u), minor * std::sin(v)});
    }
  auto at = [&](int i, int s) { return (i % rings) * segments + (s % segments); };
  for (int i = 0; i < rings; ++i)
    for (int s = 0; s < segments; ++s) add_quad(m, at(i, s), at(i + 1, s), at(i + 1, s + 1), at(i, s + 1));
  return m;
}

TriangleMesh glass(int segments, int rings) {
  // Outer wall up from the foot, then the inner wall down to the cavity floor (as in the checks' mkglass).
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= rings; ++i) {
    const double t = double(i) / rings;
    profile.emplace_back(0.03 + 0.01 * t, 0.12 * t);
  }
  for (int i = 0; i <= rings; ++i) {
    const double t = double(i) / rings;
    profile.emplace_back(0.037 - 0.0063 * t, 0.12 - 0.11 * t);
  }
  return revolve(profile, segments);
}

TriangleMesh thin_cup(int segments) {
  return revolve({{0.04, 0.0}, {0.04, 0.08}, {0.0385, 0.08}, {0.0385, 0.002}}, segments);
}

TriangleMesh dinner_plate(int segments) {
  return revolve({{0.07, 0.0}, {0.085, 0.016}, {0.11, 0.016}, {0.11, 0.02}, {0.084, 0.02}, {0.068, 0.004}},
                 segments);
}

std::string binary_stl(const TriangleMesh& mesh, const std::string& header_start) {
  std::string bytes(80, '\0');
  bytes.replace(0, std::min<std::size_t>(80, header_start.size()), header_start.substr(0, 80));
  const auto n = std::uint32_t(mesh.triangles.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : mesh.triangles) {
    float record[12] = {};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) record[3 + 3 * k + d] = float(mesh.vertices[t[k]][d]);
    bytes.append(reinterpret_cast<const char*>(record), sizeof record);
    bytes.append(2, '\0');
  }
  return bytes;
}

TriangleMesh paper_bottle() {
  return revolve({{0.035, 0.0}, {0.035, 0.16}, {0.03, 0.19}, {0.013, 0.22}, {0.013, 0.26}}, 8);
}

TriangleMesh translated(TriangleMesh mesh, const Vec3& t) {
  for (Vec3& v : mesh.vertices) v += t;
  return mesh;
}

TriangleMesh inverted(TriangleMesh mesh) {
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh m = a;
  const auto offset = std::int32_t(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return m;
}

}  // namespace graspkit::testing
