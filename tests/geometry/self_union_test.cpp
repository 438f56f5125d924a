// The union of a solid's overlapping parts (CGAL's autorefinement with exact predicates): closed, without
// self-intersections, with the exact volume of the union.
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/mesh_validity.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

using geometry::mass_properties;

TEST(SelfUnion, OverlappingPartsBecomeTheirUnion) {
  geometry::UnionReport report;
  const TriangleMesh cylinder_part = cylinder(0.2, 1, 24);
  const TriangleMesh handle = geometry::resolve_self_intersections(
      merged(unit_cube(), translated(cylinder_part, {0.5, 0.5, 0.7})), report);
  EXPECT_GT(report.self_intersecting_pairs, 0u);
  EXPECT_TRUE(is_closed_solid(handle));
  EXPECT_EQ(geometry::count_self_intersections(handle), 0u);
  EXPECT_NEAR(mass_properties(handle).volume, 1 + 0.7 * mass_properties(cylinder_part).volume, 1e-12);
  // Two boxes overlapping in [0.5, 1] x [0.25, 0.75] x [0.25, 1]: 1 + 0.5 - 0.1875.
  const TriangleMesh boxes = geometry::resolve_self_intersections(
      merged(unit_cube(), translated(box(1, 0.5, 1), {0.5, 0.25, 0.25})), report);
  EXPECT_TRUE(is_closed_solid(boxes));
  EXPECT_NEAR(mass_properties(boxes).volume, 1.3125, 1e-14);
  // Nothing to do: the same mesh back.
  const TriangleMesh sphere = uv_sphere(1, 8, 16);
  EXPECT_EQ(geometry::resolve_self_intersections(sphere, report).triangles, sphere.triangles);
  EXPECT_EQ(report.self_intersecting_pairs, 0u);
}

}  // namespace
}  // namespace graspkit::testing
