// The mesh type's helpers: bounding box, surface area, welding coincident vertices and dropping unused ones.
#include <graspkit/geometry/triangle_mesh.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

TEST(TriangleMesh, BoundingBoxAndArea) {
  const TriangleMesh m = translated(box(1, 2, 3), Vec3(-1, 0, 1));
  const geometry::BoundingBox b = geometry::bounding_box(m);
  EXPECT_EQ(b.min, Vec3(-1, 0, 1));
  EXPECT_EQ(b.max, Vec3(0, 2, 4));
  EXPECT_EQ(b.center(), Vec3(-0.5, 1, 2.5));
  EXPECT_DOUBLE_EQ(b.diagonal(), std::sqrt(14.0));
  EXPECT_NEAR(geometry::surface_area(m), 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
  EXPECT_EQ(geometry::surface_area(TriangleMesh{}), 0);
}

TEST(TriangleMesh, WeldingAndUnusedVertices) {
  // A cube whose triangles each have their own three corners (a binary STL).
  const TriangleMesh cube = unit_cube();
  TriangleMesh soup;
  for (const geometry::Triangle& t : cube.triangles) {
    const auto base = std::int32_t(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(cube.vertices[t[k]]);
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  soup.vertices.push_back(Vec3(9, 9, 9));  // used by nothing
  EXPECT_EQ(geometry::weld_by_position(soup), 36u - 8u);
  EXPECT_EQ(geometry::remove_unused_vertices(soup), 1u);
  EXPECT_EQ(soup.vertices.size(), 8u);
  ASSERT_EQ(soup.triangles.size(), cube.triangles.size());
  for (std::size_t f = 0; f < cube.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(soup.vertices[soup.triangles[f][k]], cube.vertices[cube.triangles[f][k]]);
  EXPECT_FALSE(geometry::has_repeated_vertex(soup.triangles[0]));
  EXPECT_TRUE(geometry::has_repeated_vertex({1, 2, 1}));
}

}  // namespace
}  // namespace graspkit::testing
