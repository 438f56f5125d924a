// Reachability: an arm's links keep out of obstacles, two robots' clearance is their spheres' least distance.
#include <graspkit/geometry/surface_queries.h>
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/robots/robot_reach.h>

#include "support/mesh_generators.h"

#include "support/random_joints.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace graspkit {
namespace {

using testing::random_joints;

using geometry::Vec3;
using grasp::Pose;
using grasp::RobotModel;

TEST(RobotReach, ArmLinksMustKeepOutOfObstacles) {
  const RobotModel robot = grasp::load_robot("ur5e");
  const Pose palm = robot.flange_pose(robot.rest) * robot.mount;
  const grasp::RobotReach reach(robot);
  const geometry::SurfaceQueries far_away(testing::translated(testing::box(0.01, 0.01, 0.01), Vec3(5, 5, 5)));
  grasp::CollisionWorld world;
  world.object = &far_away;
  const auto clear = reach.reach(palm, world);
  ASSERT_TRUE(clear);
  EXPECT_LE(
      (robot.flange_pose(clear->joints).translation() - robot.flange_pose(robot.rest).translation()).norm(),
      1e-9);
  EXPECT_LE((clear->flange.translation() - robot.flange_pose(robot.rest).translation()).norm(), 1e-9);
  world.obstacles.add_spheres({{robot.base * Vec3(0, 0, 0.1625), 0.03}});
  EXPECT_FALSE(reach.reach(palm, world));
  // The base may stand on a table, but not in the object.
  const geometry::SurfaceQueries table(testing::translated(testing::box(2, 2, 0.02), Vec3(-1, -1, -0.02)));
  world.obstacles = {};
  world.obstacles.meshes.push_back(&table);
  EXPECT_TRUE(reach.reach(palm, world));
}

TEST(RobotReach, ClearanceOfTwoRobotsIsTheirSpheresLeastDistance) {
  RobotModel a = grasp::load_robot("ur5e"), b = grasp::load_robot("panda");
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0, 1);
  int overlapping = 0;
  for (int k = 0; k < 40; ++k) {
    a.base = grasp::base_pose(-0.4 + 0.3 * unit(random), 0, 0, 0);
    b.base = grasp::base_pose(0.4 - 0.3 * unit(random), 0.1, 0, M_PI);
    std::vector<double> fingers_a(a.hand.joints.size()), fingers_b(b.hand.joints.size());
    for (std::size_t j = 0; j < fingers_a.size(); ++j)
      fingers_a[j] =
          a.hand.joints[j].lower + unit(random) * (a.hand.joints[j].upper - a.hand.joints[j].lower);
    const grasp::PosedRobot first(a, {random_joints(a, random), Pose::Identity()}, fingers_a);
    const grasp::PosedRobot second(b, {random_joints(b, random), Pose::Identity()}, fingers_b);
    double least = std::numeric_limits<double>::infinity();
    for (const grasp::Sphere& s : first.spheres())
      for (const grasp::Sphere& t : second.spheres())
        least = std::min(least, (s.center - t.center).norm() - s.radius - t.radius);
    EXPECT_NEAR(grasp::clearance(first, second), least, 1e-12);
    overlapping += least < 0;
  }
  EXPECT_GT(overlapping, 3);
  EXPECT_LT(overlapping, 37);
}

}  // namespace
}  // namespace graspkit
