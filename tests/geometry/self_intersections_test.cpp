// The exact self-intersection test (CGAL's box intersection with exact predicates): overlapping solids are
// found, neighbours that share vertices and edges are not.
#include <graspkit/geometry/mesh_validity.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(SelfIntersections, OverlappingCubesSelfIntersect) {
  const auto r = check_validity(merged(unit_cube(), translated(unit_cube(), Vec3(0.5, 0.5, 0.5))));
  EXPECT_GT(r.self_intersections, 0u);
  EXPECT_FALSE(r.is_solid());
}

TEST(SelfIntersections, TouchingNeighboursAreNoSelfIntersection) {
  // Sharing vertices and edges is what neighbours do; a fine sphere has thousands of such pairs.
  EXPECT_EQ(geometry::count_self_intersections(uv_sphere(1, 40, 80)), 0u);
}

TEST(SelfIntersections, CrossingTrianglesAreOnePairAndDisjointOnesNone) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.2, 0.2, -0.5}, {0.2, 0.2, 0.5}, {0.3, 0.6, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(geometry::count_self_intersections(m), 1u);
  for (int k = 3; k < 6; ++k) m.vertices[k].z() += 2;
  EXPECT_EQ(geometry::count_self_intersections(m), 0u);
}

}  // namespace
}  // namespace graspkit::testing
