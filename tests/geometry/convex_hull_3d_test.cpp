// The 3D convex hull: a closed outward mesh of the extreme points, convex to rounding (no face through three
// nearly collinear points), the same mesh whatever the order of its input, and empty for what spans no
// volume.
#include <graspkit/geometry/convex_hull_3d.h>
#include <graspkit/geometry/mass_properties.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace graspkit::testing {
namespace {

using geometry::convex_hull_3d;

double highest_above_a_face(const TriangleMesh& hull) {
  double worst = -1;
  for (const auto& t : hull.triangles) {
    const Vec3 &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    for (const Vec3& v : hull.vertices) worst = std::max(worst, n.dot(v - a));
  }
  return worst;
}

TEST(ConvexHull3d, ACubesCornersAmongInnerPointsMakeTheCube) {
  std::vector<Vec3> points = unit_cube().vertices;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> inside(0.1, 0.9);
  for (int i = 0; i < 200; ++i) points.push_back({inside(random), inside(random), inside(random)});
  const TriangleMesh hull = convex_hull_3d(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  EXPECT_TRUE(is_closed_solid(hull));
  EXPECT_NEAR(geometry::mass_properties(hull).volume, 1.0, 1e-15);
}

TEST(ConvexHull3d, PointsAlongAConesMeridiansMakeNoFlatFaces) {
  // A lathed glass: its rings' points lie on straight meridians, some off them by a rounding error only.
  const TriangleMesh g = glass(32, 8);
  const TriangleMesh hull = convex_hull_3d(g.vertices);
  ASSERT_FALSE(hull.empty());
  EXPECT_TRUE(is_closed_solid(hull));
  EXPECT_LE(highest_above_a_face(hull), 1e-15);
}

TEST(ConvexHull3d, TheSameMeshWhateverTheInputOrder) {
  std::vector<Vec3> points = uv_sphere(0.1, 8, 12).vertices;
  const TriangleMesh first = convex_hull_3d(points);
  std::mt19937 random(5);
  std::shuffle(points.begin(), points.end(), random);
  const TriangleMesh again = convex_hull_3d(points);
  EXPECT_EQ(first.vertices, again.vertices);
  EXPECT_EQ(first.triangles, again.triangles);
}

TEST(ConvexHull3d, WhatSpansNoVolumeHasNoHull) {
  EXPECT_TRUE(convex_hull_3d({}).empty());
  EXPECT_TRUE(convex_hull_3d({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).empty());
  EXPECT_TRUE(convex_hull_3d({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}}).empty());
}

}  // namespace
}  // namespace graspkit::testing
