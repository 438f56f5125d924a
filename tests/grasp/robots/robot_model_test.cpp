// A robot model: its variables set the arm's joints (mimics applied), the flange is its link's pose, the hand
// hangs from the flange by the mount, and the default base faces the object from either side.
#include <graspkit/grasp/descriptions/robot_loading.h>
#include <graspkit/grasp/robots/robot_model.h>

#include <gtest/gtest.h>

#include <cmath>

namespace graspkit {
namespace {

using grasp::Pose;
using grasp::RobotModel;
using grasp::Vec3;

TEST(RobotModel, VariablesFlangeAndBase) {
  RobotModel robot = grasp::load_robot("ur5e");
  robot.base = grasp::base_pose(0.5, -0.2, 0.1, M_PI / 2);
  EXPECT_TRUE(robot.base.translation().isApprox(Vec3(0.5, -0.2, 0.1)));
  EXPECT_TRUE((robot.base.linear() * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-15));
  const std::vector<double> q = robot.rest;
  const std::vector<double> all = robot.joint_values(q);
  ASSERT_EQ(all.size(), robot.arm.joints.size());
  for (std::size_t v = 0; v < robot.variables.size(); ++v) EXPECT_EQ(all[robot.variables[v]], q[v]);
  const std::vector<Pose> poses = robot.link_poses(q);
  EXPECT_TRUE(poses[0].isApprox(robot.base));
  EXPECT_TRUE(robot.flange_pose(q).isApprox(poses[robot.flange]));
  EXPECT_LE((robot.flange_pose(q).translation() - robot.base.translation()).norm(), robot.reach);
}

TEST(RobotModel, DefaultBasesFaceTheObjectFromEitherSide) {
  const RobotModel robot = grasp::load_robot("ur5e");
  geometry::BoundingBox box;
  box.min = Vec3(-0.1, -0.1, 0.2), box.max = Vec3(0.1, 0.3, 0.4);
  for (const int side : {-1, 1}) {
    const Pose base = grasp::facing_base(robot, box, side);
    const Vec3 centre(0, 0.1, 0.3);
    EXPECT_NEAR(base.translation().x(), side * robot.placement_distance, 1e-15);
    EXPECT_NEAR(base.translation().y(), centre.y(), 1e-15);
    EXPECT_NEAR(base.translation().z(), box.min.z() + robot.placement_height, 1e-15);
    // Its x axis points at the object.
    EXPECT_GT((base.linear() * Vec3::UnitX()).dot(centre - base.translation()), 0);
  }
}

}  // namespace
}  // namespace graspkit
