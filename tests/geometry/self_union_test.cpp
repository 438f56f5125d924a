// The union of a solid's overlapping parts (CGAL's autorefinement with exact predicates): closed, without
// self-intersections, with the exact volume of the union.
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/mesh_validity.h>
#include <graspkit/geometry/surface_queries.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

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

TEST(SelfUnion, TurnedBoxesBecomeTheSetOfPointsInAnyOfThem) {
  // Eight 10 cm cubes, each turned at random about its centre, centres within 2 cm of each other: the union
  // is one clean solid in one pass, and a point is inside it exactly when it is inside one of the cubes (each
  // cube's own half-spaces) — away from the surfaces by more than their rounding.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> gauss;
  TriangleMesh all;
  std::vector<std::pair<Eigen::Matrix3d, Vec3>> cubes;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(0.3 * gauss(rng), Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized())
            .toRotationMatrix();
    const Vec3 centre(0.02 * gauss(rng), 0.02 * gauss(rng), 0.02 * gauss(rng));
    TriangleMesh cube = translated(box(0.1, 0.1, 0.1), Vec3::Constant(-0.05));
    for (Vec3& v : cube.vertices) v = turn * v + centre;
    all = i == 0 ? cube : merged(all, cube);
    cubes.emplace_back(turn, centre);
  }
  geometry::UnionReport report;
  const TriangleMesh united = geometry::resolve_self_intersections(all, report);
  EXPECT_GT(report.self_intersecting_pairs, 0u);
  EXPECT_EQ(report.passes, 1);
  EXPECT_TRUE(is_closed_solid(united));
  EXPECT_EQ(geometry::count_self_intersections(united), 0u);
  const geometry::SurfaceQueries surface(united);
  std::uniform_real_distribution<double> within(-0.12, 0.12);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vec3 p(within(rng), within(rng), within(rng));
    double depth = -1;  // how far inside the cube that holds p the deepest (negative: outside all)
    for (const auto& [turn, centre] : cubes)
      depth = std::max(depth, 0.05 - (turn.transpose() * (p - centre)).cwiseAbs().maxCoeff());
    if (std::abs(depth) < 1e-9) continue;
    ++checked;
    EXPECT_EQ(surface.contains(p), depth > 0) << p.transpose();
  }
  EXPECT_GT(checked, 1900);
}

}  // namespace
}  // namespace graspkit::testing
