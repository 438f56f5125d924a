// Repair turns flawed meshes into closed, manifold, outward ones without moving the surface.
#include <graspkit/geometry/mass_properties.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/geometry/mesh_validity.h>
#include <graspkit/io/mesh_reader.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace graspkit::testing {
namespace {

using geometry::check_validity;
using geometry::mass_properties;
using geometry::repair_mesh;
using geometry::RepairOptions;
using geometry::RepairReport;

void expect_solid(const TriangleMesh& m) {
  const auto r = check_validity(m);
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.outward);
  EXPECT_EQ(r.degenerate_faces, 0u);
}

class RepairScan : public ::testing::TestWithParam<const char*> {};

TEST_P(RepairScan, BecomesClosedManifoldOutwardWithItsVolume) {
  const TriangleMesh scan = io::read_mesh(data_path(GetParam())).mesh;
  RepairReport report;
  const TriangleMesh fixed = repair_mesh(scan, {}, report);
  expect_solid(fixed);
  const double before = mass_properties(scan).volume, after = mass_properties(fixed).volume;
  EXPECT_NEAR(after, before, 1e-9 * before);
  EXPECT_GT(report.collapsed_faces_removed + report.duplicate_faces_removed, 0u);
  EXPECT_FALSE(report.reoriented);
}

INSTANTIATE_TEST_SUITE_P(Scans, RepairScan,
                         ::testing::Values("ycb_006_mustard_bottle.obj", "ycb_025_mug.obj"));

TEST(Repair, InvertedCubeIsTurnedOutward) {
  RepairReport report;
  const TriangleMesh fixed = repair_mesh(inverted(unit_cube()), {}, report);
  EXPECT_TRUE(report.reoriented);
  expect_solid(fixed);
  EXPECT_DOUBLE_EQ(mass_properties(fixed).volume, 1.0);
}

TEST(Repair, SmallHoleIsFilledWithoutNewVertices) {
  TriangleMesh holed = uv_sphere(1.0, 12, 24);
  const double volume = mass_properties(holed).volume;
  holed.triangles.erase(holed.triangles.begin() + 40);  // one triangle of a band: a three-edge hole
  RepairReport report;
  const TriangleMesh fixed = repair_mesh(holed, {}, report);
  EXPECT_EQ(report.holes_filled, 1u);
  EXPECT_EQ(fixed.vertices.size(), holed.vertices.size());
  expect_solid(fixed);
  EXPECT_NEAR(mass_properties(fixed).volume, volume, 1e-14);
}

TEST(Repair, LargeHoleIsLeftWhenOverTheLimit) {
  TriangleMesh open = cylinder(1.0, 1.0, 64);
  // Drop the top cap, the fan around vertex 1: a 64-edge hole.
  open.triangles.erase(std::remove_if(open.triangles.begin(), open.triangles.end(),
                                      [](const auto& t) { return t[0] == 1 || t[1] == 1 || t[2] == 1; }),
                       open.triangles.end());
  RepairOptions options;
  options.max_hole_edges = 10;
  RepairReport report;
  const TriangleMesh result = repair_mesh(open, options, report);
  EXPECT_EQ(report.holes_left, 1u);
  EXPECT_FALSE(check_validity(result).closed);
}

TEST(Repair, FoldedDuplicatePairIsRemovedAndDuplicateKeptOnce) {
  TriangleMesh m = unit_cube();
  m.triangles.push_back(m.triangles[0]);                                             // same orientation
  m.triangles.push_back({m.triangles[3][0], m.triangles[3][2], m.triangles[3][1]});  // opposite orientation
  RepairReport report;
  const TriangleMesh fixed = repair_mesh(m, {}, report);
  EXPECT_EQ(report.duplicate_faces_removed, 3u);  // one copy of the first; the second with its twin
  // Removing face 3 with its twin leaves a three-edge hole that the filler closes again.
  EXPECT_EQ(report.holes_filled, 1u);
  expect_solid(fixed);
  EXPECT_DOUBLE_EQ(mass_properties(fixed).volume, 1.0);
}

TEST(Repair, KeepsLargestComponentOnRequest) {
  const TriangleMesh two = merged(box(2, 2, 2), translated(unit_cube(), Vec3(5, 0, 0)));
  RepairOptions options;
  options.keep_largest_component = true;
  RepairReport report;
  const TriangleMesh one = repair_mesh(two, options, report);
  EXPECT_EQ(report.components_removed, 1u);
  EXPECT_EQ(check_validity(one).components, 1u);
  EXPECT_DOUBLE_EQ(mass_properties(one).volume, 8.0);
}

TEST(Repair, NonManifoldVertexIsSplit) {
  TriangleMesh m = merged(unit_cube(), translated(unit_cube(), Vec3(1, 1, 1)));
  weld_by_position(m);
  RepairReport report;
  const TriangleMesh fixed = repair_mesh(m, {}, report);
  EXPECT_EQ(report.non_manifold_vertices_split, 1u);
  expect_solid(fixed);
  EXPECT_DOUBLE_EQ(mass_properties(fixed).volume, 2.0);
}

// A cylinder pushed through the top of the unit cube (a mug's handle through its wall): 0.3 of it inside.
TriangleMesh cube_and_handle() {
  return merged(unit_cube(), translated(cylinder(0.2, 1, 24), {0.5, 0.5, 0.7}));
}

TEST(Repair, OverlappingPartsKeepTheirOrientation) {
  // CGAL's orientation takes the cylinder as nested in the cube (one point of it is inside) and would turn it
  // into a cavity; it is partly outside, so it stays outward.
  RepairReport report;
  const TriangleMesh two = cube_and_handle();
  const TriangleMesh fixed = repair_mesh(two, {}, report);
  EXPECT_FALSE(report.reoriented);
  EXPECT_DOUBLE_EQ(mass_properties(fixed).volume, mass_properties(two).volume);
  // Truly nested, it is a cavity.
  const TriangleMesh hollow = merged(box(2, 2, 2), translated(unit_cube(), {0.5, 0.5, 0.5}));
  EXPECT_DOUBLE_EQ(mass_properties(repair_mesh(hollow, {}, report)).volume, 7.0);
  EXPECT_TRUE(report.reoriented);
}

TEST(Repair, EmptyInputGivesEmptyOutput) {
  RepairReport report;
  EXPECT_TRUE(repair_mesh(TriangleMesh{}, {}, report).empty());
}

}  // namespace
}  // namespace graspkit::testing
