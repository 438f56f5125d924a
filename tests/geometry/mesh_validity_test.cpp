// The validity report on meshes whose flaws are known by construction, and on the flawed scans.
#include <graspkit/geometry/mesh_validity.h>
#include <graspkit/io/mesh_reader.h>

#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

namespace graspkit::testing {
namespace {

using geometry::check_validity;

TEST(Validity, CubeIsAClosedOutwardSolidOfGenusZero) {
  const auto r = check_validity(unit_cube());
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.manifold());
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.outward);
  EXPECT_TRUE(r.is_solid());
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.edges, 18u);
  EXPECT_EQ(r.degenerate_faces, 0u);
  EXPECT_EQ(r.self_intersections, 0u);
}

TEST(Validity, TorusHasGenusOne) {
  const auto r = check_validity(torus(0.1, 0.03, 24, 12));
  EXPECT_TRUE(r.is_solid());
  EXPECT_EQ(r.genus, 1);
  EXPECT_TRUE(r.outward);
}

TEST(Validity, InvertedCubeIsClosedButNotOutward) {
  const auto r = check_validity(inverted(unit_cube()));
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.oriented);
  EXPECT_FALSE(r.outward);
}

TEST(Validity, GlassWithCavityIsOutward) {
  const auto r = check_validity(glass(32, 20));
  EXPECT_TRUE(r.outward);
  EXPECT_EQ(r.genus, 0);
}

TEST(Validity, SingleTriangleIsOpen) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  const auto r = check_validity(m);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 3u);
  EXPECT_FALSE(r.genus.has_value());
  EXPECT_FALSE(r.outward);
}

TEST(Validity, CubeWithAMissingTriangleHasABoundaryOfThreeEdges) {
  TriangleMesh m = unit_cube();
  m.triangles.pop_back();
  const auto r = check_validity(m);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 3u);
}

TEST(Validity, FlippedTriangleIsMisoriented) {
  TriangleMesh m = unit_cube();
  std::swap(m.triangles[0][1], m.triangles[0][2]);
  const auto r = check_validity(m);
  EXPECT_FALSE(r.oriented);
  EXPECT_EQ(r.misoriented_edges, 3u);
  EXPECT_FALSE(r.closed);  // its directed edges are no longer matched
}

TEST(Validity, CubesSharingOnlyACornerMakeANonManifoldVertex) {
  TriangleMesh m = merged(unit_cube(), translated(unit_cube(), Vec3(1, 1, 1)));
  EXPECT_EQ(weld_by_position(m), 1u);
  const auto r = check_validity(m);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_FALSE(r.vertex_manifold);
  EXPECT_TRUE(r.edge_manifold);
  EXPECT_EQ(r.components, 1u);  // connected through the shared vertex
  EXPECT_TRUE(r.closed);
}

TEST(Validity, CubesSharingAnEdgeMakeANonManifoldEdge) {
  TriangleMesh m = merged(unit_cube(), translated(unit_cube(), Vec3(1, 1, 0)));
  weld_by_position(m);
  const auto r = check_validity(m);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_FALSE(r.edge_manifold);
  EXPECT_TRUE(r.closed);
}

TEST(Validity, DisjointCubesAreTwoComponentsOfGenusZero) {
  const auto r = check_validity(merged(unit_cube(), translated(unit_cube(), Vec3(3, 0, 0))));
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.euler_characteristic, 4);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(r.outward);
}

TEST(Validity, ZeroAreaAndCollapsedTrianglesAreDegenerate) {
  TriangleMesh m = unit_cube();
  m.vertices.push_back({0.5, 0, 0});  // on the edge (0,0,0)-(1,0,0)
  m.triangles.push_back({0, 8, 1});   // collinear: zero area
  m.triangles.push_back({0, 0, 1});   // repeated index
  EXPECT_EQ(check_validity(m).degenerate_faces, 2u);
}

TEST(Validity, ScanFlawsAreFound) {
  // As described in tests/data/README.md.
  const auto mustard = check_validity(io::read_mesh(data_path("ycb_006_mustard_bottle.obj")).mesh);
  EXPECT_EQ(mustard.degenerate_faces, 2u);
  EXPECT_EQ(mustard.non_manifold_edges, 1u);
  EXPECT_FALSE(mustard.is_solid());
  const auto mug = check_validity(io::read_mesh(data_path("ycb_025_mug.obj")).mesh);
  EXPECT_EQ(mug.degenerate_faces, 6u);
  EXPECT_FALSE(mug.manifold());
  const auto bowl = check_validity(io::read_mesh(data_path("tri_evo_bowl.obj")).mesh);
  EXPECT_TRUE(bowl.is_solid());
  EXPECT_TRUE(bowl.outward);
}

}  // namespace
}  // namespace graspkit::testing
