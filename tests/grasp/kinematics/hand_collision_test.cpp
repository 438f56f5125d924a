// The collision world of the planner's queries: sphere trees bound their leaves, the obstacle gap is a lower
// bound of the true distance within its slack.
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/hand_loading.h>
#include <graspkit/grasp/kinematics/hand_collision.h>

#include "support/mesh_generators.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace graspkit {
namespace {

using geometry::Vec3;

TEST(SphereTrees, SphereTreesContainTheirLeaves) {
  for (const std::string& name : grasp::shipped_hands())
    for (const grasp::Link& link : grasp::load_hand(name).links) {
      std::size_t leaves = 0;
      for (const grasp::SphereNode& node : link.tree) {
        if (node.leaf()) {
          ++leaves;
          continue;
        }
        std::vector<int> below(std::begin(node.children), std::end(node.children));
        while (!below.empty()) {
          const grasp::SphereNode& n = link.tree[below.back()];
          below.pop_back();
          if (!n.leaf()) {
            below.insert(below.end(), std::begin(n.children), std::end(n.children));
            continue;
          }
          EXPECT_LE((n.sphere.center - node.sphere.center).norm() + n.sphere.radius,
                    node.sphere.radius + 1e-12)
              << name << " " << link.name;
        }
      }
      EXPECT_EQ(leaves, link.spheres.size()) << name << " " << link.name;
    }
}

TEST(CollisionWorld, ObstacleGapIsALowerBoundWithinItsSlack) {
  const geometry::SurfaceQueries table(
      testing::translated(testing::box(0.4, 0.4, 0.02), Vec3(-0.2, -0.2, -0.02)));
  grasp::CollisionWorld world;
  world.obstacles.meshes.push_back(&table);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3), r(0.005, 0.03);
  std::vector<grasp::Sphere> spheres;
  for (int k = 0; k < 300; ++k) spheres.push_back({Vec3(u(random), u(random), 0.2 + u(random)), r(random)});
  world.obstacles.add_spheres(spheres);
  int overlapping = 0, capped = 0;
  for (int k = 0; k < 2000; ++k) {
    const grasp::Sphere s{Vec3(u(random), u(random), 0.2 + u(random)), r(random)};
    double truth = table.closest(s.center).distance - s.radius;
    for (const grasp::Sphere& o : spheres)
      truth = std::min(truth, (s.center - o.center).norm() - s.radius - o.radius);
    for (const double enough : {std::numeric_limits<double>::infinity(), 0.01}) {
      const double gap = world.obstacle_gap(s, enough);
      EXPECT_LE(gap, truth + 1e-12);
      if (truth <= 0) {
        EXPECT_NEAR(gap, truth, 1e-12);
        ++overlapping;
      } else {
        EXPECT_GE(gap, std::min(0.75 * truth, enough) - 1e-12) << "truth " << truth << ", enough " << enough;
        capped += gap < 0.75 * truth;
      }
    }
  }
  EXPECT_GT(overlapping, 100);
  EXPECT_GT(capped, 100) << "enough never let a query stop early";
}

}  // namespace
}  // namespace graspkit
