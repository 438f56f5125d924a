// The inertial-axes decomposition (Algorithm 2): a tree of closed components whose volumes add up.
#include <graspkit/common/error.h>
#include <graspkit/decomposition/inertial_decomposition.h>
#include <graspkit/geometry/mesh_repair.h>
#include <graspkit/io/mesh_reader.h>

#include "support/invariants.h"
#include "support/mesh_generators.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <set>

namespace graspkit::testing {
namespace {

using decomposition::cut_in_two;
using decomposition::decompose;
using decomposition::whole_object;

TEST(Decomposition, BoxCutNormalToItsLongAxisInEqualHalves) {
  // Axis 0 (smallest moment) of a 1 x 2 x 4 box is z: the cut is the plane z = 2.
  const auto root = whole_object(box(1, 2, 4));
  const auto [below, above] = cut_in_two(root, 0);
  EXPECT_NEAR(below.mass.volume, 4.0, 1e-14);
  EXPECT_NEAR(above.mass.volume, 4.0, 1e-14);
  EXPECT_NEAR(std::abs(below.mass.center_of_mass.z() - above.mass.center_of_mass.z()), 2.0, 1e-14);
  EXPECT_EQ(below.path, "0.0");
  EXPECT_EQ(above.path, "0.1");
  EXPECT_TRUE(is_closed_solid(below.mesh));
  EXPECT_TRUE(is_closed_solid(above.mesh));
  // Each half, 1 x 2 x 2, has its own axes: x carries the largest moment, y and z tie.
  EXPECT_NEAR(std::abs(below.frame.axes.col(2).x()), 1.0, 1e-12);
}

TEST(Decomposition, ThreeLevelsOnAScanGiveEightClosedPartsThatAddUp) {
  geometry::RepairReport report;
  const TriangleMesh mug =
      geometry::repair_mesh(io::read_mesh(data_path("ycb_025_mug.obj")).mesh, {}, report);
  decomposition::DecompositionOptions options;
  options.depth = 3;
  const auto tree = decompose(mug, options);
  const auto leaves = tree.leaves();
  EXPECT_GE(leaves.size(), 8u);
  double sum = 0;
  std::set<std::string> paths;
  for (const auto* leaf : leaves) {
    EXPECT_TRUE(is_closed_solid(leaf->mesh)) << leaf->path;
    EXPECT_EQ(leaf->path.size(), 7u) << leaf->path;  // "0.x.y.z"
    EXPECT_TRUE(paths.insert(leaf->path).second);
    sum += leaf->mass.volume;
    for (std::size_t i = 0; i < leaf->mesh.triangles.size(); ++i)
      ASSERT_LT(leaf->source_triangle[i], std::int32_t(mug.triangles.size()));
  }
  const double total = tree.nodes.front().mass.volume;
  EXPECT_NEAR(sum, total, 1e-12 * total);
  // Parents come first and know their children.
  for (std::size_t i = 1; i < tree.nodes.size(); ++i) {
    const int parent = tree.nodes[i].parent;
    ASSERT_GE(parent, 0);
    EXPECT_LT(std::size_t(parent), i);
    EXPECT_TRUE(tree.nodes[parent].children[0] == int(i) || tree.nodes[parent].children[1] == int(i));
  }
}

TEST(Decomposition, GlassCutAcrossGivesBaseAndRing) {
  // The paper's Fig. 7: the cut through the centre of mass normal to the long axis separates base and top.
  const auto [below, above] = cut_in_two(whole_object(glass(64, 40)), 0);
  geometry::ValidityOptions fast;
  fast.check_self_intersections = false;
  const auto a = geometry::check_validity(below.mesh, fast), b = geometry::check_validity(above.mesh, fast);
  EXPECT_EQ(std::min(a.euler_characteristic, b.euler_characteristic), 0);
  EXPECT_EQ(std::max(a.euler_characteristic, b.euler_characteristic), 2);
}

TEST(Decomposition, ProgressCanStopEarly) {
  decomposition::DecompositionOptions options;
  options.depth = 4;
  std::size_t calls = 0;
  options.progress = [&](std::size_t done, std::size_t planned) {
    EXPECT_EQ(planned, 15u);
    ++calls;
    return done < 3;
  };
  const auto tree = decompose(uv_sphere(1, 16, 32), options);
  EXPECT_EQ(calls, 3u);
  EXPECT_EQ(tree.nodes.size(), 7u);
}

TEST(Decomposition, OpenOrInvertedInputIsAnError) {
  EXPECT_THROW(whole_object(inverted(unit_cube())), Error);
  TriangleMesh one;
  one.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  one.triangles = {{0, 1, 2}};
  EXPECT_THROW(whole_object(one), Error);
}

}  // namespace
}  // namespace graspkit::testing
